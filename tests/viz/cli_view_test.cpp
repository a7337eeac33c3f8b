// `vertebra view` under Xvfb: it draws --frames N and exits, and its screenshot shows the robot (warm-coloured
// pixels over the grey ground); without a display it says so and exits with status 2; bad flags are named.
#include <gtest/gtest.h>

#include "sim_host/viz/png_file.hpp"
#include "support.hpp"
#include "trajectory_file.hpp"

namespace vertebra::viz::test {
namespace {

using vertebra::test::Outcome;

// `vertebra ARGS` on a virtual X server of its own. xvfb-run -a picks a free display number, but two started at
// the same moment (another suite, another checkout's tests) can pick the same one and one of them fails to start:
// that is tried again, a few times.
Outcome under_xvfb(const std::string& args) {
  Outcome o;
  for (int attempt = 0; attempt < 4; ++attempt) {
    o = vertebra::test::vertebra(args, "", "xvfb-run -a -s '-screen 0 1024x768x24'");
    if (!o.mentions("xvfb-run: error")) break;
  }
  return o;
}

std::size_t robot_pixels(const Image& image) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba c = image.at(x, y);
      if (c.r > 150 && static_cast<int>(c.r) - static_cast<int>(c.b) > 90) ++n;
    }
  }
  return n;
}

TEST(CliView, ScreenshotUnderXvfbShowsTheRobot) {
  const std::string dir = scratch_dir();
  write_row_trajectory(dir + "/trajectory.bin", Row{});
  const Outcome o = under_xvfb("view " + dir + " --frames 5 --size 640x480 --screenshot " + dir + "/shot.png");
  ASSERT_EQ(o.status, 0) << o.output;
  auto shot = read_png(dir + "/shot.png");
  ASSERT_TRUE(shot.ok()) << shot.error().message;
  EXPECT_EQ(shot->width, 640);
  EXPECT_EQ(shot->height, 480);
  EXPECT_GT(robot_pixels(*shot), 1000u) << "no robot in " << dir << "/shot.png";
}

TEST(CliView, GaitRunWithItsLogUnderXvfb) {
  const std::string dir = scratch_dir();
  make_gait_run(dir);
  const Outcome o = under_xvfb("view " + dir + " --frames 3 --camera top --size 320x240 --screenshot " + dir + "/shot.png");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(is_png(dir + "/shot.png"));
}

TEST(CliView, LearningRunWithItsDecisionsUnderXvfb) {
  // A learning run's panel shows each module's deciding rule (decisions.csv) at the time shown.
  const std::string dir = scratch_dir();
  const Outcome l = vertebra::test::vertebra("learn --robot configs/snake6.toml --seconds 3 --seed 5 --overwrite --out " + dir);
  ASSERT_EQ(l.status, 0) << l.output;
  ASSERT_FALSE(read_file(dir + "/decisions.csv").empty());
  const Outcome o = under_xvfb("view " + dir + " --frames 3 --from 1 --size 640x480 --screenshot " + dir + "/shot.png");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(is_png(dir + "/shot.png"));
}

TEST(CliLearnView, LiveViewShowsTheRobotAndTheRunLosesNothing) {
  // The same run with and without the live window: every file is written, and the run is the same run.
  const std::string viewed = scratch_dir("viewed"), plain = scratch_dir("plain");
  const std::string learn = "learn --robot configs/snake6.toml --seconds 3 --seed 5 --overwrite --out ";
  const Outcome o = under_xvfb(learn + viewed + " --view --view-frames 20 --view-screenshot " + viewed + "/shot.png");
  ASSERT_EQ(o.status, 0) << o.output;
  const Outcome p = vertebra::test::vertebra(learn + plain);
  ASSERT_EQ(p.status, 0) << p.output;
  for (const char* file : {"log.csv", "learning.csv", "decisions.csv", "trajectory.bin", "rules/module_1.txt"}) {
    EXPECT_EQ(read_file(viewed + "/" + file), read_file(plain + "/" + file)) << file;
  }
  EXPECT_FALSE(read_file(viewed + "/summary.json").empty());
  auto shot = read_png(viewed + "/shot.png");
  ASSERT_TRUE(shot.ok()) << shot.error().message;
  EXPECT_GT(robot_pixels(*shot), 1000u) << "no robot in " << viewed << "/shot.png";
}

TEST(CliLearnView, FlagsThatNeedViewSaySo) {
  const std::string dir = scratch_dir();
  const std::string learn = "learn --robot configs/snake6.toml --seconds 1 --overwrite --out " + dir;
  const Outcome frames = vertebra::test::vertebra(learn + " --view-frames 3");
  EXPECT_EQ(frames.status, 2);
  EXPECT_TRUE(frames.mentions("--view")) << frames.output;
  const Outcome shot = vertebra::test::vertebra(learn + " --view --view-screenshot x.png");
  EXPECT_EQ(shot.status, 2);
  EXPECT_TRUE(shot.mentions("--view-frames")) << shot.output;
}

TEST(CliLearnView, NoDisplayTheRunGoesOnWithoutAView) {
  const std::string dir = scratch_dir();
  const Outcome o = vertebra::test::vertebra("learn --robot configs/snake6.toml --seconds 1 --overwrite --view --out " + dir,
                                             "DISPLAY= WAYLAND_DISPLAY=");
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(o.mentions("without a view")) << o.output;
  EXPECT_FALSE(read_file(dir + "/summary.json").empty());
}

TEST(CliView, NoDisplayIsAClearError) {
  const std::string dir = scratch_dir();
  write_row_trajectory(dir + "/trajectory.bin", Row{});
  const Outcome o = vertebra::test::vertebra("view " + dir + " --frames 1", "DISPLAY= WAYLAND_DISPLAY=");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(o.mentions("display")) << o.output;
}

TEST(CliView, BadInputSaysWhat) {
  const std::string dir = scratch_dir(), empty = scratch_dir("empty");
  write_row_trajectory(dir + "/trajectory.bin", Row{});
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"view /nonexistent/run", "/nonexistent/run"},
      {"view " + empty, "trajectory.bin"},
      {"view " + dir + " --camera fly", "--camera"},
      {"view " + dir + " --screenshot x.png", "--frames"},
      {"view " + dir + " --size 10", "--size"},
      {"view " + dir + " --speed 0", "--speed"},
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra::test::vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(o.mentions(c.mention)) << c.args << " should mention " << c.mention << "\n" << o.output;
  }
}

}  // namespace
}  // namespace vertebra::viz::test
