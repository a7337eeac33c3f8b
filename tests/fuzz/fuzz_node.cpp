// The module node (firmware/app/module_node.hpp) fed an arbitrary sequence of events: raw CAN frames, well-formed
// cycles (SYNC, SENSOR, REWARD and the peers' SAMPLEs, so that the learner gets work), service requests (save and
// erase the learner image included), clock jumps, restarts on the same flash, flipped flash bits and power cuts
// in the middle of a save. Its storage is the module's: hal::TwoSectorStorage on emulated NOR flash.
// Checked after every event: every frame the node sends decodes; the rule table and the window stay within
// their capacities; the counters never go back (within one start); a node that keeps an image it could not
// use refuses to save over it; and an image whose save was answered kOk, with no flash damage since, restores
// on the next start.
// Input: a sequence of events, each one opcode byte and its operands (missing bytes are 0):
//   op % 8 = 0, 1: a raw frame, [0..1] identifier (11 bits), [2] DLC (mod 9), [3..10] data
//            2: a well-formed cycle, [0] output choices and reward, [1] flags (bit 0 episode start,
//               bit 1 learning off, bit 2 skip REWARD, bit 3 skip SENSOR)
//            3: a service request to this node, [0] op, [1] param, [2..3] value / rule, [4] segment
//            4: the clock advances [0] * 8 ms, then poll
//            5: restart (a new node object on the same flash), [0] seed
//            6: flip the bits [2] at offset [0..1] of sector [3] & 1
//            7: the next save loses power after [0] * 16 bytes programmed
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/module_node.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/emulated_flash.hpp"
#include "hal/host/clocks.hpp"
#include "hal/host/in_process_bus.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "hal/two_sector_storage.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"

namespace {

using namespace vertebra;
using Port = hal::InProcessPort;
using Joint = hal::SimulatedJointIo<Port>;
using Store = hal::TwoSectorStorage<hal::EmulatedFlash>;
using Node = app::ModuleNode<Port, Joint, hal::ManualClock, Store>;

constexpr std::uint8_t kModule = 2;
constexpr std::uint8_t kModules = 5;
constexpr std::size_t kUnit = 8;
constexpr std::size_t kSector = (app::kMaxImageSize<app::Cap> + Store::kHeaderSize + 4095) / 4096 * 4096;

const app::RobotProfile& profile() {
  static const app::RobotProfile p = [] {
    app::RobotProfile r = app::snake_profile(kModules, 5, 0.8f);
    r.reward_horizon = 1;
    // A smaller window and learning slice than the shipped profile's: the same code, many more inputs a second.
    r.learner.window = 512;
    r.learner.slice_budget = 1024;
    return r;
  }();
  return p;
}

[[noreturn]] void fail() { std::abort(); }

// Everything a module is: its port on the bus, its joint, its clock, its flash (kept across restarts).
struct Rig {
  hal::InProcessBus bus;
  hal::ManualClock clock;
  Port& plant = bus.attach(8192);
  Joint joint{bus.attach(64), kModule};
  Port& node_port = bus.attach(1024);
  std::vector<std::uint8_t> memory = std::vector<std::uint8_t>(2 * kSector, 0xFF);
  hal::EmulatedFlash flash{memory.data(), 2, kSector, kUnit};
  Store store{flash, 0};
  std::unique_ptr<Node> node;
  app::NodeCounters last{};
  bool saved_clean = false;  // a save was answered kOk and the flash has not been damaged since
  std::uint32_t cycle = 0;

  void start(std::uint64_t seed) {
    node = std::make_unique<Node>(node_port, joint, clock, &store);
    if (node->init(profile(), kModule, seed) != app::NodeInitError::kOk) fail();
    if (saved_clean && !node->restored().ok()) fail();  // a save that said kOk restores
    if (node->keeps_unusable_image() && node->restored().ok()) fail();
    if (!node->restored().ok() && (node->restored().rules != 0 || node->restored().samples != 0)) fail();
    last = node->counters();
  }

  void send(const protocol::CanFrame& f) { (void)plant.send(f); }
  template <class M>
  void send(const M& m) {
    protocol::CanFrame f;
    if (!protocol::encode(m, f).ok()) fail();
    send(f);
  }

  // Reads back what the node sent: every frame decodes; service responses are checked against the state.
  void drain() {
    protocol::CanFrame f;
    while (plant.receive(f)) {
      const protocol::Classified c = protocol::classify(f.id);
      switch (c.type) {
        case protocol::MessageType::kMotor: {
          protocol::Motor m;
          if (!protocol::decode(f, m).ok() || m.node != kModule) fail();
          break;
        }
        case protocol::MessageType::kSample: {
          protocol::Sample s;
          if (!protocol::decode(f, s).ok() || s.node != kModule) fail();
          break;
        }
        case protocol::MessageType::kStatus: {
          protocol::StatusPage page;
          if (!protocol::status_page(f, page).ok()) fail();
          break;
        }
        case protocol::MessageType::kServiceResponse: {
          protocol::ServiceResponse r;
          if (!protocol::decode(f, r).ok() || r.node != kModule) fail();
          if (r.op == protocol::ServiceOp::kSaveRules) {
            if (r.status == protocol::ServiceError::kOk) saved_clean = true;
          }
          if (r.op == protocol::ServiceOp::kEraseRules && r.status == protocol::ServiceError::kOk) {
            saved_clean = false;
          }
          break;
        }
        default: fail();  // the node sends nothing else
      }
    }
  }

  void check() {
    const app::NodeCounters& n = node->counters();
    // Counters only grow (learn_units wraps by design and is left out).
    const std::uint32_t a[] = {n.cycles, n.decisions, n.random_decisions, n.missed_decisions, n.cycle_jumps,
                               n.unknown_frames, n.malformed_frames, n.late_frames, n.foreign_samples,
                               n.missing_rewards, n.missing_samples, n.broken_horizons, n.missing_sensors,
                               n.rejected_samples, n.send_failures, n.encode_failures, n.service_requests,
                               n.service_errors, n.storage_errors};
    const std::uint32_t b[] = {last.cycles, last.decisions, last.random_decisions, last.missed_decisions,
                               last.cycle_jumps, last.unknown_frames, last.malformed_frames, last.late_frames,
                               last.foreign_samples, last.missing_rewards, last.missing_samples,
                               last.broken_horizons, last.missing_sensors, last.rejected_samples,
                               last.send_failures, last.encode_failures, last.service_requests,
                               last.service_errors, last.storage_errors};
    for (std::size_t i = 0; i < sizeof a / sizeof a[0]; ++i) {
      if (a[i] < b[i]) fail();
    }
    if (n.encode_failures != 0) fail();  // every message the node builds encodes
    last = n;
    if (node->learner().rule_count() > app::Cap::kRules) fail();
    if (node->learner().window_size() > app::Cap::kWindow) fail();
  }
};

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  bool more() const { return at < size; }
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  std::uint16_t u16() {
    const std::uint16_t lo = byte();
    return static_cast<std::uint16_t>(lo | (byte() << 8));
  }
};

void one_cycle(Rig& rig, std::uint8_t choice, std::uint8_t flags) {
  const std::uint32_t k = rig.cycle++;
  const bool episode = (flags & 1u) != 0 || k == 0;
  rig.send(protocol::Sync{k, episode, (flags & 2u) == 0});
  if ((flags & 8u) == 0) rig.send(protocol::Sensor{kModule, protocol::cycle_low(k), 1000, 0, protocol::kNoBearing});
  if (!episode && (flags & 4u) == 0) {
    rig.send(protocol::Reward{k - 1, static_cast<std::int16_t>((choice - 128) * 100)});
  }
  rig.node->poll();
  for (std::uint8_t j = 1; j <= kModules; ++j) {
    if (j == kModule) continue;
    protocol::Sample s;
    s.node = j;
    s.cycle = protocol::cycle_low(k);
    s.output = static_cast<std::uint8_t>((choice + j) % 5);
    s.inputs = {static_cast<std::uint8_t>((choice >> 2) % 5), protocol::kAbsentLevel, protocol::kAbsentLevel,
                protocol::kAbsentLevel};
    s.no_rule = true;
    rig.send(s);
  }
  rig.node->poll();
  rig.clock.advance_us(100000);
  rig.node->poll();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static auto* rig = new Rig();  // large: made once; each input starts from erased flash
  rig->memory.assign(rig->memory.size(), 0xFF);
  rig->flash.restore_power();
  rig->saved_clean = false;
  rig->cycle = 0;
  protocol::CanFrame stale;
  while (rig->plant.receive(stale)) {
  }
  while (rig->node_port.receive(stale)) {
  }
  rig->start(1);

  Reader in{data, size};
  for (int events = 0; in.more() && events < 2000; ++events) {
    const std::uint8_t op = in.byte();
    switch (op % 8) {
      case 0:
      case 1: {
        protocol::CanFrame f;
        f.id = in.u16() & 0x7FFu;
        f.length = static_cast<std::uint8_t>(in.byte() % 9u);
        for (std::uint8_t& b : f.data) b = in.byte();
        for (std::size_t i = f.length; i < protocol::kMaxDataLength; ++i) f.data[i] = 0;
        rig->send(f);
        rig->node->poll();
        break;
      }
      case 2: {
        const std::uint8_t choice = in.byte();
        one_cycle(*rig, choice, in.byte());
        break;
      }
      case 3: {
        protocol::ServiceRequest r;
        r.node = kModule;
        r.op = static_cast<protocol::ServiceOp>(in.byte() % 8u);
        r.param = in.byte();
        const std::uint16_t v = in.u16();
        r.value = v;
        r.rule = v;
        r.segment = in.byte();
        protocol::CanFrame f;
        if (protocol::encode(r, f).ok()) {
          const bool refused_save = r.op == protocol::ServiceOp::kSaveRules && rig->node->keeps_unusable_image();
          const std::vector<std::uint8_t> before = refused_save ? rig->memory : std::vector<std::uint8_t>();
          rig->send(f);
          rig->node->poll();
          if (refused_save && rig->memory != before) fail();  // an unusable image is never overwritten
        }
        break;
      }
      case 4:
        rig->clock.advance_us(std::uint64_t{in.byte()} * 8000u);
        rig->node->poll();
        break;
      case 5: {
        rig->drain();
        rig->start(in.byte());
        break;
      }
      case 6: {
        const std::size_t offset = in.u16() % kSector;
        const std::uint8_t bits = in.byte();
        const std::size_t sector = in.byte() & 1u;
        rig->memory[sector * kSector + offset] ^= bits;
        if (bits != 0) rig->saved_clean = false;
        break;
      }
      case 7:
        rig->flash.lose_power_after(std::size_t{in.byte()} * 16u);
        rig->saved_clean = false;  // a save cut short leaves the previous image (checked by the storage tests)
        break;
    }
    rig->drain();
    rig->check();
  }
  return 0;
}
