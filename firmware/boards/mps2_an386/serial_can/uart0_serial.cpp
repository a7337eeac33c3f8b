#include "firmware/boards/mps2_an386/serial_can/uart0_serial.hpp"

#include <atomic>
#include <cstdint>

#include "firmware/boards/mps2_an386/memory_map.hpp"

extern "C" {
// The exception report of the board (startup.cpp): an interrupt nobody expects ends the program there.
void vertebra_exception_entry() noexcept;
void vertebra_uart0_receive_interrupt() noexcept;
}

namespace vertebra::board {
namespace {

static_assert(mmio::kUart0RxIrq == 0u, "Irq_Handler below compares IPSR with 16 + kUart0RxIrq");
static_assert((Uart0Serial::kRingBytes & (Uart0Serial::kRingBytes - 1)) == 0, "the ring size must be a power of two");

constexpr std::uint32_t kBaudRate = 921'600u;  // what the divisor says; QEMU carries bytes as fast as they come

volatile std::uint32_t& uart(std::uintptr_t offset) { return mmio::reg(mmio::kUart0 + offset); }

// Single producer (the interrupt handler writes `head`), single consumer (the main loop writes `tail`); on one
// core, acquire/release keeps each side's view of the bytes in order.
std::uint8_t ring[Uart0Serial::kRingBytes];
std::atomic<std::uint32_t> head{0};
std::atomic<std::uint32_t> tail{0};
std::atomic<bool> paused{false};
Uart0SerialCounters stats{};

constexpr std::uint32_t kControlRunning =
    mmio::kUartControlTxEnable | mmio::kUartControlRxEnable | mmio::kUartControlRxInterruptEnable;
constexpr std::uint32_t kControlPaused = mmio::kUartControlTxEnable | mmio::kUartControlRxEnable;

// Moves what the UART holds into the ring. The interrupt flag is cleared before the UART is read, not after:
// a byte that arrives after the last look sets it again, where clearing it afterwards would lose that byte's
// interrupt (and the byte would wait in the UART for the next tick).
void drain_uart() {
  uart(mmio::kUartInterruptStatus) = mmio::kUartInterruptRx;
  if ((uart(mmio::kUartState) & mmio::kUartStateRxOverrun) != 0u) {
    ++stats.hardware_overruns;
    uart(mmio::kUartState) = mmio::kUartStateRxOverrun;  // write 1 to clear
  }
  while ((uart(mmio::kUartState) & mmio::kUartStateRxFull) != 0u) {
    const std::uint32_t h = head.load(std::memory_order_relaxed);
    if (h - tail.load(std::memory_order_acquire) == Uart0Serial::kRingBytes) {
      // Leave the byte in the UART and mask the interrupt: read_byte() takes it once there is room.
      ++stats.ring_full;
      paused.store(true, std::memory_order_relaxed);
      uart(mmio::kUartControl) = kControlPaused;
      return;
    }
    ring[h % Uart0Serial::kRingBytes] = static_cast<std::uint8_t>(uart(mmio::kUartData));
    head.store(h + 1u, std::memory_order_release);
    ++stats.bytes_received;
  }
}

}  // namespace

void Uart0Serial::start() {
  uart(mmio::kUartControl) = 0u;
  uart(mmio::kUartBaudDivisor) = mmio::kSystemClockHz / kBaudRate;
  uart(mmio::kUartControl) = kControlRunning;
  mmio::reg(mmio::kNvicIser0) = 1u << mmio::kUart0RxIrq;
  mmio::reg(mmio::kSysTickControl) = 0u;
  mmio::reg(mmio::kSysTickReload) = mmio::kSystemClockHz / kTickHz - 1u;
  mmio::reg(mmio::kSysTickCurrent) = 0u;
  mmio::reg(mmio::kSysTickControl) = mmio::kSysTickEnable | mmio::kSysTickInterrupt | mmio::kSysTickProcessorClock;
}

bool Uart0Serial::read_byte(std::uint8_t& byte) {
  const std::uint32_t t = tail.load(std::memory_order_relaxed);
  if (head.load(std::memory_order_acquire) == t) return false;
  byte = ring[t % kRingBytes];
  tail.store(t + 1u, std::memory_order_release);
  if (paused.load(std::memory_order_relaxed)) {
    // Take what the handler left in the UART (it raised its interrupt while masked, so none will come for it).
    __asm__ volatile("cpsid i" ::: "memory");
    paused.store(false, std::memory_order_relaxed);
    uart(mmio::kUartControl) = kControlRunning;
    drain_uart();
    __asm__ volatile("cpsie i" ::: "memory");
  }
  return true;
}

bool Uart0Serial::write(const char* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    while ((uart(mmio::kUartState) & mmio::kUartStateTxFull) != 0u) {
    }
    uart(mmio::kUartData) = static_cast<std::uint8_t>(data[i]);
  }
  stats.bytes_sent += static_cast<std::uint32_t>(size);
  return true;
}

void Uart0Serial::sleep() {
  // Interrupts masked between the check and WFI: a byte arriving in between still ends the WFI (it is pending),
  // and is handled once they are unmasked.
  __asm__ volatile("cpsid i" ::: "memory");
  if (!paused.load(std::memory_order_relaxed)) drain_uart();  // a byte whose interrupt was missed is taken here
  if (head.load(std::memory_order_acquire) == tail.load(std::memory_order_relaxed)) {
    ++stats.wakeups;
    __asm__ volatile("wfi" ::: "memory");
  }
  __asm__ volatile("cpsie i" ::: "memory");
}

Uart0SerialCounters Uart0Serial::counters() { return stats; }

}  // namespace vertebra::board

// The vector table sends every external interrupt here: UART 0's receive interrupt is handled, any other goes to
// the board's exception report. Naked, so that a branch to the report keeps the exception's LR (EXC_RETURN).
extern "C" void vertebra_uart0_receive_interrupt() noexcept { vertebra::board::drain_uart(); }

extern "C" __attribute__((naked)) void Irq_Handler() noexcept {
  __asm__ volatile(
      "mrs r0, ipsr\n"
      "cmp r0, #16\n"  // 16 + kUart0RxIrq
      "beq vertebra_uart0_receive_interrupt\n"
      "b vertebra_exception_entry\n");
}

extern "C" void SysTick_Handler() noexcept { ++vertebra::board::stats.ticks; }
