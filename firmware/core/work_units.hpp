// The learner's work units: what every step of add_sample() and learn_slice() is charged. One unit is about 8
// Cortex-M4 instructions at -Os whatever the step (calibrated with tools/target-cycle-count; docs/learner.md), so
// a budget in units is a budget in time.
#pragma once

#include <cstdint>

namespace vertebra::core {

// Matching one sample against one rule (and its sub-rules, in the same pass).
inline constexpr std::uint32_t kUnitsRejectedByY = 1;      // the sample's output is not the rule's Y
inline constexpr std::uint32_t kUnitsPredicateCheck = 6;   // Y matches: the premise's predicates are compared
inline constexpr std::uint32_t kUnitsPerStatsUpdate = 3;   // each set of statistics the sample is added to

inline constexpr std::uint32_t kUnitsPerSampleBookkeeping = 8;  // add_sample: checks, ring, window totals
inline constexpr std::uint32_t kUnitsPerScannedSample = 3;      // backfill scan: reading one window slot
inline constexpr std::uint32_t kUnitsPerGeneratorStep = 6;      // one parent visit or one refinement
inline constexpr std::uint32_t kUnitsPerLookup = 4;             // plus 3 per 2 table rules, 2 per batch entry
inline constexpr std::uint32_t kUnitsPerVictimCheck = 3;        // table full: per stored rule compared
inline constexpr std::uint32_t kUnitsPerPhaseStep = 1;          // batch bookkeeping, closing a cycle
inline constexpr std::uint32_t kUnitsPerMarkCleared = 1;        // clearing the tried marks: per stored rule

// One comparison of the law test.
inline constexpr std::uint32_t kUnitsPerShortCircuit = 4;  // min support or the means settle it
inline constexpr std::uint32_t kUnitsPerWelch = 28;
inline constexpr std::uint32_t kUnitsPerFisherBase = 88;
inline constexpr std::uint32_t kUnitsPerFisherTerm = 3;
inline constexpr std::uint32_t kFisherMaxTerms = 64;

}  // namespace vertebra::core
