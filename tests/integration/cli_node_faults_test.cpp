// `vertebra node` and `vertebra hil` take frame loss and jitter (and hil --kill and --revive) with the same checks
// and the same errors as `vertebra learn`: a bad value exits with status 2 and a message naming the flag, before
// any socket is opened or process started (so these need no CAN interface).
#include <gtest/gtest.h>

#include <string>

#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

using vertebra::test::mentions;
using vertebra::test::Outcome;
using vertebra::test::vertebra;

TEST(CliNodeFaults, HelpNamesTheFlags) {
  const Outcome node = vertebra("node --help");
  EXPECT_EQ(node.status, 0);
  const Outcome hil = vertebra("hil --help");
  EXPECT_EQ(hil.status, 0);
  for (const char* flag : {"--frame-loss", "--jitter", "--faulty-frames", "wall-clock"}) {
    EXPECT_TRUE(mentions(node, flag)) << "node --help lacks " << flag;
    EXPECT_TRUE(mentions(hil, flag)) << "hil --help lacks " << flag;
  }
  for (const char* flag : {"--kill", "--revive"}) EXPECT_TRUE(mentions(hil, flag)) << "hil --help lacks " << flag;
}

TEST(CliNodeFaults, BadValuesExitWithTwoAndNameTheFlag) {
  const std::string dir = scratch_dir();
  // vcan0 need not exist: the flags are refused before the interface is opened.
  const std::string node = "node --iface vcan0 --id 2 --robot configs/snake6.toml ";
  const std::string hil = "hil --iface vcan0 --robot configs/snake6.toml --seconds 1 --out " + dir + "/run ";
  const struct {
    std::string args;
    std::string mention;
  } frame_cases[] = {
      {"--frame-loss lots", "--frame-loss"},
      {"--frame-loss 1.5", "--frame-loss 1.5: a probability in [0, 1) is needed"},
      {"--frame-loss -0.1", "--frame-loss -0.1: a probability in [0, 1) is needed"},
      {"--frame-loss nan", "--frame-loss"},
      {"--jitter 0.5", "--jitter 0.5: seconds in [0, 0.1)"},
      {"--jitter -1", "--jitter -1: seconds in [0, 0.1)"},
      {"--frame-loss 0.1 --faulty-frames reward,sync,bogus",
       "--faulty-frames reward,sync,bogus: \"bogus\" is not a message type"},
      {"--faulty-frames reward", "--faulty-frames reward: it only narrows --frame-loss or --jitter"},
  };
  for (const std::string& base : {node, hil}) {
    for (const auto& c : frame_cases) {
      const Outcome o = vertebra(base + c.args);
      EXPECT_EQ(o.status, 2) << base + c.args << "\n" << o.output;
      EXPECT_TRUE(mentions(o, c.mention)) << base + c.args << "\n" << o.output;
    }
  }
  const struct {
    std::string args;
    std::string mention;
  } hil_cases[] = {
      {"--kill 3", "--kill: '3' is not MODULE@SECONDS"},
      {"--kill x@2", "--kill"},
      {"--kill 9@1", "--kill 9@1: module 9 is not one of the robot's (1..5)"},
      {"--kill 3@nan", "--kill 3@nan: the time must be a finite number"},
      {"--revive 3", "--revive: '3' is not MODULE@SECONDS"},
      {"--revive 3@0.5", "--revive 3@0.5: module 3 is not stopped before then"},
      {"--kill 3@1 --revive 3@0.5", "--revive 3@0.5: module 3 is not stopped before then"},
      {"--kill 3@0.5 --revive 6@0.7", "--revive 6@0.7: module 6 is not one of the robot's (1..5)"},
      {"--kill 3@1 --nodes qemu", "are for host nodes"},
      {"--frame-loss 0.05 --nodes qemu", "are for host nodes"},
  };
  for (const auto& c : hil_cases) {
    const Outcome o = vertebra(hil + c.args);
    EXPECT_EQ(o.status, 2) << hil + c.args << "\n" << o.output;
    EXPECT_TRUE(mentions(o, c.mention)) << hil + c.args << "\n" << o.output;
  }
  // `node` has no --kill: a node is killed from outside.
  const Outcome o = vertebra(node + "--kill 3@1");
  EXPECT_NE(o.status, 0) << o.output;
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
