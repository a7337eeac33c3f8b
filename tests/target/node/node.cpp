// The module node (app::ModuleNode) on the target: driven through its CAN port by the scripted plant of
// tests/target/scenarios/node_scenario.hpp, it learns the copy rules, sends one SAMPLE and commands its joint
// once per cycle, saves its learner image to two-sector flash when asked, and a restarted node resumes from it
// with the same table.
// The report of the first case is compared with the host's by target.node.report_matches_host.
#include <cstdint>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/stack_paint.hpp"
#include "firmware/boards/mps2_an386/tick_counter.hpp"
#include "tests/target/harness/target_test.hpp"
#include "tests/target/scenarios/node_scenario.hpp"

namespace {

namespace scenario = vertebra::scenario;
namespace protocol = vertebra::protocol;
namespace app = vertebra::app;

void write_console(const char* text) { vertebra::board::console::write(text); }

// Every rule of two learners: premise, law flag and exact statistics.
bool same_rules(const scenario::ScenarioNode::Learner& a, const scenario::ScenarioNode::Learner& b) {
  if (a.rule_count() != b.rule_count()) return false;
  for (std::size_t i = 0; i < a.rule_count(); ++i) {
    const auto x = a.rule(i);
    const auto y = b.rule(i);
    if (!(x.premise == y.premise) || x.law != y.law || !(x.stats == y.stats)) return false;
  }
  return a.window_stats() == b.window_stats();
}

scenario::NodeRig first;
scenario::NodeRig second;

void check_clean_run(const scenario::NodeRig& rig, const scenario::NodeOutcome& o, std::uint32_t cycles) {
  VCHECK(o.init_ok);
  VCHECK_EQ(o.cycles, cycles);
  VCHECK_EQ(o.joint_commands, cycles);
  VCHECK_EQ(o.own_samples, cycles);
  VCHECK_EQ(o.other_frames, 0u);
  VCHECK_EQ(o.decode_failures, 0u);
  VCHECK_EQ(rig.node.counters().malformed_frames, 0u);
  VCHECK_EQ(rig.node.counters().send_failures, 0u);
  VCHECK_EQ(rig.node.counters().missing_rewards, 0u);
  VCHECK_EQ(rig.node.counters().missing_samples, 0u);
}

}  // namespace

VTEST(Node, LearnsToCopyFromTheScriptedPlant) {
  const scenario::NodeOutcome o = scenario::run_node(first, scenario::kNodeCycles);
  scenario::report_node(first, o, "run", write_console);
  check_clean_run(first, o, scenario::kNodeCycles);
  VCHECK(first.node.common_rules() >= 2u);
  // In the last quarter the node copies its feeder almost always (exploration is 2%).
  VCHECK(o.copies_last_quarter * 10u >= (scenario::kNodeCycles / 4u) * 8u);
}

VTEST(Node, SavesItsImageAndARestartedNodeResumes) {
  const scenario::NodeOutcome o = scenario::run_node(first, 300);
  check_clean_run(first, o, 300);
  const protocol::ServiceResponse saved = scenario::ask(first, protocol::ServiceRequest::save_rules(scenario::kNodeModule));
  VCHECK_EQ(saved.status, protocol::ServiceError::kOk);
  VCHECK_EQ(saved.rule, first.node.learner().rule_count());
  // The restarted module: a new node on the same flash.
  second.flash_memory = first.flash_memory;
  VREQUIRE(second.node.init(scenario::node_profile(), scenario::kNodeModule, scenario::kNodeSeed) ==
           app::NodeInitError::kOk);
  VCHECK(second.node.restored().ok());
  VCHECK_EQ(second.node.restored().samples, first.node.learner().window_size());
  VCHECK(same_rules(second.node.learner(), first.node.learner()));
  // Erased, the next start is a fresh one.
  VCHECK_EQ(scenario::ask(second, protocol::ServiceRequest::erase_rules(scenario::kNodeModule)).status,
            protocol::ServiceError::kOk);
  VREQUIRE(second.node.init(scenario::node_profile(), scenario::kNodeModule, scenario::kNodeSeed) ==
           app::NodeInitError::kOk);
  VCHECK(second.node.restored().error == app::ImageError::kEmpty);
  VCHECK_EQ(second.node.learner().window_size(), 0u);
}

// The cost of the node's control cycle (poll(): the frames of one cycle, the learning slice, the decision, the
// SAMPLE and STATUS frames), printed for docs/target.md; under -icount shift=0 ticks x 40 = instructions.
VTEST(Node, CycleCost) {
  first.joint.commands = 0;
  const app::RobotProfile profile = scenario::node_profile();
  vertebra::board::paint_stack();
  VREQUIRE(first.node.init(profile, scenario::kNodeModule, scenario::kNodeSeed) == app::NodeInitError::kOk);
  const std::size_t init_stack = vertebra::board::stack_high_water_bytes();
  constexpr std::uint32_t kWarmup = 1700;  // a full window (8,500 samples offered for 8,192) and the copy laws
  constexpr std::uint32_t kMeasured = 100;
  scenario::ScriptedPlant script(kWarmup + kMeasured);
  std::uint32_t worst = 0;
  std::uint64_t total = 0;
  std::size_t poll_stack = 0;
  for (std::uint32_t k = 0; k < kWarmup + kMeasured; ++k) {
    script.begin_cycle(first);
    if (k == kWarmup) vertebra::board::paint_stack();
    const std::uint32_t t0 = vertebra::board::TickCounter::now();
    first.node.poll();
    const std::uint32_t t = vertebra::board::TickCounter::now() - t0;
    if (k + 1 == kWarmup + kMeasured) poll_stack = vertebra::board::stack_high_water_bytes();
    script.end_cycle(first);
    if (k < kWarmup) continue;
    total += t;
    if (t > worst) worst = t;
  }
  scenario::NodeOutcome outcome = script.outcome();
  outcome.init_ok = true;
  check_clean_run(first, outcome, kWarmup + kMeasured);
  write_console("node poll() ticks per cycle: mean ");
  vertebra::board::console::write_unsigned(static_cast<std::uint32_t>(total / kMeasured));
  write_console(", worst ");
  vertebra::board::console::write_unsigned(worst);
  write_console(" (x40 = instructions under -icount shift=0)\n");
  write_console("main stack used, with this test's frames: init() ");
  vertebra::board::console::write_unsigned(init_stack);
  write_console(" bytes, poll() ");
  vertebra::board::console::write_unsigned(poll_stack);
  write_console(" bytes\n");
  VCHECK(worst > 0u);
}
