// `vertebra learn --images DIR` (LearnOptions::images): after the last cycle every module saves its learner
// image through the service request, a second run restores them and starts from the saved rules and window,
// a dead module's image is not saved, and an image that does not fit (corrupt, or another robot's) is named
// in summary.json and ignored, the run going on without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support.hpp"

namespace vertebra::sim::learning::test {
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

TEST(LearnerImages, ADeadModuleSavesNothingAndABadImageIsNamedAndIgnored) {
  const std::string images = scratch_dir("images");
  const nlohmann::json first = learn("snake6", 10.0, 6, scratch_dir("first"), {{3, 5.0}}, images);
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(image_of(first, 3).contains("save_error"));
  EXPECT_FALSE(std::filesystem::exists(images + "/module_3.image"));
  ASSERT_TRUE(image_of(first, 2).contains("saved_rules"));

  // Module 1's file corrupted; module 2's replaced by module 4's (another module's image).
  const std::string one = images + "/module_1.image";
  std::string bytes = vertebra::test::read_file(one);
  ASSERT_GT(bytes.size(), 40u);
  bytes[40] = static_cast<char>(bytes[40] ^ 0x20);
  {
    std::ofstream out(one, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  std::filesystem::copy_file(images + "/module_4.image", images + "/module_2.image",
                             std::filesystem::copy_options::overwrite_existing);

  const nlohmann::json second = learn("snake6", 10.0, 6, scratch_dir("second"), {}, images);
  ASSERT_FALSE(second.empty());
  const nlohmann::json& m1 = image_of(second, 1);
  EXPECT_FALSE(m1.at("restored").get<bool>());
  ASSERT_TRUE(m1.contains("restore_error")) << m1.dump();
  EXPECT_NE(m1.at("restore_error").get<std::string>().find("CRC"), std::string::npos) << m1.dump();
  const nlohmann::json& m2 = image_of(second, 2);
  ASSERT_TRUE(m2.contains("restore_error")) << m2.dump();
  EXPECT_NE(m2.at("restore_error").get<std::string>().find("another module"), std::string::npos) << m2.dump();
  EXPECT_TRUE(image_of(second, 4).at("restored").get<bool>());
  EXPECT_FALSE(image_of(second, 3).at("restored").get<bool>());  // none was saved
  // Every module saved at the end of the second run, the two that started fresh included.
  for (int m = 1; m <= 5; ++m) EXPECT_TRUE(image_of(second, m).contains("saved_rules")) << m;
}

}  // namespace
}  // namespace vertebra::sim::learning::test
