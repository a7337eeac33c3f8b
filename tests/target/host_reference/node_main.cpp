// The host side of target.node.report_matches_host: the node scenario built with the host compiler, printing
// the report the target image prints. Exit status: 1 if the node refused its profile.
#include <cstdio>

#include "tests/target/scenarios/node_scenario.hpp"

namespace {

void write_stdout(const char* text) { std::fputs(text, stdout); }

vertebra::scenario::NodeRig rig;

}  // namespace

int main() {
  namespace scenario = vertebra::scenario;
  const scenario::NodeOutcome outcome = scenario::run_node(rig, scenario::kNodeCycles);
  if (!outcome.init_ok) {
    std::fputs("host reference: the node refused its profile\n", stderr);
    return 1;
  }
  scenario::report_node(rig, outcome, "run", write_stdout);
  return 0;
}
