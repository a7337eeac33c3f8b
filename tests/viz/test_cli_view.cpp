// `vertebra view` under Xvfb: it draws --frames N and exits, and its screenshot shows the robot (warm-coloured
// pixels over the grey ground); without a display it says so and exits with status 2; bad flags are named.
#include <gtest/gtest.h>

#include "sim_host/viz/png_file.hpp"
#include "support.hpp"
#include "trajectory_file.hpp"

namespace vertebra::viz::test {
namespace {

using vertebra::test::Outcome;

// `vertebra view ARGS` on a virtual X server of its own.
Outcome view_under_xvfb(const std::string& args) {
  const std::string command = std::string("cd ") + VERTEBRA_SOURCE_DIR + " && xvfb-run -a -s '-screen 0 1024x768x24' " +
                              VERTEBRA_CLI + " view " + args + " 2>&1";
  Outcome outcome;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) outcome.output.append(buffer, n);
  const int status = pclose(pipe);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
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
  const Outcome o = view_under_xvfb(dir + " --frames 5 --size 640x480 --screenshot " + dir + "/shot.png");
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
  const Outcome o = view_under_xvfb(dir + " --frames 3 --camera top --size 320x240 --screenshot " + dir + "/shot.png");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(is_png(dir + "/shot.png"));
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
