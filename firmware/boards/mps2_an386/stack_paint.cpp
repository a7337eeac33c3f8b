#include "firmware/boards/mps2_an386/stack_paint.hpp"

#include <cstdint>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/linker_symbols.hpp"

namespace vertebra::board {
namespace {

constexpr std::uint32_t kPaint = 0xA5C3A5C3u;
// Words just below the current stack pointer belong to the painting code's own frame-to-be; leave them.
constexpr std::uintptr_t kSafetyMargin = 64u;

std::uintptr_t current_stack_pointer() {
  std::uintptr_t sp = 0u;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

}  // namespace

void paint_stack() {
  const std::uintptr_t end = current_stack_pointer() - kSafetyMargin;
  for (auto* word = &__stack_limit; reinterpret_cast<std::uintptr_t>(word) < end; ++word) {
    *static_cast<volatile std::uint32_t*>(word) = kPaint;
  }
}

std::size_t stack_reserve_bytes() {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(&__stack_limit));
}

std::size_t stack_high_water_bytes() {
  const auto* word = &__stack_limit;
  while (word < &__stack_top && *static_cast<const volatile std::uint32_t*>(word) == kPaint) {
    ++word;
  }
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(word));
}

}  // namespace vertebra::board
