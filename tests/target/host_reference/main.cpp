// The host side of target.learner.planted_rules_match_host: runs the planted scenario with the host compiler and
// prints the same report the target image prints, for both law tests. Exit status: failed expectations.
#include <cstdio>

#include "tests/target/scenarios/planted_scenario.hpp"

namespace {

void write_stdout(const char* text) { std::fputs(text, stdout); }

vertebra::core::Learner<vertebra::scenario::PlantedCap> learner;

}  // namespace

int main() {
  namespace scenario = vertebra::scenario;
  int failures = 0;
  for (const auto test : {vertebra::core::TestKind::kWelch, vertebra::core::TestKind::kFisher}) {
    scenario::PlantedOutcome outcome;
    if (!scenario::run_planted(learner, test, outcome)) {
      std::fputs("host reference: the planted scenario's configuration was refused\n", stderr);
      return 1;
    }
    scenario::report(learner, test, outcome, write_stdout);
    failures += scenario::check_outcome(learner, outcome, write_stdout);
  }
  return failures;
}
