// A node with storage: kSaveRules writes the learner image and a restarted node (a new ModuleNode on the same
// storage) resumes with the same rules, statistics and window, and so decides the same; kEraseRules forgets
// the image; an image that is corrupt, from another module or another profile is counted and ignored; storage
// failures answer kStorageFailed and leave the previous image in place.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

using protocol::ServiceError;
using protocol::ServiceOp;
using protocol::ServiceRequest;
using protocol::ServiceResponse;

constexpr std::uint8_t kModule = 2;

ServiceResponse ask(Harness& h, const ServiceRequest& r) {
  h.request(r);
  h.poll();
  const Sent s = h.take();
  EXPECT_EQ(s.responses.size(), 1u) << "op " << static_cast<int>(r.op);
  return s.responses.empty() ? ServiceResponse{} : s.responses[0];
}

// Every rule (premise, law flag, statistics) and every window sample of two learners, compared.
void expect_same_learner(const Node::Learner& a, const Node::Learner& b) {
  ASSERT_EQ(a.rule_count(), b.rule_count());
  for (std::size_t i = 0; i < a.rule_count(); ++i) {
    const core::RuleInfo<Cap> x = a.rule(i);
    const core::RuleInfo<Cap> y = b.rule(i);
    EXPECT_EQ(x.premise, y.premise) << "rule " << i;
    EXPECT_EQ(x.law, y.law) << "rule " << i;
    EXPECT_EQ(x.stats, y.stats) << "rule " << i;
  }
  ASSERT_EQ(a.window_size(), b.window_size());
  for (std::size_t i = 0; i < a.window_size(); ++i) EXPECT_EQ(a.window_sample(i), b.window_sample(i)) << i;
  EXPECT_EQ(a.window_stats(), b.window_stats());
}

TEST(NodePersistence, ARestartedNodeResumesFromItsSavedImage) {
  hal::MemoryStorage store(kMaxImageSize<Cap>);
  Harness first(kModule, 1024, &store);
  first.start(test_snake(), kModule, 7);
  EXPECT_EQ(first.node().restored().error, ImageError::kEmpty);
  learn_snake_copying(first, 400);
  ASSERT_GT(first.node().common_rules() + first.node().specific_rules(), 0) << "nothing learned to save";

  const ServiceResponse r = ask(first, ServiceRequest::save_rules(kModule));
  EXPECT_EQ(r.op, ServiceOp::kSaveRules);
  ASSERT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(r.rule, first.node().learner().rule_count());
  EXPECT_EQ(store.commits(), 1u);
  EXPECT_EQ(store.bytes().size(),
            image_size<Cap>(first.node().learner().rule_count(), first.node().learner().window_size()));

  Harness second(kModule, 1024, &store);
  second.start(test_snake(), kModule, 7);
  const ImageResult& restored = second.node().restored();
  ASSERT_TRUE(restored.ok()) << to_string(restored.error);
  EXPECT_EQ(restored.rules, first.node().learner().rule_count());
  EXPECT_EQ(restored.samples, first.node().learner().window_size());
  expect_same_learner(first.node().learner(), second.node().learner());
  EXPECT_EQ(second.node().common_rules(), first.node().common_rules());
  EXPECT_EQ(second.node().specific_rules(), first.node().specific_rules());
  EXPECT_EQ(second.node().counters().storage_errors, 0u);

  // Every decision a law makes is the same in both: decide() with exploration off, for every input level.
  core::LearnerParams greedy = test_snake().learner;
  greedy.exploration = 0.0f;
  Node::Learner a = first.node().learner();
  Node::Learner b = second.node().learner();
  ASSERT_TRUE(a.set_params(greedy).ok());
  ASSERT_TRUE(b.set_params(greedy).ok());
  std::size_t by_rule = 0;
  for (std::uint8_t x1 = 0; x1 < 5; ++x1) {
    core::Rng ra(1);
    core::Rng rb(1);
    const core::Levels<Cap> levels = {x1, core::kAbsent, core::kAbsent, core::kAbsent};
    const core::Decision<Cap> da = a.decide(kModule - 1, levels, ra);
    const core::Decision<Cap> db = b.decide(kModule - 1, levels, rb);
    EXPECT_EQ(da.output, db.output) << "x1 = " << int{x1};
    EXPECT_EQ(da.random, db.random) << "x1 = " << int{x1};
    by_rule += da.random ? 0 : 1;
  }
  EXPECT_GT(by_rule, 0u) << "no input level was decided by a law";
}

TEST(NodePersistence, EraseForgetsTheImageButNotTheRunningRules) {
  hal::MemoryStorage store(kMaxImageSize<Cap>);
  Harness first(kModule, 1024, &store);
  first.start(test_snake(), kModule);
  learn_snake_copying(first, 200);
  ASSERT_EQ(ask(first, ServiceRequest::save_rules(kModule)).status, ServiceError::kOk);
  const std::size_t rules = first.node().learner().rule_count();
  const ServiceResponse r = ask(first, ServiceRequest::erase_rules(kModule));
  EXPECT_EQ(r.op, ServiceOp::kEraseRules);
  EXPECT_EQ(r.status, ServiceError::kOk);
  EXPECT_EQ(r.rule, 0);
  EXPECT_FALSE(store.has_blob());
  EXPECT_EQ(first.node().learner().rule_count(), rules);
  // Erasing again is fine.
  EXPECT_EQ(ask(first, ServiceRequest::erase_rules(kModule)).status, ServiceError::kOk);

  Harness second(kModule, 1024, &store);
  second.start(test_snake(), kModule);
  EXPECT_EQ(second.node().restored().error, ImageError::kEmpty);
  EXPECT_EQ(second.node().learner().window_size(), 0u);
  EXPECT_EQ(second.node().common_rules() + second.node().specific_rules(), 0);
  EXPECT_EQ(second.node().counters().storage_errors, 0u);
}

// Saves module kModule's image after some learning.
void save_one(hal::MemoryStorage& store) {
  Harness h(kModule, 1024, &store);
  h.start(test_snake(), kModule);
  learn_snake_copying(h, 120);
  ASSERT_EQ(ask(h, ServiceRequest::save_rules(kModule)).status, ServiceError::kOk);
}

// A node started on `store` as `module` under `profile` ignored the image for `expected`, counted it, and
// runs with an empty learner.
void expect_fresh_start(hal::MemoryStorage& store, const RobotProfile& profile, std::uint8_t module,
                        ImageError expected) {
  Harness h(module, 1024, &store);
  h.start(profile, module);
  EXPECT_EQ(h.node().restored().error, expected) << to_string(h.node().restored().error);
  EXPECT_EQ(h.node().counters().storage_errors, 1u);
  EXPECT_EQ(h.node().learner().window_size(), 0u);
  EXPECT_EQ(h.node().common_rules() + h.node().specific_rules(), 0);
  // It says it restored nothing, whatever it had read before the failure.
  EXPECT_EQ(h.node().restored().rules, 0u);
  EXPECT_EQ(h.node().restored().samples, 0u);
  EXPECT_TRUE(h.node().keeps_unusable_image());
  // It still runs a cycle.
  const Sent s = h.cycle(module, 0, 0.0f, 0, true);
  EXPECT_EQ(s.motors.size(), 1u);
  // And it does not overwrite the image it could not use.
  const std::vector<std::uint8_t> kept = store.bytes();
  EXPECT_EQ(ask(h, ServiceRequest::save_rules(module)).status, ServiceError::kNotPermitted);
  EXPECT_EQ(store.bytes(), kept);
}

TEST(NodePersistence, AnUnusableImageIsCountedAndTheNodeStartsFresh) {
  {
    hal::MemoryStorage store(kMaxImageSize<Cap>);
    save_one(store);
    store.bytes()[kImageHeaderSize + 2] ^= 0x04;  // a rule's byte
    expect_fresh_start(store, test_snake(), kModule, ImageError::kBadCrc);
  }
  {
    hal::MemoryStorage store(kMaxImageSize<Cap>);
    save_one(store);
    expect_fresh_start(store, test_snake(), 3, ImageError::kOtherNeuron);
  }
  {
    hal::MemoryStorage store(kMaxImageSize<Cap>);
    save_one(store);
    RobotProfile wider = test_snake();
    wider.alphabet[0].horizontal = -0.7f;  // the same shape, but output 0 now means another target
    expect_fresh_start(store, wider, kModule, ImageError::kOtherProfile);
  }
  {
    hal::MemoryStorage store(kMaxImageSize<Cap>);
    save_one(store);
    store.bytes().resize(store.bytes().size() - 1);
    expect_fresh_start(store, test_snake(), kModule, ImageError::kBadLength);
  }
  {
    hal::MemoryStorage store(kMaxImageSize<Cap>);
    save_one(store);
    store.fail_next(hal::StorageStatus::kIoError);
    expect_fresh_start(store, test_snake(), kModule, ImageError::kStorage);
  }
}

// A sample refused after every rule was restored: restored() says 0 rules, not the rules read before it.
TEST(NodePersistence, AFailedRestoreReportsNothingRestored) {
  hal::MemoryStorage store(kMaxImageSize<Cap>);
  save_one(store);
  std::vector<std::uint8_t>& b = store.bytes();
  const std::size_t rules = static_cast<std::size_t>(b[12] | (b[13] << 8));
  ASSERT_GT(rules, 0u);
  const std::size_t first_sample = kImageHeaderSize + rules * kImageRuleSize<Cap>;
  b[first_sample + 4 + Cap::kInputs] = 0x80;  // a sample flag bit that is never set
  const std::uint32_t crc = hal::crc32(b.data(), b.size() - kImageTrailerSize);
  for (std::size_t i = 0; i < 4; ++i) b[b.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  Harness h(kModule, 1024, &store);
  h.start(test_snake(), kModule);
  EXPECT_EQ(h.node().restored().error, ImageError::kBadSample);
  EXPECT_EQ(h.node().restored().rules, 0u);
  EXPECT_EQ(h.node().restored().samples, 0u);
  // Nothing of the image is in the learner: only the roots a fresh one starts with.
  Harness fresh(kModule, 1024, nullptr);
  fresh.start(test_snake(), kModule);
  EXPECT_EQ(h.node().learner().rule_count(), fresh.node().learner().rule_count());
  EXPECT_EQ(h.node().common_rules() + h.node().specific_rules(), 0);
  EXPECT_EQ(h.node().learner().window_size(), 0u);
}

// An image the node could not use is kept until an explicit erase; then saving works again.
TEST(NodePersistence, AnUnusableImageIsKeptUntilErased) {
  hal::MemoryStorage store(kMaxImageSize<Cap>);
  save_one(store);
  store.bytes()[kImageHeaderSize + 2] ^= 0x04;  // a rule's byte: kBadCrc
  const std::vector<std::uint8_t> original = store.bytes();
  Harness h(kModule, 1024, &store);
  h.start(test_snake(), kModule);
  ASSERT_EQ(h.node().restored().error, ImageError::kBadCrc);
  learn_snake_copying(h, 50);
  EXPECT_EQ(ask(h, ServiceRequest::save_rules(kModule)).status, ServiceError::kNotPermitted);
  EXPECT_EQ(store.bytes(), original);
  EXPECT_TRUE(h.node().keeps_unusable_image());
  EXPECT_EQ(ask(h, ServiceRequest::erase_rules(kModule)).status, ServiceError::kOk);
  EXPECT_FALSE(h.node().keeps_unusable_image());
  EXPECT_EQ(ask(h, ServiceRequest::save_rules(kModule)).status, ServiceError::kOk);
  // A restart on the new image restores it.
  Harness again(kModule, 1024, &store);
  again.start(test_snake(), kModule);
  EXPECT_TRUE(again.node().restored().ok());
  EXPECT_FALSE(again.node().keeps_unusable_image());
}

TEST(NodePersistence, StorageFailuresAnswerStorageFailedAndKeepThePreviousImage) {
  hal::MemoryStorage store(kMaxImageSize<Cap>);
  Harness h(kModule, 1024, &store);
  h.start(test_snake(), kModule);
  learn_snake_copying(h, 50);
  ASSERT_EQ(ask(h, ServiceRequest::save_rules(kModule)).status, ServiceError::kOk);
  const std::vector<std::uint8_t> image = store.bytes();
  learn_snake_copying(h, 50);

  store.fail_next(hal::StorageStatus::kIoError);  // begin_save fails
  ServiceResponse r = ask(h, ServiceRequest::save_rules(kModule));
  EXPECT_EQ(r.status, ServiceError::kStorageFailed);
  EXPECT_EQ(r.rule, 0);
  ASSERT_TRUE(h.take().responses.empty());
  store.fail_next(hal::StorageStatus::kIoError);  // erase fails
  EXPECT_EQ(ask(h, ServiceRequest::erase_rules(kModule)).status, ServiceError::kStorageFailed);
  EXPECT_EQ(store.bytes(), image);
  EXPECT_EQ(h.node().counters().storage_errors, 2u);
  EXPECT_EQ(h.node().counters().service_errors, 2u);

  // A storage too small for the image refuses it before writing anything.
  hal::MemoryStorage small(64);
  Harness tiny(kModule, 1024, &small);
  tiny.start(test_snake(), kModule);
  learn_snake_copying(tiny, 50);
  EXPECT_EQ(ask(tiny, ServiceRequest::save_rules(kModule)).status, ServiceError::kStorageFailed);
  EXPECT_FALSE(small.has_blob());
  EXPECT_EQ(tiny.node().counters().storage_errors, 1u);
}

TEST(NodePersistence, TheIoErrorPageCarriesStorageErrors) {
  hal::MemoryStorage store(kMaxImageSize<Cap>);
  Harness h(kModule, 1024, &store);
  h.start(test_snake(), kModule);
  store.fail_next(hal::StorageStatus::kIoError);
  ASSERT_EQ(ask(h, ServiceRequest::save_rules(kModule)).status, ServiceError::kStorageFailed);
  // Error pages rotate every error_page_every cycles (frames, learning, I/O, ...): run until the I/O page comes.
  bool seen = false;
  for (std::uint32_t k = 0; k < 40 && !seen; ++k) {
    const Sent s = h.cycle(kModule, k, 0.0f, 0, k == 0);
    for (const protocol::StatusIoErrors& e : s.io_errors) {
      EXPECT_EQ(e.storage_errors, 1u);
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
}

TEST(NodePersistence, WithoutStorageSaveAndEraseAreRefused) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  EXPECT_EQ(h.node().restored().error, ImageError::kEmpty);
  EXPECT_EQ(ask(h, ServiceRequest::save_rules(kModule)).status, ServiceError::kNotPermitted);
  EXPECT_EQ(ask(h, ServiceRequest::erase_rules(kModule)).status, ServiceError::kNotPermitted);
  EXPECT_EQ(h.node().counters().storage_errors, 0u);
}

}  // namespace
}  // namespace vertebra::app::test
