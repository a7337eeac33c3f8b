// A freestanding test harness for target images (no heap, no exceptions, no printf).
//
//   VTEST(Suite, Name) { VCHECK_EQ(add(2, 2), 4); VREQUIRE(ptr != nullptr); ... }
//
// Cases register themselves from static constructors into an intrusive list (so the startup code's constructor
// pass is exercised by every test image) and run in declaration order. A failed check prints
// "file:line: ..." with the operands' values on the semihosting console and the case goes on (VCHECK_*) or returns
// (VREQUIRE*). The image's exit status is the number of failed checks (capped by the board at 250), so ctest
// sees any failure through QEMU's exit status.
// Optional filter: text passed to QEMU with -append selects the cases whose "Suite.Name" contains it.
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>

namespace vertebra::target_test {

struct TestCase {
  const char* suite;
  const char* name;
  void (*body)();
  TestCase* next;
};

// Appends `test_case` to the registry; constructed once per VTEST at static-initialisation time.
class Registrar {
 public:
  explicit Registrar(TestCase& test_case);
};

// Runs the registered cases that match `filter` (nullptr or "" = all); returns the number of failed checks.
int run_all(const char* filter);

std::uint32_t registered_count();
std::uint32_t failed_checks();

// Reporting primitives used by the check macros.
void report_failure_header(const char* file, int line);
void write_text(const char* text);
void write_value(bool value);
void write_value(char value);
void write_value(std::int64_t value);
void write_value(std::uint64_t value);
void write_value(double value);
void write_value(const void* pointer);
void write_value(const char* text);
void end_report();

template <class T>
void print_value(const T& value) {
  using Plain = std::remove_cvref_t<T>;
  if constexpr (std::is_same_v<Plain, bool> || std::is_same_v<Plain, char>) {
    write_value(value);
  } else if constexpr (std::is_enum_v<Plain>) {
    print_value(static_cast<std::underlying_type_t<Plain>>(value));
  } else if constexpr (std::is_integral_v<Plain> && std::is_signed_v<Plain>) {
    write_value(static_cast<std::int64_t>(value));
  } else if constexpr (std::is_integral_v<Plain>) {
    write_value(static_cast<std::uint64_t>(value));
  } else if constexpr (std::is_floating_point_v<Plain>) {
    write_value(static_cast<double>(value));
  } else if constexpr (std::is_same_v<std::decay_t<Plain>, const char*> || std::is_same_v<std::decay_t<Plain>, char*>) {
    write_value(static_cast<const char*>(value));
  } else if constexpr (std::is_pointer_v<Plain>) {
    write_value(static_cast<const void*>(value));
  } else {
    write_text("<value>");
  }
}

enum class Relation : std::uint8_t { kEq, kNe, kLt, kLe, kGt, kGe };

template <class T>
inline constexpr bool kPlainInteger = std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, char>;

// Integers of mixed signedness compare by value (std::cmp_*), so checks need no casts.
template <class A, class B>
constexpr bool holds(Relation relation, const A& a, const B& b) {
  using PA = std::remove_cvref_t<A>;
  using PB = std::remove_cvref_t<B>;
  if constexpr (kPlainInteger<PA> && kPlainInteger<PB>) {
    switch (relation) {
      case Relation::kEq: return std::cmp_equal(a, b);
      case Relation::kNe: return std::cmp_not_equal(a, b);
      case Relation::kLt: return std::cmp_less(a, b);
      case Relation::kLe: return std::cmp_less_equal(a, b);
      case Relation::kGt: return std::cmp_greater(a, b);
      case Relation::kGe: return std::cmp_greater_equal(a, b);
    }
    return false;
  } else {
    switch (relation) {
      case Relation::kEq: return a == b;
      case Relation::kNe: return !(a == b);
      case Relation::kLt: return a < b;
      case Relation::kLe: return a <= b;
      case Relation::kGt: return a > b;
      case Relation::kGe: return a >= b;
    }
    return false;
  }
}

const char* relation_text(Relation relation);

bool check(bool condition, const char* expression, const char* file, int line);
bool check_strings_equal(const char* a, const char* b, const char* a_text, const char* b_text, const char* file,
                         int line);
bool check_near(double a, double b, double tolerance, const char* a_text, const char* b_text, const char* file,
                int line);
void count_failure();

template <class A, class B>
bool check_relation(Relation relation, const A& a, const B& b, const char* a_text, const char* b_text,
                    const char* file, int line) {
  if (holds(relation, a, b)) {
    return true;
  }
  count_failure();
  report_failure_header(file, line);
  write_text("expected ");
  write_text(a_text);
  write_text(relation_text(relation));
  write_text(b_text);
  write_text("\n    left:  ");
  print_value(a);
  write_text("\n    right: ");
  print_value(b);
  end_report();
  return false;
}

}  // namespace vertebra::target_test

#define VTEST(suite, name)                                                                                     \
  static void vtest_body_##suite##_##name();                                                                   \
  static ::vertebra::target_test::TestCase vtest_case_##suite##_##name{#suite, #name,                          \
                                                                        &vtest_body_##suite##_##name, nullptr}; \
  static const ::vertebra::target_test::Registrar vtest_registrar_##suite##_##name{vtest_case_##suite##_##name}; \
  static void vtest_body_##suite##_##name()

#define VT_RELATION(relation, a, b) \
  ::vertebra::target_test::check_relation(::vertebra::target_test::Relation::relation, (a), (b), #a, #b, __FILE__, __LINE__)

#define VCHECK(condition) ::vertebra::target_test::check(static_cast<bool>(condition), #condition, __FILE__, __LINE__)
#define VCHECK_EQ(a, b) VT_RELATION(kEq, a, b)
#define VCHECK_NE(a, b) VT_RELATION(kNe, a, b)
#define VCHECK_LT(a, b) VT_RELATION(kLt, a, b)
#define VCHECK_LE(a, b) VT_RELATION(kLe, a, b)
#define VCHECK_GT(a, b) VT_RELATION(kGt, a, b)
#define VCHECK_GE(a, b) VT_RELATION(kGe, a, b)
#define VCHECK_NEAR(a, b, tolerance)                                                                           \
  ::vertebra::target_test::check_near(static_cast<double>(a), static_cast<double>(b), static_cast<double>(tolerance), \
                                      #a, #b, __FILE__, __LINE__)
#define VCHECK_STREQ(a, b) ::vertebra::target_test::check_strings_equal((a), (b), #a, #b, __FILE__, __LINE__)

// The VREQUIRE forms end the current case when the check fails.
#define VREQUIRE(condition) \
  do {                      \
    if (!VCHECK(condition)) \
      return;               \
  } while (false)
#define VREQUIRE_EQ(a, b)     \
  do {                        \
    if (!VCHECK_EQ(a, b))     \
      return;                 \
  } while (false)
