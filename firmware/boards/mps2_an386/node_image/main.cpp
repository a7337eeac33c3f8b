// The node image: the module firmware itself, app::ModuleNode, as module 2 of the 5-joint snake, linked in the
// node MCU layout (see CMakeLists.txt). The mps2-an386 has no CAN controller, so the node's port is a
// LoopbackCanPort and the board's scripted plant (synthetic/scripted_plant.hpp) plays the plant and the other
// four modules through it. Its storage is the board's two flash sectors (board_flash.hpp). After the run the
// image asks the node to save its rules, restarts it (init() once more) and checks that it resumed with the same
// table. Reports on UART 0; ends through semihosting with status 0 when the run was clean (one SAMPLE and one
// joint command per cycle, nothing malformed, the stack within its reserve), the node learned the copy laws,
// and the restart restored them.
#include <cstdint>

#include "firmware/app/module_node.hpp"
#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/board_flash.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/loopback_can_port.hpp"
#include "firmware/boards/mps2_an386/synthetic/scripted_plant.hpp"
#include "firmware/core/fnv1a.hpp"
#include "firmware/core/format.hpp"
#include "protocol/service.hpp"

namespace {

namespace app = vertebra::app;
namespace board = vertebra::board;
namespace console = vertebra::board::console;
namespace core = vertebra::core;
namespace protocol = vertebra::protocol;
namespace synthetic = vertebra::board::synthetic;

constexpr std::uint32_t kCycles = 600;
constexpr std::uint32_t kReportEvery = 150;

// Between two polls the script delivers six frames (SYNC, REWARD, four SAMPLEs) and the node sends at most four
// (SAMPLE, STATUS summary, an error page, a service response).
using Port = board::LoopbackCanPort<16>;
using Node = app::ModuleNode<Port, synthetic::ScriptedJoint, synthetic::ScriptedClock, board::BoardStorage>;

// A full table and a full window must fit one sector after its header, or a save-rules request would fail.
static_assert(app::kMaxImageSize<app::Cap> + board::BoardStorage::kHeaderSize <= board::kStorageSectorBytes,
              "the learner image must fit a storage sector");

board::StorageFlash flash = board::make_storage_flash();
board::BoardStorage storage(flash, 0);

struct Rig {
  Port port{};
  synthetic::ScriptedJoint joint{};
  synthetic::ScriptedClock clock{};
  Node node{port, joint, clock, &storage};
};

Rig rig;

// FNV-1a over every rule's premise, law flag and exact statistics: equal tables, equal hashes.
std::uint32_t table_hash(const Node::Learner& learner) {
  core::Fnv1a h;
  h.add_le(learner.rule_count(), 2);
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    const core::RuleInfo<app::Cap> r = learner.rule(i);
    h.add_le(r.premise.neuron, 1);
    for (std::uint8_t level : r.premise.levels) h.add_le(level, 1);
    h.add_le(r.premise.output, 1);
    h.add_le(r.law ? 1u : 0u, 1);
    h.add_le(r.stats.n, 2);
    h.add_le(static_cast<std::uint32_t>(r.stats.sum), 4);
    h.add_le(static_cast<std::uint64_t>(r.stats.sum_sq), 8);
    h.add_le(r.stats.high, 2);
  }
  return h.value();
}

void report_laws(const Node::Learner& learner) {
  char line[96];
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    const core::RuleInfo<app::Cap> rule = learner.rule(i);
    if (!rule.law || rule.length < 2u) continue;
    core::format_rule(rule.premise, rule.stats, learner.reward_scale(), line, sizeof line);
    console::write("  ");
    console::write(line);
    console::write("\n");
  }
}

}  // namespace

int main() {
  console::select(console::Sink::kUart0);
  if (!board::erase_storage_flash(flash)) {
    console::write("node image: the storage flash did not erase\n");
    return 1;
  }
  const app::NodeInitError e = rig.node.init(synthetic::node_profile(), synthetic::kNodeModule, synthetic::kNodeSeed);
  if (e != app::NodeInitError::kOk) {
    console::write("node image: init refused, error ");
    console::write_unsigned(static_cast<std::uint32_t>(e));
    console::write("\n");
    return 1;
  }
  synthetic::ScriptedPlant plant(kCycles);
  for (std::uint32_t k = 0; k < kCycles; ++k) {
    plant.begin_cycle(rig);
    rig.node.poll();
    plant.end_cycle(rig);
    if ((k + 1) % kReportEvery == 0u) {
      console::write("cycle ");
      console::write_unsigned(k + 1);
      console::write(": common laws ");
      console::write_unsigned(rig.node.common_rules());
      console::write(", specific laws ");
      console::write_unsigned(rig.node.specific_rules());
      console::write(", copies so far ");
      console::write_unsigned(plant.outcome().copies);
      console::write("\n");
    }
  }
  const synthetic::NodeOutcome& o = plant.outcome();
  const app::NodeCounters& c = rig.node.counters();
  console::write("laws (premise length >= 2):\n");
  report_laws(rig.node.learner());
  const std::size_t stack_used = board::stack_high_water_bytes();
  console::write("decisions ");
  console::write_unsigned(c.decisions);
  console::write(", copies in the last quarter ");
  console::write_unsigned(o.copies_last_quarter);
  console::write("/");
  console::write_unsigned(kCycles / 4u);
  console::write(", malformed ");
  console::write_unsigned(c.malformed_frames);
  console::write(", send failures ");
  console::write_unsigned(c.send_failures);
  console::write(", stack used ");
  console::write_unsigned(stack_used);
  console::write(" of ");
  console::write_unsigned(board::stack_reserve_bytes());
  console::write(" bytes\n");
  const bool clean = o.own_samples == kCycles && rig.joint.commands == kCycles && o.other_frames == 0u &&
                     o.decode_failures == 0u && c.malformed_frames == 0u && c.send_failures == 0u &&
                     c.missing_rewards == 0u && stack_used < board::stack_reserve_bytes();
  const bool learned = rig.node.common_rules() >= 2u;

  // Save, restart, resume.
  const protocol::ServiceResponse saved =
      synthetic::ScriptedPlant::ask(rig, protocol::ServiceRequest::save_rules(synthetic::kNodeModule));
  const std::uint32_t before = table_hash(rig.node.learner());
  const std::size_t window = rig.node.learner().window_size();
  const bool restarted =
      rig.node.init(synthetic::node_profile(), synthetic::kNodeModule, synthetic::kNodeSeed) == app::NodeInitError::kOk;
  const app::ImageResult& restored = rig.node.restored();
  const bool resumed = saved.status == protocol::ServiceError::kOk && restarted && restored.ok() &&
                       restored.samples == window && table_hash(rig.node.learner()) == before;
  console::write("save-rules: status ");
  console::write_unsigned(static_cast<std::uint32_t>(saved.status));
  console::write(", ");
  console::write_unsigned(saved.rule);
  console::write(" rules; after a restart: ");
  console::write(app::to_string(restored.error));
  console::write(", ");
  console::write_unsigned(restored.rules);
  console::write(" rules and ");
  console::write_unsigned(restored.samples);
  console::write(" samples restored, table ");
  console::write(table_hash(rig.node.learner()) == before ? "identical\n" : "DIFFERENT\n");

  const bool ok = clean && learned && resumed;
  console::write(ok ? "node image: ok\n" : "node image: FAILED\n");
  return ok ? 0 : 1;
}
