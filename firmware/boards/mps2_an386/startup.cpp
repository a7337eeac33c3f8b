// Vector table and reset sequence for the mps2-an386 (Cortex-M4F).
//
// Order matters: the FPU is enabled first, in assembly, because compiled code may use floating-point registers
// anywhere (even memcpy may); then .data is copied from flash, .bss zeroed, the stack reserve painted (for
// stack_high_water_bytes), fault handlers, the MPU stack guard and the tick counter enabled, static constructors run, and main() called.
// Static destructors are never run: a module never returns from main, and a test image exits through semihosting.
#include <cstdint>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/linker_symbols.hpp"
#include "firmware/boards/mps2_an386/memory_map.hpp"
#include "firmware/boards/mps2_an386/stack_guard.hpp"
#include "firmware/boards/mps2_an386/stack_paint.hpp"
#include "firmware/boards/mps2_an386/tick_counter.hpp"

// The program's main(), bound by symbol name: ISO C++ does not let a program name or call ::main itself.
extern "C" int vertebra_program_main() __asm__("main");

extern "C" {
void vertebra_reset_handler();
[[noreturn]] void vertebra_board_start();
void vertebra_exception_entry() noexcept;
// faults.cpp: reports the exception on the console and exits with board::kExitFault.
[[noreturn]] void vertebra_exception_report(const std::uint32_t* frame, std::uint32_t exc_return,
                                           std::uint32_t exception_number);

// Every handler is weak, so a program (or the future app) overrides one by defining it.
void NMI_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void HardFault_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void MemManage_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void BusFault_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void UsageFault_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void SVC_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void DebugMon_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void PendSV_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void SysTick_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
void Irq_Handler() noexcept __attribute__((weak, alias("vertebra_exception_entry")));
}

namespace {

union VectorEntry {
  void (*handler)();
  const void* address;
};

// 16 system exceptions + 32 external interrupts of the AN386 image; every external interrupt goes to one weak
// handler that a program can override (it reads IPSR to tell them apart).
constexpr unsigned kExternalInterrupts = 32u;

}  // namespace

extern "C" __attribute__((section(".isr_vector"), used)) constinit const VectorEntry
    vertebra_vector_table[16u + kExternalInterrupts] = {
        {.address = &__stack_top},
        {.handler = vertebra_reset_handler},
        {.handler = NMI_Handler},
        {.handler = HardFault_Handler},
        {.handler = MemManage_Handler},
        {.handler = BusFault_Handler},
        {.handler = UsageFault_Handler},
        {.address = nullptr},
        {.address = nullptr},
        {.address = nullptr},
        {.address = nullptr},
        {.handler = SVC_Handler},
        {.handler = DebugMon_Handler},
        {.address = nullptr},
        {.handler = PendSV_Handler},
        {.handler = SysTick_Handler},
#define VERTEBRA_IRQ {.handler = Irq_Handler}
        VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ,
        VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ,
        VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ,
        VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ, VERTEBRA_IRQ,
#undef VERTEBRA_IRQ
};

// Picks the stack the exception frame was pushed on (EXC_RETURN bit 2), then moves to a dedicated fault stack:
// the main stack may be the thing that overflowed.
extern "C" __attribute__((naked)) void vertebra_exception_entry() noexcept {
  __asm__ volatile(
      "tst lr, #4\n"
      "ite eq\n"
      "mrseq r0, msp\n"
      "mrsne r0, psp\n"
      "mov r1, lr\n"
      "mrs r2, ipsr\n"
      "movw r3, #:lower16:__fault_stack_top\n"
      "movt r3, #:upper16:__fault_stack_top\n"
      "mov sp, r3\n"
      "b vertebra_exception_report\n");
}

// Grants full access to CP10/CP11 (the FPU) before any compiled code runs, then continues in C++.
extern "C" __attribute__((naked, noreturn)) void vertebra_reset_handler() {
  __asm__ volatile(
      "movw r0, #0xED88\n"
      "movt r0, #0xE000\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b vertebra_board_start\n");
}

extern "C" [[noreturn]] void vertebra_board_start() {
  const std::uint32_t* source = &__data_load;
  for (std::uint32_t* word = &__data_start; word < &__data_end; ++word, ++source) {
    *word = *source;
  }
  for (std::uint32_t* word = &__bss_start; word < &__bss_end; ++word) {
    *word = 0u;
  }
  vertebra::board::paint_stack();

  using namespace vertebra::board::mmio;
  reg(kScbShcsr) = reg(kScbShcsr) | kShcsrMemFaultEnable | kShcsrBusFaultEnable | kShcsrUsageFaultEnable;
  // Integer division by zero traps (UsageFault) instead of quietly giving 0.
  reg(kScbCcr) = reg(kScbCcr) | kCcrDivByZeroTrap;
  __asm__ volatile("dsb\nisb" ::: "memory");
  vertebra::board::enable_stack_guard();

  vertebra::board::TickCounter::start();

  for (InitFunction* init = __preinit_array_start; init < __preinit_array_end; ++init) {
    (*init)();
  }
  for (InitFunction* init = __init_array_start; init < __init_array_end; ++init) {
    (*init)();
  }

  vertebra::board::exit(vertebra_program_main());
}
