// The learner image (firmware/app/learner_image.hpp) on a module learner of the snake profile: its byte
// layout, an exact round trip, and every refusal, each on an image altered in one place.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/crc32.hpp"
#include "hal/host/memory_storage.hpp"
#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

using Learner = core::Learner<Cap>;
constexpr std::uint8_t kNeuron = 1;  // module 2

// A learner of the test snake's neuron 1 after `cycles` cycles of a world where copying pays.
std::unique_ptr<Learner> learned(std::uint32_t cycles) {
  const RobotProfile profile = test_snake();
  auto l = std::make_unique<Learner>();
  EXPECT_TRUE(l->configure(profile.network(), profile.learner, kNeuron).ok());
  std::mt19937 rng(99);
  std::array<std::uint8_t, 5> previous{};
  for (std::uint32_t k = 0; k < cycles; ++k) {
    std::array<std::uint8_t, 5> outputs{};
    int reward = 0;
    for (std::uint8_t j = 0; j < 5; ++j) outputs[j] = static_cast<std::uint8_t>(rng() % 5);
    for (std::uint8_t j = 1; j < 5; ++j) reward += outputs[j] == previous[j - 1] ? 1500 : 0;
    for (std::uint8_t j = 0; j < 5; ++j) {
      core::Sample<Cap> s;
      s.neuron = j;
      s.output = outputs[j];
      s.reward = static_cast<std::int16_t>(reward - 1500 + static_cast<int>(rng() % 400));
      if (j == 0) {
        s.levels = {core::kAbsent, previous[0], static_cast<std::uint8_t>(rng() % 9), core::kAbsent};
      } else {
        s.levels = {previous[j - 1], core::kAbsent, core::kAbsent, core::kAbsent};
      }
      EXPECT_EQ(l->add_sample(s), core::SampleStatus::kOk);
    }
    l->learn_slice();
    previous = outputs;
  }
  return l;
}

std::unique_ptr<Learner> fresh(const RobotProfile& profile = test_snake(), std::uint8_t neuron = kNeuron) {
  auto l = std::make_unique<Learner>();
  EXPECT_TRUE(l->configure(profile.network(), profile.learner, neuron).ok());
  return l;
}

std::uint32_t get_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t{b[at]} | (std::uint32_t{b[at + 1]} << 8) | (std::uint32_t{b[at + 2]} << 16) |
         (std::uint32_t{b[at + 3]} << 24);
}

// Rewrites the trailer so that an altered image passes the CRC check (to reach the checks behind it).
void reseal(std::vector<std::uint8_t>& b) {
  const std::uint32_t crc = hal::crc32(b.data(), b.size() - kImageTrailerSize);
  for (int i = 0; i < 4; ++i) b[b.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
}

class LearnerImage : public ::testing::Test {
 protected:
  void SetUp() override {
    source_ = learned(300);
    ASSERT_GT(source_->rule_count(), source_->outputs(kNeuron)) << "nothing learned";
    const ImageResult r = save_learner_image(*source_, test_snake().fingerprint(), store_);
    ASSERT_TRUE(r.ok()) << to_string(r.error);
    ASSERT_EQ(r.rules, source_->rule_count());
    ASSERT_EQ(r.samples, source_->window_size());
    good_ = store_.bytes();
  }

  // Loads the stored bytes (after `alter`) into a fresh learner.
  ImageResult load(std::vector<std::uint8_t> bytes, const RobotProfile& profile = test_snake(),
                   std::uint8_t neuron = kNeuron) {
    store_.bytes() = std::move(bytes);
    auto target = fresh(profile, neuron);
    return load_learner_image(store_, profile.fingerprint(), *target);
  }

  hal::MemoryStorage store_{kMaxImageSize<Cap>};
  std::unique_ptr<Learner> source_;
  std::vector<std::uint8_t> good_;
};

TEST_F(LearnerImage, Layout) {
  const std::vector<std::uint8_t>& b = good_;
  ASSERT_EQ(b.size(), image_size<Cap>(source_->rule_count(), source_->window_size()));
  EXPECT_EQ(kImageRuleSize<Cap>, 7u);
  EXPECT_EQ(kImageSampleSize<Cap>, 9u);
  EXPECT_EQ(kMaxImageSize<Cap>, 16u + 160u * 7u + 8192u * 9u + 4u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "VLRN");
  EXPECT_EQ(b[4], kImageVersion);
  EXPECT_EQ(b[5], kNeuron);
  EXPECT_EQ(b[6], Cap::kInputs);
  EXPECT_EQ(b[7], 0);
  EXPECT_EQ(get_u32(b, 8), test_snake().fingerprint());
  EXPECT_EQ(b[12] | (b[13] << 8), static_cast<int>(source_->rule_count()));
  EXPECT_EQ(b[14] | (b[15] << 8), static_cast<int>(source_->window_size()));
  // The first rule is the root (y=0): no P, no X, output 0, flags = its law bit.
  EXPECT_EQ(b[16], core::kNone);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(b[17 + k], core::kNone);
  EXPECT_EQ(b[21], 0);
  EXPECT_EQ(b[22], source_->rule(0).law ? 1 : 0);
  // The first sample is the window's oldest.
  const std::size_t s0 = kImageHeaderSize + source_->rule_count() * kImageRuleSize<Cap>;
  const core::Sample<Cap> oldest = source_->window_sample(0);
  EXPECT_EQ(b[s0], oldest.neuron);
  EXPECT_EQ(b[s0 + 1], oldest.output);
  EXPECT_EQ(static_cast<std::int16_t>(b[s0 + 2] | (b[s0 + 3] << 8)), oldest.reward);
  EXPECT_EQ(b[s0 + 4], oldest.levels[0]);
  EXPECT_EQ(b[s0 + 8], source_->window_high(0) ? 1 : 0);
  EXPECT_EQ(get_u32(b, b.size() - 4), hal::crc32(b.data(), b.size() - 4));
}

TEST_F(LearnerImage, RoundTripIsExact) {
  auto target = fresh();
  const ImageResult r = load_learner_image(store_, test_snake().fingerprint(), *target);
  ASSERT_TRUE(r.ok()) << to_string(r.error);
  ASSERT_EQ(target->rule_count(), source_->rule_count());
  for (std::size_t i = 0; i < source_->rule_count(); ++i) {
    EXPECT_EQ(target->rule(i).premise, source_->rule(i).premise) << i;
    EXPECT_EQ(target->rule(i).law, source_->rule(i).law) << i;
    EXPECT_EQ(target->rule(i).stats, source_->rule(i).stats) << i;
  }
  ASSERT_EQ(target->window_size(), source_->window_size());
  for (std::size_t i = 0; i < source_->window_size(); ++i) EXPECT_EQ(target->window_sample(i), source_->window_sample(i));
  // Saved again, the restored learner gives the same bytes.
  hal::MemoryStorage again(kMaxImageSize<Cap>);
  ASSERT_TRUE(save_learner_image(*target, test_snake().fingerprint(), again).ok());
  EXPECT_EQ(again.bytes(), good_);
}

TEST_F(LearnerImage, EveryAlterationIsRefusedWithItsReason) {
  std::vector<std::uint8_t> b;
  b = good_;
  b[0] = 'X';
  EXPECT_EQ(load(b).error, ImageError::kBadMagic);
  b = good_;
  b[4] = 2;
  EXPECT_EQ(load(b).error, ImageError::kBadVersion);
  b = good_;
  b[6] = 8;
  EXPECT_EQ(load(b).error, ImageError::kOtherCapacity);
  EXPECT_EQ(load(good_, test_snake(), 2).error, ImageError::kOtherNeuron);
  RobotProfile other = test_snake();
  other.reward_horizon = 3;
  EXPECT_EQ(load(good_, other).error, ImageError::kOtherProfile);
  b = good_;
  b[12] = static_cast<std::uint8_t>(b[12] + 1);  // one rule more than the bytes hold
  EXPECT_EQ(load(b).error, ImageError::kBadLength);
  b = good_;
  b[15] = 0x10;  // 4,096+ samples: more than the window holds
  EXPECT_EQ(load(b).error, ImageError::kBadLength);
  b = std::vector<std::uint8_t>(good_.begin(), good_.begin() + 10);
  EXPECT_EQ(load(b).error, ImageError::kBadLength);
  b = good_;
  b[b.size() - 10] ^= 0x01;  // a sample's byte
  EXPECT_EQ(load(b).error, ImageError::kBadCrc);
  b = good_;
  b.back() ^= 0x80;  // the CRC itself
  EXPECT_EQ(load(b).error, ImageError::kBadCrc);

  // Behind a valid CRC: a rule the learner refuses (output 7 of 5), a rule with unknown flags, a sample the
  // learner refuses (neuron 9 of 5). The index says which record.
  const std::size_t rule1 = kImageHeaderSize + kImageRuleSize<Cap>;
  b = good_;
  b[rule1 + 5] = 7;
  reseal(b);
  ImageResult r = load(b);
  EXPECT_EQ(r.error, ImageError::kBadRule);
  EXPECT_EQ(r.restore, core::RestoreStatus::kNotApplicable);
  EXPECT_EQ(r.index, 1);
  b = good_;
  b[rule1 + 6] = 0x80;
  reseal(b);
  EXPECT_EQ(load(b).error, ImageError::kBadRule);
  const std::size_t sample3 = kImageHeaderSize + source_->rule_count() * kImageRuleSize<Cap> + 3 * kImageSampleSize<Cap>;
  b = good_;
  b[sample3] = 9;
  reseal(b);
  r = load(b);
  EXPECT_EQ(r.error, ImageError::kBadSample);
  EXPECT_EQ(r.index, 3);
  EXPECT_EQ(r.rules, source_->rule_count());
  EXPECT_EQ(r.samples, 3);

  // The same root twice (the second in place of another root): refused, so that an image that restores is
  // exactly the table the learner then has (the fuzzer found that it was taken).
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < source_->rule_count(); ++i) {
    const std::size_t at = kImageHeaderSize + i * kImageRuleSize<Cap>;
    bool root = good_[at] == core::kNone;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) root = root && good_[at + 1 + k] == core::kNone;
    if (root) roots.push_back(i);
  }
  ASSERT_GE(roots.size(), 2u);
  b = good_;
  const std::size_t first = kImageHeaderSize + roots[0] * kImageRuleSize<Cap>;
  const std::size_t second = kImageHeaderSize + roots[1] * kImageRuleSize<Cap>;
  b[second + 1 + Cap::kInputs] = b[first + 1 + Cap::kInputs];  // the second root gets the first one's output
  reseal(b);
  r = load(b);
  EXPECT_EQ(r.error, ImageError::kBadRule);
  EXPECT_EQ(r.restore, core::RestoreStatus::kDuplicate);
  EXPECT_EQ(r.index, roots[1]);

  // A learner whose d_max is now shorter than a saved law.
  RobotProfile shallow = test_snake();
  shallow.learner.d_max = 2;
  shallow.learner.min_decision_length = 2;
  bool longer = false;
  for (std::size_t i = 0; i < source_->rule_count(); ++i) longer = longer || source_->rule(i).length > 2;
  if (longer) {
    r = load(good_, shallow);  // the fingerprint leaves the learner's parameters out
    EXPECT_EQ(r.error, ImageError::kBadRule);
    EXPECT_EQ(r.restore, core::RestoreStatus::kTooLong);
  }
}

TEST_F(LearnerImage, StorageProblems) {
  hal::MemoryStorage empty(kMaxImageSize<Cap>);
  auto target = fresh();
  EXPECT_EQ(load_learner_image(empty, test_snake().fingerprint(), *target).error, ImageError::kEmpty);

  store_.fail_next(hal::StorageStatus::kCorrupt);
  ImageResult r = load_learner_image(store_, test_snake().fingerprint(), *target);
  EXPECT_EQ(r.error, ImageError::kStorage);
  EXPECT_EQ(r.storage, hal::StorageStatus::kCorrupt);

  store_.fail_next(hal::StorageStatus::kIoError);  // begin_save() fails: nothing is written
  r = save_learner_image(*source_, test_snake().fingerprint(), store_);
  EXPECT_EQ(r.error, ImageError::kStorage);
  EXPECT_EQ(r.storage, hal::StorageStatus::kIoError);
  EXPECT_EQ(store_.bytes(), good_);

  hal::MemoryStorage small(200);
  r = save_learner_image(*source_, test_snake().fingerprint(), small);
  EXPECT_EQ(r.error, ImageError::kTooLarge);
  EXPECT_FALSE(small.has_blob());
}

// A storage whose appends fail after `budget` bytes, as a flash sector that wears out mid-save.
struct FailingAppends {
  hal::MemoryStorage inner{kMaxImageSize<Cap>};
  std::size_t budget = 0;
  std::size_t capacity() const { return inner.capacity(); }
  hal::StorageStatus begin_save() { return inner.begin_save(); }
  hal::StorageStatus append(const std::uint8_t* data, std::size_t size) {
    if (size > budget) return hal::StorageStatus::kIoError;
    budget -= size;
    return inner.append(data, size);
  }
  hal::StorageStatus commit() { return inner.commit(); }
  hal::LoadResult saved() { return inner.saved(); }
  hal::StorageStatus read(std::size_t offset, std::uint8_t* out, std::size_t size) {
    return inner.read(offset, out, size);
  }
  hal::StorageStatus erase() { return inner.erase(); }
};
static_assert(hal::Storage<FailingAppends>);

TEST_F(LearnerImage, AnAppendFailingMidwayLeavesThePreviousImage) {
  FailingAppends storage;
  storage.budget = kMaxImageSize<Cap>;
  ASSERT_TRUE(save_learner_image(*source_, test_snake().fingerprint(), storage).ok());
  const std::vector<std::uint8_t> before = storage.inner.bytes();
  storage.budget = kImageHeaderSize + 3 * kImageRuleSize<Cap> + 2;  // fails on the fourth rule
  const ImageResult r = save_learner_image(*source_, test_snake().fingerprint(), storage);
  EXPECT_EQ(r.error, ImageError::kStorage);
  EXPECT_EQ(r.storage, hal::StorageStatus::kIoError);
  EXPECT_EQ(r.rules, 3);
  EXPECT_EQ(r.samples, 0);
  EXPECT_EQ(storage.inner.bytes(), before);
  auto target = fresh();
  EXPECT_TRUE(load_learner_image(storage, test_snake().fingerprint(), *target).ok());
}

}  // namespace
}  // namespace vertebra::app::test
