// The offscreen renderer: a frame of a fixed trajectory (a straight row of boxes) has robot-coloured pixels
// where the camera projects the boxes' centres and ground elsewhere, for every camera; frame times; the strip.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "sim_host/viz/frame_renderer.hpp"
#include "sim_host/viz/png_file.hpp"
#include "support.hpp"
#include "trajectory_file.hpp"

namespace vertebra::viz {
// How gtest names a camera in the test list ("follow", not its bytes).
inline void PrintTo(CameraMode mode, std::ostream* os) { *os << to_string(mode); }
}  // namespace vertebra::viz

namespace vertebra::viz::test {
namespace {

// The scene's module colours are warm (orange, red): far more red than blue. Ground, sky, grid and the trail are
// grey or blue.
bool robot_coloured(Rgba c) { return c.r > 150 && static_cast<int>(c.r) - static_cast<int>(c.b) > 90; }

SceneSource row_source(const std::string& dir, const Row& row) {
  write_row_trajectory(dir + "/trajectory.bin", row);
  auto run = load_run(dir, {.trajectory = true, .log = false});
  EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.error().message);
  return SceneSource(run.ok() ? std::move(run.value()) : RunData{});
}

// Where the camera puts world point p in a width x height picture (x right, y down).
glm::vec2 project(const CameraMatrices& m, glm::vec3 p, int width, int height) {
  const glm::vec4 clip = m.projection * m.view * glm::vec4(p, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x + 1.0f) / 2.0f * static_cast<float>(width), (1.0f - ndc.y) / 2.0f * static_cast<float>(height)};
}

class RenderTest : public ::testing::TestWithParam<CameraMode> {};

TEST_P(RenderTest, RobotPixelsWhereTheBodiesAre) {
  const std::string dir = scratch_dir();
  const Row row;
  const SceneSource source = row_source(dir, row);
  ASSERT_FALSE(source.empty());
  constexpr int kWidth = 320, kHeight = 240;
  auto renderer = FrameRenderer::create(kWidth, kHeight);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  CameraState camera;
  camera.mode = GetParam();
  const double t = 1.0;
  const Scene scene = source.at(t);
  ASSERT_EQ(scene.boxes.size(), 6u);
  const Image frame = (*renderer)->render(scene, camera);
  ASSERT_EQ(frame.width, kWidth);
  ASSERT_EQ(frame.height, kHeight);
  EXPECT_GT(distinct_colours(frame), 50u) << "blank or flat";
  ASSERT_TRUE(write_png(dir + "/frame.png", frame).ok());  // kept for a look when the test fails

  const CameraMatrices m = camera_matrices(camera, scene, static_cast<float>(kWidth) / kHeight);
  for (int i = 0; i < row.boxes; ++i) {
    float c[3];
    row_box_centre(row, i, t, c);
    // The top face's centre is what every camera sees of a box on the ground.
    const glm::vec2 p = project(m, {c[0], c[1], row.height}, kWidth, kHeight);
    ASSERT_TRUE(p.x >= 0 && p.y >= 0 && p.x < kWidth && p.y < kHeight) << "box " << i << " off the picture";
    const Rgba seen = frame.at(static_cast<int>(p.x), static_cast<int>(p.y));
    EXPECT_TRUE(robot_coloured(seen)) << "box " << i << " at (" << p.x << ", " << p.y << ") is (" << int{seen.r} << ", "
                                      << int{seen.g} << ", " << int{seen.b} << ")";
  }
  // Well away from the robot: ground or sky, not robot.
  for (const auto& [x, y] : {std::pair{2, 2}, std::pair{kWidth - 3, 2}, std::pair{2, kHeight - 3}}) {
    EXPECT_FALSE(robot_coloured(frame.at(x, y))) << "corner (" << x << ", " << y << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Cameras, RenderTest,
                         ::testing::Values(CameraMode::kFollow, CameraMode::kTop, CameraMode::kSide),
                         [](const auto& param_info) { return std::string(to_string(param_info.param)); });

TEST(Render, SameSceneSamePixels) {
  const std::string dir = scratch_dir();
  const SceneSource source = row_source(dir, Row{});
  auto renderer = FrameRenderer::create(160, 120);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const CameraState camera;
  EXPECT_EQ((*renderer)->render(source.at(0.5), camera).rgba, (*renderer)->render(source.at(0.5), camera).rgba);
}

TEST(Render, FrameTimes) {
  const auto video = video_frame_times(0.0, 2.0, 10);
  ASSERT_EQ(video.size(), 20u);
  EXPECT_DOUBLE_EQ(video[1], 0.1);
  EXPECT_EQ(video_frame_times(1.0, 1.0, 30).size(), 1u);
  const auto strip = strip_frame_times(1.0, 2.0, 3);
  EXPECT_EQ(strip, (std::vector<double>{1.0, 1.5, 2.0}));
}

TEST(Render, SpanIsClampedAndChecked) {
  const std::string dir = scratch_dir();
  const SceneSource source = row_source(dir, Row{});
  RenderOptions options;
  options.to = 100.0;
  auto span = render_span(source, options);
  ASSERT_TRUE(span.ok());
  EXPECT_DOUBLE_EQ(span->second, 2.0);
  options.from = 50.0;
  EXPECT_FALSE(render_span(source, options).ok());
}

TEST(Render, StripIsNPicturesWide) {
  const std::string dir = scratch_dir();
  const SceneSource source = row_source(dir, Row{});
  RenderOptions options;
  options.width = 100;
  options.height = 80;
  ASSERT_TRUE(render_strip(source, options, 4, dir + "/strip.png").ok());
  auto strip = read_png(dir + "/strip.png");
  ASSERT_TRUE(strip.ok()) << strip.error().message;
  EXPECT_EQ(strip->width, 4 * 100 + 3 * 4);
  EXPECT_EQ(strip->height, 80);
}

}  // namespace
}  // namespace vertebra::viz::test
