#include "firmware/boards/mps2_an386/uart.hpp"

#include <cstdint>

#include "firmware/boards/mps2_an386/memory_map.hpp"

namespace vertebra::board::uart0 {
namespace {

constexpr std::uint32_t kBaudRate = 115200u;

volatile std::uint32_t& uart_register(std::uintptr_t offset) { return mmio::reg(mmio::kUart0 + offset); }

}  // namespace

void init() {
  uart_register(mmio::kUartBaudDivisor) = mmio::kSystemClockHz / kBaudRate;
  uart_register(mmio::kUartControl) = mmio::kUartControlTxEnable;
}

void write(const char* text) {
  for (; *text != '\0'; ++text) {
    while ((uart_register(mmio::kUartState) & mmio::kUartStateTxFull) != 0u) {
    }
    uart_register(mmio::kUartData) = static_cast<std::uint8_t>(*text);
  }
}

}  // namespace vertebra::board::uart0
