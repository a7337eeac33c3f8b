// Addresses of the mps2-an386 (Arm MPS2 FPGA image AN386, Cortex-M4F) that the board layer touches, as QEMU 7.2
// models them, plus the Cortex-M4 system control registers. Only the board's .cpp files include this.
#pragma once

#include <cstdint>

namespace vertebra::board::mmio {

// Cortex-M4 System Control Space.
inline constexpr std::uintptr_t kCpacr = 0xE000ED88u;  // coprocessor access: CP10/CP11 = FPU
inline constexpr std::uintptr_t kScbIcsr = 0xE000ED04u;
inline constexpr std::uintptr_t kScbVtor = 0xE000ED08u;
inline constexpr std::uintptr_t kScbCcr = 0xE000ED14u;    // configuration and control (trap enables)
inline constexpr std::uintptr_t kScbShcsr = 0xE000ED24u;  // system handler control and state (fault enables)
inline constexpr std::uintptr_t kScbCfsr = 0xE000ED28u;   // configurable fault status (MMFSR | BFSR | UFSR)
inline constexpr std::uintptr_t kScbHfsr = 0xE000ED2Cu;   // hard fault status
inline constexpr std::uintptr_t kScbMmfar = 0xE000ED34u;  // memory-manage fault address
inline constexpr std::uintptr_t kScbBfar = 0xE000ED38u;   // bus fault address

inline constexpr std::uint32_t kCcrDivByZeroTrap = 1u << 4;
inline constexpr std::uint32_t kShcsrMemFaultEnable = 1u << 16;
inline constexpr std::uint32_t kShcsrBusFaultEnable = 1u << 17;
inline constexpr std::uint32_t kShcsrUsageFaultEnable = 1u << 18;

// Memory protection unit (PMSAv7, 8 regions on the Cortex-M4).
inline constexpr std::uintptr_t kMpuControl = 0xE000ED94u;
inline constexpr std::uintptr_t kMpuRegionNumber = 0xE000ED98u;
inline constexpr std::uintptr_t kMpuRegionBase = 0xE000ED9Cu;
inline constexpr std::uintptr_t kMpuRegionAttributes = 0xE000EDA0u;
inline constexpr std::uint32_t kMpuControlEnable = 1u << 0;
inline constexpr std::uint32_t kMpuControlPrivilegedDefault = 1u << 2;  // default map for privileged code
inline constexpr std::uint32_t kMpuAttributeEnable = 1u << 0;
inline constexpr std::uint32_t kMpuAttributeExecuteNever = 1u << 28;  // AP = 000 (no access) is all zero bits

// CMSDK APB dual timer (two 32-bit down counters clocked at the 25 MHz system clock).
inline constexpr std::uintptr_t kDualTimer1 = 0x40002000u;
inline constexpr std::uintptr_t kTimerLoad = 0x00u;
inline constexpr std::uintptr_t kTimerValue = 0x04u;
inline constexpr std::uintptr_t kTimerControl = 0x08u;
inline constexpr std::uint32_t kTimerControlEnable = 1u << 7;
inline constexpr std::uint32_t kTimerControlPeriodic = 1u << 6;
inline constexpr std::uint32_t kTimerControl32Bit = 1u << 1;

// CMSDK APB UART 0: QEMU connects it to the first serial port (standard output under -nographic).
inline constexpr std::uintptr_t kUart0 = 0x40004000u;
inline constexpr std::uintptr_t kUartData = 0x00u;
inline constexpr std::uintptr_t kUartState = 0x04u;
inline constexpr std::uintptr_t kUartControl = 0x08u;
inline constexpr std::uintptr_t kUartInterruptStatus = 0x0Cu;  // read: INTSTATUS; write 1s: INTCLEAR
inline constexpr std::uintptr_t kUartBaudDivisor = 0x10u;
inline constexpr std::uint32_t kUartStateTxFull = 1u << 0;
inline constexpr std::uint32_t kUartStateRxFull = 1u << 1;
inline constexpr std::uint32_t kUartStateRxOverrun = 1u << 3;
inline constexpr std::uint32_t kUartControlTxEnable = 1u << 0;
inline constexpr std::uint32_t kUartControlRxEnable = 1u << 1;
inline constexpr std::uint32_t kUartControlRxInterruptEnable = 1u << 3;
inline constexpr std::uint32_t kUartInterruptRx = 1u << 1;
// External interrupt numbers (QEMU's mps2 model, AN385/AN386): UART 0 receive 0, transmit 1.
inline constexpr std::uint32_t kUart0RxIrq = 0u;

// Nested vectored interrupt controller and the SysTick timer (Cortex-M4).
inline constexpr std::uintptr_t kNvicIser0 = 0xE000E100u;  // set-enable, external interrupts 0..31
inline constexpr std::uintptr_t kSysTickControl = 0xE000E010u;
inline constexpr std::uintptr_t kSysTickReload = 0xE000E014u;
inline constexpr std::uintptr_t kSysTickCurrent = 0xE000E018u;
inline constexpr std::uint32_t kSysTickEnable = 1u << 0;
inline constexpr std::uint32_t kSysTickInterrupt = 1u << 1;
inline constexpr std::uint32_t kSysTickProcessorClock = 1u << 2;

inline constexpr std::uint32_t kSystemClockHz = 25'000'000u;  // SYSCLK of the FPGA image (QEMU: 25 MHz)

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

}  // namespace vertebra::board::mmio
