// A learning run is a function of its seed: the same seed gives byte-identical learning.csv, log.csv and rule
// files; another seed gives another run.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

constexpr double kSeconds = 25.0;

TEST(Determinism, SameSeedSameFiles) {
  const std::string a = scratch_dir("a");
  const std::string b = scratch_dir("b");
  learn("snake6", kSeconds, 11, a);
  learn("snake6", kSeconds, 11, b);
  for (const char* file : {"learning.csv", "log.csv"}) {
    const std::string fa = read_file(a + "/" + file);
    ASSERT_GT(fa.size(), 1000u) << file;
    EXPECT_TRUE(fa == read_file(b + "/" + file)) << file << " differs between two runs of seed 11";
  }
  for (int m = 1; m <= 5; ++m) {
    const std::string rules = "/rules/module_" + std::to_string(m) + ".txt";
    EXPECT_EQ(read_file(a + rules), read_file(b + rules)) << rules;
  }
}

TEST(Determinism, AnotherSeedAnotherRun) {
  const std::string a = scratch_dir("a");
  const std::string b = scratch_dir("b");
  learn("snake6", kSeconds, 11, a);
  learn("snake6", kSeconds, 12, b);
  EXPECT_NE(read_file(a + "/learning.csv"), read_file(b + "/learning.csv"));
  EXPECT_NE(read_file(a + "/log.csv"), read_file(b + "/log.csv"));
}

TEST(Determinism, MultipedToo) {
  const std::string a = scratch_dir("a");
  const std::string b = scratch_dir("b");
  learn("multiped6", 20.0, 4, a);
  learn("multiped6", 20.0, 4, b);
  EXPECT_TRUE(read_file(a + "/learning.csv") == read_file(b + "/learning.csv"));
  EXPECT_TRUE(read_file(a + "/log.csv") == read_file(b + "/log.csv"));
}

TEST(Determinism, ModuleSeedsAreDistinct) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t run = 0; run < 4; ++run) {
    for (int m = 1; m <= 24; ++m) seeds.insert(module_seed(run, m));
  }
  EXPECT_EQ(seeds.size(), 4u * 24u);
  EXPECT_EQ(module_seed(9, 3), module_seed(9, 3));
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
