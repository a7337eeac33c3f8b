// `vertebra render`: an MP4 that ffprobe reads with the expected frame count and duration; a strip PNG; bad
// input (missing run, no trajectory, a corrupt one, bad flags) and a machine without EGL give status 2 and a
// message that says what.
#include <gtest/gtest.h>

#include <cstdlib>

#include "sim_host/viz/png_file.hpp"
#include "support.hpp"
#include "trajectory_file.hpp"

namespace vertebra::viz::test {
namespace {

using vertebra::test::Outcome;
using vertebra::test::vertebra;

// ffprobe's answer for the video stream of `path`: codec, duration and frames, one a line.
std::string probe(const std::string& path) {
  return vertebra::test::run_shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                   "stream=nb_read_frames,duration,codec_name -of default=nw=1:nk=1 " + path + " 2>&1")
      .output;
}

TEST(CliRender, Mp4HasTheFramesAndDuration) {
  const std::string dir = scratch_dir();
  write_row_trajectory(dir + "/trajectory.bin", Row{});  // 2 s
  const Outcome o = vertebra("render " + dir + " --out " + dir + "/video/run.mp4 --fps 12 --size 160x120 --from 0.5");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(o.mentions("18 frames")) << o.output;
  EXPECT_EQ(probe(dir + "/video/run.mp4"), "h264\n1.500000\n18\n");
}

TEST(CliRender, StripOfAGaitRun) {
  const std::string dir = scratch_dir();
  make_gait_run(dir);
  const Outcome o = vertebra("render " + dir + " --strip 3 --size 120x90 --camera top --out " + dir + "/strip.png");
  ASSERT_EQ(o.status, 0) << o.output;
  auto strip = read_png(dir + "/strip.png");
  ASSERT_TRUE(strip.ok()) << strip.error().message;
  EXPECT_EQ(strip->width, 3 * 120 + 2 * 4);
  EXPECT_GT(distinct_colours(*strip), 50u);
}

TEST(CliRender, BadInputSaysWhat) {
  const std::string dir = scratch_dir(), empty = scratch_dir("empty"), bad = scratch_dir("bad");
  write_row_trajectory(dir + "/trajectory.bin", Row{});
  write_file(bad, "trajectory.bin", "VTRAJ\0\0\0 but cut short");
  const std::string out = " --out " + dir + "/x.mp4";
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"render /nonexistent/run" + out, "/nonexistent/run"},
      {"render " + empty + out, "trajectory.bin"},
      {"render " + bad + out, "trajectory.bin"},
      {"render " + dir, "--out"},
      {"render " + dir + " --out " + dir + "/x.avi", ".mp4"},
      {"render " + dir + " --strip 3 --out " + dir + "/x.mp4", ".png"},
      {"render " + dir + out + " --size big", "--size"},
      {"render " + dir + out + " --size 161x120", "even"},
      {"render " + dir + out + " --size 4x4", "--size"},
      {"render " + dir + out + " --camera orbit", "--camera"},
      {"render " + dir + out + " --fps 0", "--fps"},
      {"render " + dir + out + " --from 9", "--from"},
      {"render " + dir + out + " --from 1 --to 0.5", "--to"},
      {"render " + dir + " --out /proc/no/such/x.mp4", "/proc/no/such"},
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(o.mentions(c.mention)) << c.args << " should mention " << c.mention << "\n" << o.output;
  }
}

TEST(CliRender, NoEglIsAClearError) {
  // glvnd finds no EGL vendor library at all: what a machine without Mesa's EGL looks like.
  const std::string dir = scratch_dir();
  write_row_trajectory(dir + "/trajectory.bin", Row{});
  const Outcome o = vertebra("render " + dir + " --out " + dir + "/x.mp4", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(o.mentions("EGL")) << o.output;
}

}  // namespace
}  // namespace vertebra::viz::test
