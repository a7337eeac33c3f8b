#include "tests/target/harness/target_test.hpp"

#include <cmath>
#include <cstring>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/tick_counter.hpp"

namespace vertebra::target_test {
namespace {

namespace console = vertebra::board::console;

TestCase* first_case = nullptr;
TestCase* last_case = nullptr;
std::uint32_t case_count = 0u;
std::uint32_t failure_count = 0u;
const TestCase* running_case = nullptr;

bool contains(const char* text, const char* fragment) {
  return fragment == nullptr || fragment[0] == '\0' || std::strstr(text, fragment) != nullptr;
}

bool matches(const TestCase& test_case, const char* filter) {
  char full_name[128];
  std::size_t length = 0u;
  for (const char* part : {test_case.suite, ".", test_case.name}) {
    for (; *part != '\0' && length + 1u < sizeof full_name; ++part) {
      full_name[length] = *part;
      ++length;
    }
  }
  full_name[length] = '\0';
  return contains(full_name, filter);
}

void write_case_name(const TestCase& test_case) {
  console::write(test_case.suite);
  console::write(".");
  console::write(test_case.name);
}

}  // namespace

Registrar::Registrar(TestCase& test_case) {
  test_case.next = nullptr;
  if (last_case == nullptr) {
    first_case = &test_case;
  } else {
    last_case->next = &test_case;
  }
  last_case = &test_case;
  ++case_count;
}

std::uint32_t registered_count() { return case_count; }
std::uint32_t failed_checks() { return failure_count; }
void count_failure() { ++failure_count; }

void report_failure_header(const char* file, int line) {
  console::write(file);
  console::write(":");
  console::write_signed(line);
  console::write(": check failed");
  if (running_case != nullptr) {
    console::write(" in ");
    write_case_name(*running_case);
  }
  console::write("\n    ");
}

void write_text(const char* text) { console::write(text); }
void write_value(bool value) { console::write(value ? "true" : "false"); }
void write_value(char value) {
  console::write("'");
  console::write_char(value);
  console::write("' (");
  console::write_signed(static_cast<std::int64_t>(value));
  console::write(")");
}
void write_value(std::int64_t value) { console::write_signed(value); }
void write_value(std::uint64_t value) { console::write_unsigned(value); }
void write_value(double value) { console::write_double(value, 9u); }
void write_value(const void* pointer) { console::write_hex(reinterpret_cast<std::uintptr_t>(pointer)); }
void write_value(const char* text) {
  if (text == nullptr) {
    console::write("(null)");
    return;
  }
  console::write("\"");
  console::write(text);
  console::write("\"");
}
void end_report() { console::write("\n"); }

const char* relation_text(Relation relation) {
  switch (relation) {
    case Relation::kEq: return " == ";
    case Relation::kNe: return " != ";
    case Relation::kLt: return " < ";
    case Relation::kLe: return " <= ";
    case Relation::kGt: return " > ";
    case Relation::kGe: return " >= ";
  }
  return " ? ";
}

bool check(bool condition, const char* expression, const char* file, int line) {
  if (condition) {
    return true;
  }
  count_failure();
  report_failure_header(file, line);
  write_text("expected true: ");
  write_text(expression);
  end_report();
  return false;
}

bool check_strings_equal(const char* a, const char* b, const char* a_text, const char* b_text, const char* file,
                         int line) {
  const bool equal = (a == nullptr || b == nullptr) ? a == b : std::strcmp(a, b) == 0;
  if (equal) {
    return true;
  }
  count_failure();
  report_failure_header(file, line);
  write_text("expected ");
  write_text(a_text);
  write_text(" equal to ");
  write_text(b_text);
  write_text("\n    left:  ");
  write_value(a);
  write_text("\n    right: ");
  write_value(b);
  end_report();
  return false;
}

bool check_near(double a, double b, double tolerance, const char* a_text, const char* b_text, const char* file,
                int line) {
  // NaN never compares near anything, so a NaN result is a failure.
  if (std::fabs(a - b) <= tolerance) {
    return true;
  }
  count_failure();
  report_failure_header(file, line);
  write_text("expected ");
  write_text(a_text);
  write_text(" within ");
  write_value(tolerance);
  write_text(" of ");
  write_text(b_text);
  write_text("\n    left:  ");
  write_value(a);
  write_text("\n    right: ");
  write_value(b);
  end_report();
  return false;
}

int run_all(const char* filter) {
  std::uint32_t ran = 0u;
  std::uint32_t failed_cases = 0u;
  console::write("[==========] ");
  console::write_unsigned(case_count);
  console::write(" registered cases\n");
  const std::uint32_t start = board::TickCounter::now();
  for (TestCase* test_case = first_case; test_case != nullptr; test_case = test_case->next) {
    if (!matches(*test_case, filter)) {
      continue;
    }
    console::write("[ RUN      ] ");
    write_case_name(*test_case);
    console::write("\n");
    const std::uint32_t failures_before = failure_count;
    running_case = test_case;
    test_case->body();
    running_case = nullptr;
    ++ran;
    if (failure_count == failures_before) {
      console::write("[       OK ] ");
    } else {
      ++failed_cases;
      console::write("[  FAILED  ] ");
    }
    write_case_name(*test_case);
    console::write("\n");
  }
  const std::uint32_t ticks = board::TickCounter::now() - start;
  console::write("[==========] ");
  console::write_unsigned(ran);
  console::write(" cases ran, ");
  console::write_unsigned(failed_cases);
  console::write(" failed, ");
  console::write_unsigned(failure_count);
  console::write(" failed checks; ");
  console::write_unsigned(ticks);
  console::write(" ticks; stack used ");
  console::write_unsigned(board::stack_high_water_bytes());
  console::write(" of ");
  console::write_unsigned(board::stack_reserve_bytes());
  console::write(" bytes\n");
  if (ran == 0u) {
    console::write("no case matched the filter\n");
    return 1;
  }
  return static_cast<int>(failure_count);
}

}  // namespace vertebra::target_test
