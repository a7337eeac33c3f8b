// `vertebra learn --images DIR` (LearnOptions::images): after the last cycle every module saves its learner
// image through the service request, a second run restores them and starts from the saved rules and window,
// a dead module's image is not saved, and an image that does not fit (corrupt, or another module's) is never
// overwritten: the run is refused before it starts, or, with fresh_images, the image is moved aside.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/lockstep/image_files.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

// common_rules + specific_rules in the first data row of DIR/learning.csv (-1 when the file has no such row).
double laws_in_first_row(const std::string& dir) {
  const std::vector<std::vector<std::string>> rows = read_csv(dir + "/learning.csv");
  if (rows.size() < 2) return -1.0;
  double sum = 0.0;
  int found = 0;
  for (std::size_t i = 0; i < rows[0].size() && i < rows[1].size(); ++i) {
    if (rows[0][i] == "common_rules" || rows[0][i] == "specific_rules") {
      sum += std::stod(rows[1][i]);
      ++found;
    }
  }
  return found == 2 ? sum : -1.0;
}

const nlohmann::json& image_of(const nlohmann::json& summary, int module) {
  return summary.at("module_stats").at(static_cast<std::size_t>(module - 1)).at("image");
}

TEST(LearnerImages, SavedAfterTheRunAndRestoredByTheNext) {
  const std::string images = scratch_dir("images");
  const std::string first_dir = scratch_dir("first");
  const nlohmann::json first = learn("snake6", 30.0, 5, first_dir, {}, images);
  ASSERT_FALSE(first.empty());
  for (int m = 1; m <= 5; ++m) {
    const nlohmann::json& img = image_of(first, m);
    EXPECT_FALSE(img.at("restored").get<bool>()) << m;
    EXPECT_FALSE(img.contains("restore_error")) << m;  // no file yet is not an error
    ASSERT_TRUE(img.contains("saved_rules")) << img.dump();
    EXPECT_EQ(img.at("saved_rules").get<int>(), first.at("module_stats")[m - 1].at("rule_table_size").get<int>());
    EXPECT_TRUE(std::filesystem::exists(images + "/module_" + std::to_string(m) + ".image")) << m;
  }

  const std::string second_dir = scratch_dir("second");
  const nlohmann::json second = learn("snake6", 30.0, 5, second_dir, {}, images);
  ASSERT_FALSE(second.empty());
  for (int m = 1; m <= 5; ++m) {
    const nlohmann::json& img = image_of(second, m);
    EXPECT_TRUE(img.at("restored").get<bool>()) << img.dump();
    EXPECT_EQ(img.at("restored_rules").get<int>(), image_of(first, m).at("saved_rules").get<int>()) << m;
    // 30 s = 300 cycles of 5 modules' samples, less the last 3 cycles still waiting for their reward horizon.
    EXPECT_EQ(img.at("restored_samples").get<int>(), (300 - app::kStepRewardHorizon) * 5) << m;
  }
  // The restored modules hold their laws from the first cycle on: the first row of learning.csv has none in
  // the first run and the saved ones in the second.
  EXPECT_EQ(laws_in_first_row(first_dir), 0.0);
  EXPECT_GT(laws_in_first_row(second_dir), 0.0);
}

// A learning run of snake6 with `images`, returning the run's result (error included).
Result<nlohmann::json> learn_with_images(const std::string& out, const std::string& images, bool fresh) {
  const LoadedConfig config = shipped("snake6");
  LearnOptions options;
  options.seconds = 10.0;
  options.seed = 6;
  options.out = out;
  options.trajectory = false;
  options.images = images;
  options.fresh_images = fresh;
  return run_learn(config, profile_of(config), options);
}

TEST(LearnerImages, ADeadModuleSavesNothingAndABadImageIsKeptUntilMovedAside) {
  const std::string images = scratch_dir("images");
  const nlohmann::json first = learn("snake6", 10.0, 6, scratch_dir("first"), {{3, 5.0}}, images);
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(image_of(first, 3).contains("save_skipped")) << image_of(first, 3).dump();
  EXPECT_FALSE(image_of(first, 3).contains("save_error"));
  EXPECT_FALSE(std::filesystem::exists(images + "/module_3.image"));
  ASSERT_TRUE(image_of(first, 2).contains("saved_rules"));
  EXPECT_EQ(first.at("images").at("saved").get<int>(), 4);
  EXPECT_EQ(first.at("images").at("save_failures").get<int>(), 0);

  // Module 1's file corrupted; module 2's replaced by module 4's (another module's image).
  const std::string one = images + "/module_1.image";
  const std::string two = images + "/module_2.image";
  std::string bytes = vertebra::test::read_file(one);
  ASSERT_GT(bytes.size(), 40u);
  bytes[40] = static_cast<char>(bytes[40] ^ 0x20);
  {
    std::ofstream out(one, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  std::filesystem::copy_file(images + "/module_4.image", two, std::filesystem::copy_options::overwrite_existing);
  const std::string corrupt = vertebra::test::read_file(one);
  const std::string other = vertebra::test::read_file(two);

  // Without --fresh-images the run is refused before it starts: both images named, nothing touched.
  const std::string refused_dir = scratch_dir("refused");
  const auto refused = learn_with_images(refused_dir, images, false);
  ASSERT_FALSE(refused.ok());
  const std::string& why = refused.error().message;
  EXPECT_NE(why.find("module 1: " + one + ": storage failed"), std::string::npos) << why;
  EXPECT_NE(why.find("CRC"), std::string::npos) << why;
  EXPECT_NE(why.find("module 2: " + two + ": image saved by another module"), std::string::npos) << why;
  EXPECT_EQ(why.find("module 4:"), std::string::npos) << why;
  EXPECT_NE(why.find("--fresh-images"), std::string::npos) << why;
  EXPECT_EQ(vertebra::test::read_file(one), corrupt);
  EXPECT_EQ(vertebra::test::read_file(two), other);
  EXPECT_TRUE(std::filesystem::is_empty(refused_dir));

  // With --fresh-images both are moved aside under a name that says why, and those modules start fresh.
  const auto second = learn_with_images(scratch_dir("second"), images, true);
  ASSERT_TRUE(second.ok()) << second.error().message;
  EXPECT_EQ(vertebra::test::read_file(one + ".corrupt"), corrupt);
  EXPECT_EQ(vertebra::test::read_file(two + ".other-module"), other);
  const nlohmann::json& m1 = image_of(*second, 1);
  EXPECT_FALSE(m1.at("restored").get<bool>());
  EXPECT_EQ(m1.at("restored_rules").get<int>(), 0);
  ASSERT_TRUE(m1.contains("restore_error")) << m1.dump();
  EXPECT_NE(m1.at("restore_error").get<std::string>().find("CRC"), std::string::npos) << m1.dump();
  EXPECT_EQ(m1.at("moved_aside").get<std::string>(), one + ".corrupt");
  const nlohmann::json& m2 = image_of(*second, 2);
  ASSERT_TRUE(m2.contains("restore_error")) << m2.dump();
  EXPECT_NE(m2.at("restore_error").get<std::string>().find("another module"), std::string::npos) << m2.dump();
  EXPECT_EQ(m2.at("moved_aside").get<std::string>(), two + ".other-module");
  EXPECT_TRUE(image_of(*second, 4).at("restored").get<bool>());
  EXPECT_FALSE(image_of(*second, 3).at("restored").get<bool>());  // none was saved
  // Every module saved at the end of the second run, the two that started fresh included.
  for (int m = 1; m <= 5; ++m) EXPECT_TRUE(image_of(*second, m).contains("saved_rules")) << m;
  const nlohmann::json& counts = second->at("images");
  EXPECT_EQ(counts.at("restored").get<int>(), 2);  // modules 4 and 5
  EXPECT_EQ(counts.at("moved_aside").get<int>(), 2);
  EXPECT_EQ(counts.at("saved").get<int>(), 5);
  EXPECT_EQ(counts.at("save_failures").get<int>(), 0);

  // A second --fresh-images run finds usable images everywhere and moves nothing.
  const auto third = learn_with_images(scratch_dir("third"), images, true);
  ASSERT_TRUE(third.ok()) << third.error().message;
  EXPECT_EQ(third->at("images").at("moved_aside").get<int>(), 0);
  EXPECT_EQ(third->at("images").at("restored").get<int>(), 5);
}

// Moving an image aside never replaces a file: the second one of the same kind gets ".2".
TEST(LearnerImages, MovingAsideNeverReplacesAFile) {
  const std::string dir = scratch_dir();
  const std::string image = dir + "/module_1.image";
  write_file(dir, "module_1.image", "first");
  auto a = move_image_aside(image, "corrupt");
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(*a, image + ".corrupt");
  write_file(dir, "module_1.image", "second");
  auto b = move_image_aside(image, "corrupt");
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(*b, image + ".corrupt.2");
  EXPECT_EQ(read_file(image + ".corrupt"), "first");
  EXPECT_EQ(read_file(image + ".corrupt.2"), "second");
  EXPECT_FALSE(std::filesystem::exists(image));
  EXPECT_FALSE(move_image_aside(image, "corrupt").ok());  // nothing there to move
}

// check_image() (what `vertebra hil` asks before it starts its nodes) agrees with a node's restore.
TEST(LearnerImages, CheckImageSaysWhatANodeWouldMakeOfIt) {
  const std::string images = scratch_dir("images");
  ASSERT_FALSE(learn("snake6", 3.0, 2, scratch_dir("run"), {}, images).empty());
  const app::RobotProfile snake = profile_of(shipped("snake6"));
  const app::RobotProfile multiped = profile_of(shipped("multiped6"));
  const std::string one = images + "/module_1.image";
  EXPECT_TRUE(check_image(snake, 1, one).result.ok());
  const ImageCheck other_module = check_image(snake, 2, one);
  EXPECT_FALSE(other_module.usable());
  EXPECT_EQ(problem_suffix(other_module.result), "other-module");
  const ImageCheck other_robot = check_image(multiped, 1, one);
  EXPECT_FALSE(other_robot.usable());
  EXPECT_EQ(problem_suffix(other_robot.result), "other-profile");
  EXPECT_NE(other_robot.problem.find("another robot profile"), std::string::npos) << other_robot.problem;
  const ImageCheck none = check_image(snake, 1, images + "/module_9.image");
  EXPECT_TRUE(none.usable());
  EXPECT_EQ(none.result.error, app::ImageError::kEmpty);
  std::string bytes = read_file(one);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
  write_file(images, "module_1.image", bytes);
  const ImageCheck corrupt = check_image(snake, 1, one);
  EXPECT_FALSE(corrupt.usable());
  EXPECT_EQ(problem_suffix(corrupt.result), "corrupt");
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
