// UART 0 of the mps2-an386 as the module's serial CAN link (hal::SerialLine): an interrupt fills a fixed ring
// with received bytes, the main loop takes them; bytes are sent by polling the transmitter. QEMU connects the
// UART to its first -serial device (a pty that slcand attaches to the host's CAN stack).
//
// No byte is lost: when the ring is full the interrupt handler leaves the byte in the UART and masks its
// receive interrupt; QEMU then holds further bytes back until read_byte() has made room and unmasked it. (A real
// UART at a fixed baud rate would overrun instead: the hardware overrun flag is counted.)
//
// Also the board's idle wait: sleep() halts the core until a byte arrives or the 100 Hz tick (SysTick) fires,
// so the node's timeouts are still checked while the bus is silent. Only the serial CAN images link this (it
// defines the external interrupt and SysTick handlers).
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::board {

struct Uart0SerialCounters {
  std::uint32_t bytes_received = 0;
  std::uint32_t bytes_sent = 0;
  std::uint32_t ring_full = 0;         // times the ring was full and reception paused (nothing lost)
  std::uint32_t hardware_overruns = 0; // the UART's own overrun flag (a byte lost before the handler ran)
  std::uint32_t wakeups = 0;           // sleep() calls that halted the core
  std::uint32_t ticks = 0;             // SysTick interrupts
};

class Uart0Serial {
 public:
  static constexpr std::size_t kRingBytes = 1024;  // a power of two
  static constexpr std::uint32_t kTickHz = 100;

  // Enables the receiver and transmitter, the receive interrupt and the tick. Call once, before use.
  static void start();

  // hal::SerialLine.
  bool read_byte(std::uint8_t& byte);
  bool write(const char* data, std::size_t size);

  // Halts the core until an interrupt (a received byte, the tick) unless a byte is already waiting.
  static void sleep();

  static Uart0SerialCounters counters();
};

}  // namespace vertebra::board
