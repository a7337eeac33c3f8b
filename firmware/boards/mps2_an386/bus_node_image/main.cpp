// The bus node image: the module firmware (app::ModuleNode) on a real CAN bus, as it would run on a module. Its
// CAN port is the board's serial CAN link (hal::SerialCanBus over UART 0 in SLCAN framing): on the host,
// slcand attaches the UART's pty as an slcanN interface and cangw routes it to the simulator's bus, so the
// plant and the other modules cannot tell this node from a `vertebra node` process. Its joint is a servo board
// on the same bus (hal::BusJointIo: SENSOR frames in, MOTOR frames out).
//
// Who the module is (its id, its seed, the robot's profile) is the provisioning record in the board's
// provisioning page (serial_can/provisioning_page.hpp), written there by the host before the image starts. A
// page without a valid record ends the image at once with status 2, naming what is wrong.
//
// It runs until it is stopped (QEMU is killed): between frames it sleeps (WFI), woken by the UART's receive
// interrupt or the 100 Hz tick. Every kReportEvery cycles it reports on the semihosting console what a cycle
// costs: the ticks the core was busy (instructions under -icount shift=0: tick_counter.hpp) and the bytes the
// line carried.
#include <cstdint>

#include "firmware/app/module_node.hpp"
#include "firmware/app/provisioning_record.hpp"
#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/board_clock.hpp"
#include "firmware/boards/mps2_an386/board_flash.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/serial_can/provisioning_page.hpp"
#include "firmware/boards/mps2_an386/serial_can/uart0_serial.hpp"
#include "firmware/boards/mps2_an386/tick_counter.hpp"
#include "hal/bus_joint_io.hpp"
#include "hal/serial_can_bus.hpp"

namespace {

namespace app = vertebra::app;
namespace board = vertebra::board;
namespace console = vertebra::board::console;
namespace hal = vertebra::hal;

constexpr std::uint32_t kReportEvery = 600;  // cycles (60 s of a 0.1 s period)
constexpr int kExitNoProvisioning = 2;
constexpr int kExitInitRefused = 3;

// Endpoint 0 is the node's own port, endpoint 1 its joint's. A cycle brings about 25 frames on a six-module
// robot, most of which the node reads in the same poll; 64 leaves room for a burst while it is deciding.
using Bus = hal::SerialCanBus<board::Uart0Serial, 2, 64>;
using Port = Bus::Port;
using Joint = hal::BusJointIo<Port>;
using Node = app::ModuleNode<Port, Joint, board::BoardClock, board::BoardStorage>;

static_assert(app::kMaxImageSize<app::Cap> + board::BoardStorage::kHeaderSize <= board::kStorageSectorBytes,
              "the learner image must fit a storage sector");

board::Uart0Serial serial;
Bus bus(serial);
Joint joint(bus.port(1), 0);
board::BoardClock clock;
board::StorageFlash flash = board::make_storage_flash();
board::BoardStorage storage(flash, 0);
app::Provisioning provisioning;
Node node(bus.port(0), joint, clock, &storage);

// What a report covers: from the previous report on.
struct Window {
  std::uint32_t busy_ticks = 0;
  std::uint32_t max_cycle_ticks = 0;
  std::uint32_t cycles = 0;
  std::uint32_t bytes_in_before = 0;   // the link's byte counters when the window opened
  std::uint32_t bytes_out_before = 0;
};

void report(const Window& w, std::uint32_t cycle) {
  const hal::SerialCanCounters& c = bus.counters();
  const app::NodeCounters& n = node.counters();
  const std::uint32_t cycles = w.cycles == 0u ? 1u : w.cycles;
  const std::uint32_t bytes_in = c.bytes_in - w.bytes_in_before;
  const std::uint32_t bytes_out = c.bytes_out - w.bytes_out_before;
  console::write("module ");
  console::write_unsigned(provisioning.module);
  console::write(" cycle ");
  console::write_unsigned(cycle);
  console::write(": busy ticks per cycle ");
  console::write_unsigned(w.busy_ticks / cycles);
  console::write(" (max ");
  console::write_unsigned(w.max_cycle_ticks);
  console::write("), line bytes per cycle in ");
  console::write_unsigned(bytes_in / cycles);
  console::write(" out ");
  console::write_unsigned(bytes_out / cycles);
  console::write("; decisions ");
  console::write_unsigned(n.decisions);
  console::write(", common laws ");
  console::write_unsigned(node.common_rules());
  console::write(", specific laws ");
  console::write_unsigned(node.specific_rules());
  console::write(", malformed frames ");
  console::write_unsigned(n.malformed_frames);
  console::write(", unusable lines ");
  console::write_unsigned(c.unusable_lines);
  console::write(", ring full ");
  console::write_unsigned(board::Uart0Serial::counters().ring_full);
  console::write("\n");
}

}  // namespace

int main() {
  console::select(console::Sink::kSemihosting);
  const app::ProvisioningError p =
      app::decode_provisioning(board::provisioning_page(), board::kProvisioningPageBytes, provisioning);
  if (p != app::ProvisioningError::kOk) {
    console::write("bus node image: no usable provisioning record at 0x00180000: ");
    console::write(app::to_string(p));
    console::write("\n");
    return kExitNoProvisioning;
  }
  joint = Joint(bus.port(1), provisioning.module);
  if (!joint.attach() || !board::erase_storage_flash(flash)) {
    console::write("bus node image: the joint or the storage could not be set up\n");
    return kExitInitRefused;
  }
  const app::NodeInitError e = node.init(provisioning.profile, provisioning.module, provisioning.node_seed);
  if (e != app::NodeInitError::kOk) {
    console::write("bus node image: init refused: ");
    console::write(app::to_string(e));
    console::write("\n");
    return kExitInitRefused;
  }
  console::write("bus node image: module ");
  console::write_unsigned(provisioning.module);
  console::write(" of ");
  console::write_unsigned(provisioning.profile.modules);
  console::write(", waiting for the bus\n");
  board::Uart0Serial::start();

  Window window;
  std::uint32_t cycle_ticks = 0;
  std::uint32_t cycle_seen = node.counters().cycles;
  for (;;) {
    const std::uint32_t started = board::TickCounter::now();
    node.poll();
    const std::uint32_t spent = board::TickCounter::now() - started;
    window.busy_ticks += spent;
    cycle_ticks += spent;
    if (node.counters().cycles != cycle_seen) {
      if (cycle_seen == 0u) {
        console::write("bus node image: module ");
        console::write_unsigned(provisioning.module);
        console::write(": first cycle ");
        console::write_unsigned(node.cycle());
        console::write("\n");
      }
      cycle_seen = node.counters().cycles;
      if (cycle_ticks > window.max_cycle_ticks) window.max_cycle_ticks = cycle_ticks;
      cycle_ticks = 0;
      ++window.cycles;
      if (window.cycles == kReportEvery) {
        report(window, node.cycle());
        window = Window{};
        window.bytes_in_before = bus.counters().bytes_in;
        window.bytes_out_before = bus.counters().bytes_out;
      }
    }
    board::Uart0Serial::sleep();
  }
}
