// What the learner has done, for STATUS frames, logs and tests. Counters only grow (32-bit, wrapping).
#pragma once

#include <cstdint>

namespace vertebra::core {

struct Counters {
  std::uint32_t samples_added = 0;
  std::uint32_t samples_evicted = 0;    // pushed out of the full window (oldest first)
  std::uint32_t samples_rejected = 0;   // refused by add_sample (neuron, output or level out of range)
  std::uint32_t slices = 0;
  std::uint32_t units = 0;              // work units spent by all slices
  std::uint32_t sample_units = 0;       // work units spent by add_sample() (insertions and evictions)
  std::uint32_t generator_steps = 0;    // refinements and parents the candidate generator visited
  std::uint32_t generator_cycles = 0;   // full passes of the generator over the rule table
  std::uint32_t candidates_generated = 0;  // unseen refinements queued for a backfill scan
  std::uint32_t candidates_evaluated = 0;  // candidates tested after their scan
  std::uint32_t candidates_duplicate = 0;  // refinements already in the table or the batch
  std::uint32_t scanned_samples = 0;       // samples read by backfill scans
  std::uint32_t revalidations = 0;         // table rules re-tested by the generator
  std::uint32_t laws_accepted = 0;         // candidates stored as laws
  std::uint32_t laws_dropped = 0;          // stored laws removed when they stopped being laws
  std::uint32_t base_status_changes = 0;   // brute-force base rules whose law status flipped
  std::uint32_t table_full_evictions = 0;  // a stored law replaced by a better rule because the table was full
  std::uint32_t table_full_rejections = 0; // an incoming law not stored because the table was full of better ones
  std::uint32_t decisions = 0;
  std::uint32_t decisions_no_rule = 0;     // random output: no applicable law
  std::uint32_t decisions_explored = 0;    // random output: exploration
  std::uint32_t decisions_common = 0;      // decided by a common rule (no P)
  std::uint32_t decisions_specific = 0;    // decided by a rule specific to the neuron
  std::uint32_t decisions_base = 0;        // of those two, decided by a base rule that is not a law (kOptimistic)
};

}  // namespace vertebra::core
