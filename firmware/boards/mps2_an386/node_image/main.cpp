// The node image: the module firmware itself, app::ModuleNode, as module 2 of the 5-joint snake, linked in the
// node MCU layout (see CMakeLists.txt). The mps2-an386 has no CAN controller, so the node's port is a
// LoopbackCanPort and the board's scripted plant (synthetic/scripted_plant.hpp) plays the plant and the other
// four modules through it. Reports on UART 0; ends through semihosting with status 0 when the run was clean
// (one SAMPLE and one joint command per cycle, nothing malformed, the stack within its reserve) and the node
// learned the copy laws.
#include <cstdint>

#include "firmware/app/module_node.hpp"
#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/loopback_can_port.hpp"
#include "firmware/boards/mps2_an386/synthetic/scripted_plant.hpp"
#include "firmware/core/format.hpp"

namespace {

namespace app = vertebra::app;
namespace board = vertebra::board;
namespace console = vertebra::board::console;
namespace core = vertebra::core;
namespace synthetic = vertebra::board::synthetic;

constexpr std::uint32_t kCycles = 600;
constexpr std::uint32_t kReportEvery = 150;

// Between two polls the script delivers six frames (SYNC, REWARD, four SAMPLEs) and the node sends at most four
// (SAMPLE, STATUS summary, an error page, a service response).
using Port = board::LoopbackCanPort<16>;
using Node = app::ModuleNode<Port, synthetic::ScriptedJoint, synthetic::ScriptedClock>;

struct Rig {
  Port port{};
  synthetic::ScriptedJoint joint{};
  synthetic::ScriptedClock clock{};
  Node node{port, joint, clock};
};

Rig rig;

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
  console::write(clean && learned ? "node image: ok\n" : "node image: FAILED\n");
  return clean && learned ? 0 : 1;
}
