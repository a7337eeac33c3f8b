// The example's own test: after training, the module takes step 2 on grippy ground and step 0 on slippery
// ground, each by a law that names the ground; the rule records decode to what was learned; the same seed gives
// the same bytes.
#include <cstdio>

#include "ground_scenario.hpp"

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    std::printf("FAILED: %s\n", what);
    ++failures;
  }
}

}  // namespace

int main() {
  using namespace ground_example;
  const Outcome first = train_and_ask(1000, 7);
  check(first.configured, "the learner accepts the network and the parameters");
  const std::uint8_t best[kGrounds] = {2, 0};
  const char* names[kGrounds] = {"grippy", "slippery"};
  for (std::uint8_t g = 0; g < kGrounds; ++g) {
    const Answer& a = first.on[g];
    char text[96];
    describe(a, text, sizeof text);
    std::printf("%-8s step %u by %s\n", names[g], a.decision.output, a.decision.random ? "chance" : text);
    check(a.decision.output == best[g], "the best step for the ground");
    check(a.decision.law && !a.decision.random, "chosen by a law");
    check(a.decision.premise.levels[0] == g, "the law names the ground");
    check(a.recorded, "the rule fits the bus's rule record");
    vertebra::protocol::RuleRecord decoded;
    check(vertebra::protocol::decode_rule_record(a.record, decoded).ok(), "the rule record decodes");
    check(decoded.output == best[g] && decoded.inputs[0] == g && decoded.law, "the record says what was learned");
  }
  const Outcome again = train_and_ask(1000, 7);
  for (std::uint8_t g = 0; g < kGrounds; ++g) {
    check(again.on[g].record == first.on[g].record && again.on[g].record_crc == first.on[g].record_crc,
          "the same seed gives the same rule bytes");
  }
  std::printf("%zu rules; %s\n", first.rules, failures == 0 ? "passed" : "FAILED");
  return failures == 0 ? 0 : 1;
}
