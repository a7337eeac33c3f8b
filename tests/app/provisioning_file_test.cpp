// The provisioning record of the shipped robots, built from their robot files as `vertebra node` builds its
// node's inputs (sim_host/hil/provisioning_file.hpp: the [neurons] and [learner] tables, the node's cycle
// timeout, lockstep::module_seed), round-trips exactly for every module; the host's writer puts exactly that
// record in a file, and refuses paths it cannot write and records a module would refuse.
#include "sim_host/hil/provisioning_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "firmware/app/provisioning_record.hpp"
#include "provisioning_support.hpp"
#include "sim_host/hil/node_runner.hpp"
#include "sim_host/lockstep/learn_runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/robot_config.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch.hpp"

namespace vertebra::app::test {
namespace {

namespace hil = sim::hil;

const std::filesystem::path& scratch_root() {
  static const std::filesystem::path root = vertebra::test::scratch_root_for("app");
  return root;
}
::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new vertebra::test::ScratchCleanup(scratch_root()));

std::string scratch_dir() { return vertebra::test::test_scratch_dir(scratch_root(), "", true); }

// The profile `vertebra node --robot configs/<name>.toml` runs.
RobotProfile shipped_profile(const std::string& name) {
  auto loaded = sim::load_robot_config(vertebra::test::source_path("configs/" + name + ".toml"));
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  if (!loaded.ok()) return RobotProfile{};
  auto profile = sim::lockstep::load_profile(loaded.value());
  EXPECT_TRUE(profile.ok()) << (profile.ok() ? "" : profile.error().message);
  return profile.ok() ? profile.value() : RobotProfile{};
}

TEST(ProvisioningFile, TheShippedRobotsRoundTripForEveryModule) {
  const std::uint32_t timeout = hil::NodeOptions{}.cycle_timeout_us;
  for (const char* name : {"snake6", "multiped6"}) {
    const RobotProfile robot = shipped_profile(name);
    ASSERT_EQ(robot.validate(), ProfileError::kOk) << name;
    ASSERT_EQ(robot.modules, std::string(name) == "snake6" ? 5 : 6) << name;  // a snake's joints, a multiped's modules
    for (int module = 1; module <= robot.modules; ++module) {
      auto p = hil::node_provisioning(robot, module, 17, timeout);
      ASSERT_TRUE(p.ok()) << p.error().message;
      // What run_node() gives node.init(): the robot's profile but for the node's cycle timeout.
      EXPECT_EQ(p->module, module);
      EXPECT_EQ(p->node_seed, sim::lockstep::module_seed(17, module));
      EXPECT_EQ(p->profile.cycle_timeout_us, timeout);
      RobotProfile expected = robot;
      expected.cycle_timeout_us = timeout;
      EXPECT_TRUE(same_profile(p->profile, expected));
      expect_round_trip(*p);
    }
  }
}

TEST(ProvisioningFile, AModuleTheRobotDoesNotHaveIsAnError) {
  const RobotProfile robot = shipped_profile("snake6");  // 5 joints
  for (const int module : {0, 6, -1}) {
    auto p = hil::node_provisioning(robot, module, 1, 20000);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error().message, "--id " + std::to_string(module) + ": the robot has modules 1..5");
  }
}

TEST(ProvisioningFile, TheFileHoldsTheRecordAndDecodesBack) {
  const std::string dir = scratch_dir();
  for (const char* name : {"snake6", "multiped6"}) {
    auto p = hil::node_provisioning(shipped_profile(name), 3, 42, 250000);
    ASSERT_TRUE(p.ok());
    const std::string path = dir + "/" + name + ".provisioning";
    const auto written = hil::write_provisioning_file(path, *p);
    ASSERT_TRUE(written.ok()) << written.error().message;
    const std::string text = vertebra::test::read_file(path);
    const Bytes bytes(text.begin(), text.end());
    EXPECT_EQ(bytes, encoded(*p));
    ASSERT_EQ(bytes.size(), kProvisioningBytes);
    Provisioning back = sentinel();
    ASSERT_EQ(decode_provisioning(bytes.data(), bytes.size(), back), ProvisioningError::kOk);
    EXPECT_TRUE(same_provisioning(back, *p));
    // Written again over the first, the file is the new record alone.
    auto other = hil::node_provisioning(shipped_profile(name), 1, 43, 250000);
    ASSERT_TRUE(hil::write_provisioning_file(path, *other).ok());
    const std::string again = vertebra::test::read_file(path);
    EXPECT_EQ(Bytes(again.begin(), again.end()), encoded(*other));
  }
}

TEST(ProvisioningFile, APathThatCannotBeWrittenIsAnErrorNamingItAndWhy) {
  const std::string path = scratch_dir() + "/no/such/dir/module.provisioning";
  auto p = hil::node_provisioning(snake_step_profile(6), 1, 1, 20000);
  ASSERT_TRUE(p.ok());
  const auto written = hil::write_provisioning_file(path, *p);
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find(path), std::string::npos) << written.error().message;
  EXPECT_NE(written.error().message.find("No such file or directory"), std::string::npos) << written.error().message;
}

TEST(ProvisioningFile, ARecordTheModuleWouldRefuseIsNotWritten) {
  const std::string path = scratch_dir() + "/module.provisioning";
  Provisioning no_module{0, 1, snake_step_profile(6)};
  auto written = hil::write_provisioning_file(path, no_module);
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find(to_string(ProvisioningError::kBadModule)), std::string::npos)
      << written.error().message;
  Provisioning no_timeout{1, 1, snake_step_profile(6)};
  no_timeout.profile.cycle_timeout_us = 0;
  written = hil::write_provisioning_file(path, no_timeout);
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find(to_string(ProfileError::kBadTimeout)), std::string::npos)
      << written.error().message;
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace vertebra::app::test
