// Charts: tick values, and a figure saved as a PNG that cairo reads back at the figure's size with more than a
// background in it, and as a finished SVG; an unwritable place is an Error naming the file. PNG files of
// images keep their pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim_host/viz/chart.hpp"
#include "sim_host/viz/png_file.hpp"
#include "support.hpp"

namespace vertebra::viz::test {
namespace {

Figure two_panel_figure() {
  Figure f;
  f.title = "a test figure";
  f.width = 400;
  Panel a;
  a.title = "a line";
  a.x_label = "x";
  a.y_label = "y";
  Series s;
  s.label = "y = x";
  s.x = {0, 1, 2, 3};
  s.y = {0, 1, 2, 3};
  a.series.push_back(s);
  a.markers.push_back({"end", 3, 3, {200, 0, 0, 255}, 4});
  Panel b = a;
  b.title = "the same, dashed, square";
  b.series[0].dashed = true;
  b.equal_aspect = true;
  f.panels = {a, b};
  return f;
}

void expect_ticks(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << "tick " << i;
}

// cairo numbers its SVG surfaces per process; everything else in the file follows from the drawing.
std::string without_surface_ids(std::string svg) {
  for (std::size_t at = svg.find("id=\"surface"); at != std::string::npos; at = svg.find("id=\"surface", at + 1)) {
    const std::size_t end = svg.find('"', at + 4);
    svg.erase(at, end - at);
  }
  return svg;
}

TEST(NiceTicks, StepsOfOneTwoOrFive) {
  expect_ticks(nice_ticks(0.0, 1.0, 5), {0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
  expect_ticks(nice_ticks(-3.0, 7.0, 2), {0.0, 5.0});
  expect_ticks(nice_ticks(0.0, 60.0, 6), {0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0});
  EXPECT_TRUE(nice_ticks(1.0, 1.0).empty());
  EXPECT_TRUE(nice_ticks(0.0, std::numeric_limits<double>::infinity()).empty());
}

TEST(SaveFigure, WritesAPngOfTheFigureSizeAndAnSvg) {
  const std::string dir = scratch_dir();
  const Figure f = two_panel_figure();
  ASSERT_TRUE(save_figure(f, dir + "/figure").ok());
  ASSERT_TRUE(is_png(dir + "/figure.png"));
  ASSERT_TRUE(is_svg(dir + "/figure.svg"));
  auto image = read_png(dir + "/figure.png");
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, figure_size(f).first);
  EXPECT_EQ(image->height, figure_size(f).second);
  EXPECT_GT(distinct_colours(*image), 10u) << "a blank or one-colour picture";
  EXPECT_EQ(image->at(0, 0), (Rgba{255, 255, 255, 255})) << "the background is white";
}

TEST(SaveFigure, SameFigureSameBytes) {
  const std::string dir = scratch_dir();
  ASSERT_TRUE(save_figure(two_panel_figure(), dir + "/a").ok());
  ASSERT_TRUE(save_figure(two_panel_figure(), dir + "/b").ok());
  EXPECT_EQ(read_file(dir + "/a.png"), read_file(dir + "/b.png"));
  EXPECT_EQ(without_surface_ids(read_file(dir + "/a.svg")), without_surface_ids(read_file(dir + "/b.svg")));
}

TEST(SaveFigure, UnwritablePlaceNamesTheFile) {
  auto ok = save_figure(two_panel_figure(), "/proc/vertebra-no-such-dir/figure");
  ASSERT_FALSE(ok.ok());
  EXPECT_NE(ok.error().message.find("/proc/vertebra-no-such-dir/figure.png"), std::string::npos) << ok.error().message;
}

TEST(SaveFigure, EmptyPanelsAndNonFiniteValuesStillDraw) {
  const std::string dir = scratch_dir();
  Figure f;
  f.panels.push_back(Panel{});
  Panel odd;
  Series s;
  s.x = {0, 1, 2, 3};
  s.y = {std::nan(""), std::numeric_limits<double>::infinity(), 1.0, 1.0};
  odd.series.push_back(s);
  f.panels.push_back(odd);
  ASSERT_TRUE(save_figure(f, dir + "/odd").ok());
  EXPECT_TRUE(is_png(dir + "/odd.png"));
}

TEST(PngFile, KeepsThePixels) {
  const std::string dir = scratch_dir();
  Image image(3, 2, {10, 20, 30, 255});
  image.set(2, 1, {250, 0, 5, 255});
  ASSERT_TRUE(write_png(dir + "/i.png", image).ok());
  auto back = read_png(dir + "/i.png");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->width, 3);
  EXPECT_EQ(back->height, 2);
  EXPECT_EQ(back->rgba, image.rgba);
}

TEST(PngFile, ErrorsNameTheFile) {
  const std::string dir = scratch_dir();
  auto missing = read_png(dir + "/none.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(dir + "/none.png"), std::string::npos);
  write_file(dir, "text.png", "not a png at all");
  auto text = read_png(dir + "/text.png");
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().message.find("text.png"), std::string::npos);
  EXPECT_FALSE(write_png(dir + "/empty.png", Image{}).ok());
}

TEST(SideBySide, PutsImagesLeftToRightWithAGap) {
  const Image a(2, 2, {255, 0, 0, 255}), b(3, 1, {0, 0, 255, 255});
  const Image s = side_by_side({a, b}, 1, {0, 0, 0, 255});
  EXPECT_EQ(s.width, 6);
  EXPECT_EQ(s.height, 2);
  EXPECT_EQ(s.at(1, 1), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(s.at(2, 0), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(s.at(3, 0), (Rgba{0, 0, 255, 255}));
  EXPECT_EQ(s.at(3, 1), (Rgba{0, 0, 0, 255}));
}

}  // namespace
}  // namespace vertebra::viz::test
