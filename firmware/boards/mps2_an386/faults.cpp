// Exception reporting: every fault, NMI and unexpected interrupt ends the program with a report on the semihosting
// console (what, where, the fault status registers decoded) and exit status kExitFault, so a crash in a target
// test shows as a failed ctest with a reason instead of a hang.
#include <cstdint>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/linker_symbols.hpp"
#include "firmware/boards/mps2_an386/memory_map.hpp"

namespace {

using namespace vertebra::board;

const char* exception_name(std::uint32_t number) {
  switch (number) {
    case 2u: return "NMI";
    case 3u: return "HardFault";
    case 4u: return "MemManage";
    case 5u: return "BusFault";
    case 6u: return "UsageFault";
    case 11u: return "SVCall";
    case 12u: return "DebugMonitor";
    case 14u: return "PendSV";
    case 15u: return "SysTick";
    default: return number >= 16u ? "unexpected interrupt" : "reserved exception";
  }
}

struct StatusBit {
  std::uint32_t mask;
  const char* meaning;
};

// CFSR = UFSR[31:16] | BFSR[15:8] | MMFSR[7:0] (ARMv7-M ARM, B3.2.15).
constexpr StatusBit kCfsrBits[] = {
    {1u << 0, "IACCVIOL instruction access violation"},
    {1u << 1, "DACCVIOL data access violation"},
    {1u << 3, "MUNSTKERR unstacking"},
    {1u << 4, "MSTKERR stacking"},
    {1u << 5, "MLSPERR lazy FP state"},
    {1u << 8, "IBUSERR instruction bus error"},
    {1u << 9, "PRECISERR precise data bus error"},
    {1u << 10, "IMPRECISERR imprecise data bus error"},
    {1u << 11, "UNSTKERR unstacking"},
    {1u << 12, "STKERR stacking (stack overflow?)"},
    {1u << 13, "LSPERR lazy FP state"},
    {1u << 16, "UNDEFINSTR undefined instruction"},
    {1u << 17, "INVSTATE invalid state (ARM mode / bad EPSR)"},
    {1u << 18, "INVPC invalid EXC_RETURN"},
    {1u << 19, "NOCP coprocessor access (FPU disabled?)"},
    {1u << 24, "UNALIGNED unaligned access"},
    {1u << 25, "DIVBYZERO integer division by zero"},
};
constexpr std::uint32_t kMmarValid = 1u << 7;
constexpr std::uint32_t kBfarValid = 1u << 15;
constexpr std::uint32_t kHfsrForced = 1u << 30;
constexpr std::uint32_t kHfsrVectorTable = 1u << 1;

void write_register(const char* name, std::uint32_t value) {
  console::write(name);
  console::write("=");
  console::write_hex(value);
  console::write(" ");
}

bool frame_readable(const std::uint32_t* frame) {
  const auto address = reinterpret_cast<std::uintptr_t>(frame);
  return address >= reinterpret_cast<std::uintptr_t>(&__ram_start) &&
         address + 8u * sizeof(std::uint32_t) <= reinterpret_cast<std::uintptr_t>(&__ram_end) &&
         address % 4u == 0u;
}

}  // namespace

extern "C" [[noreturn]] void vertebra_exception_report(const std::uint32_t* frame, std::uint32_t exc_return,
                                                       std::uint32_t exception_number) {
  exception_number &= 0x1FFu;
  console::select(console::Sink::kSemihosting);
  console::write("\n*** ");
  console::write(exception_name(exception_number));
  console::write(" (exception ");
  console::write_unsigned(exception_number);
  if (exception_number >= 16u) {
    console::write(", IRQ ");
    console::write_unsigned(exception_number - 16u);
  }
  console::write(")\n");
  if (frame_readable(frame)) {
    // Hardware-stacked frame: r0 r1 r2 r3 r12 lr pc xpsr.
    write_register("pc", frame[6]);
    write_register("lr", frame[5]);
    write_register("xpsr", frame[7]);
    console::write("\n");
    write_register("r0", frame[0]);
    write_register("r1", frame[1]);
    write_register("r2", frame[2]);
    write_register("r3", frame[3]);
    write_register("r12", frame[4]);
    console::write("\n");
  } else {
    console::write("exception frame at ");
    console::write_hex(reinterpret_cast<std::uintptr_t>(frame));
    console::write(" is outside RAM (stack overflow?)\n");
  }
  const std::uint32_t cfsr = mmio::reg(mmio::kScbCfsr);
  const std::uint32_t hfsr = mmio::reg(mmio::kScbHfsr);
  write_register("cfsr", cfsr);
  write_register("hfsr", hfsr);
  write_register("exc_return", exc_return);
  if ((cfsr & kMmarValid) != 0u) {
    write_register("mmfar", mmio::reg(mmio::kScbMmfar));
  }
  if ((cfsr & kBfarValid) != 0u) {
    write_register("bfar", mmio::reg(mmio::kScbBfar));
  }
  console::write("\n");
  if ((hfsr & kHfsrForced) != 0u) {
    console::write("  escalated to HardFault from a configurable fault\n");
  }
  if ((hfsr & kHfsrVectorTable) != 0u) {
    console::write("  vector table read failed\n");
  }
  for (const StatusBit& bit : kCfsrBits) {
    if ((cfsr & bit.mask) != 0u) {
      console::write("  ");
      console::write(bit.meaning);
      console::write("\n");
    }
  }
  console::write("main stack used ");
  console::write_unsigned(stack_high_water_bytes());
  console::write(" of ");
  console::write_unsigned(stack_reserve_bytes());
  console::write(" bytes\n");
  vertebra::board::exit(kExitFault);
}

