// The learner's rule table: at most Cap::kRules rules, compact in [0, size()), each with its exact statistics
// (RuleEntry). The search adds and drops rules, the decision reads them. Order is not meaningful, but it is
// deterministic: a removal moves the last rule into the freed slot.
//
// Table full: an incoming rule replaces the stored non-base rule with the lowest estimate (ties: smaller support,
// then the later slot) when it is a base rule or its estimate is higher; otherwise it is not stored. Base
// rules are never evicted. Estimates are compared exactly (cross-multiplied integers).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/counters.hpp"
#include "firmware/core/decision.hpp"
#include "firmware/core/rule.hpp"
#include "firmware/core/stats.hpp"
#include "firmware/core/work_units.hpp"

namespace vertebra::core {

template <class Cap>
class RuleTable {
 public:
  using Entry = RuleEntry<Cap>;

  constexpr void clear() { size_ = 0; }
  constexpr std::uint16_t size() const { return size_; }
  constexpr bool full() const { return size_ >= Cap::kRules; }
  constexpr Entry& operator[](std::size_t i) { return entries_[i]; }
  constexpr const Entry& operator[](std::size_t i) const { return entries_[i]; }
  constexpr Entry* data() { return entries_.data(); }

  // Appends e (the caller checked full()) and returns its slot.
  constexpr Entry& append(const Entry& e) {
    entries_[size_] = e;
    return entries_[size_++];
  }

  // The slot of the rule with e's premise, or kNoRule.
  constexpr std::uint16_t find(const Entry& e) const {
    for (std::uint16_t i = 0; i < size_; ++i) {
      if (entries_[i].same_premise(e)) return i;
    }
    return kNoRule;
  }

  constexpr void remove(std::uint16_t slot) {
    --size_;
    if (slot != size_) entries_[slot] = entries_[size_];
  }

  // Stores a rule the search accepted, by the table-full policy above. Returns whether it was stored.
  constexpr bool store(const Entry& c, std::uint32_t& units, Counters& counters) {
    if (size_ < Cap::kRules) {
      entries_[size_++] = c;
      return true;
    }
    units += kUnitsPerVictimCheck * size_;
    std::uint16_t victim = kNoRule;
    for (std::uint16_t i = 0; i < size_; ++i) {
      const Entry& e = entries_[i];
      if (e.base()) continue;
      if (victim == kNoRule || weaker_or_equal(e, entries_[victim])) victim = i;
    }
    if (victim == kNoRule || (!c.base() && !weaker(entries_[victim], c))) {
      ++counters.table_full_rejections;
      return false;
    }
    entries_[victim] = c;
    ++counters.table_full_evictions;
    return true;
  }

 private:
  // Estimate order for eviction; an empty rule ranks lowest.
  static constexpr int compare_estimates(const Entry& a, const Entry& b) {
    if (a.own.n == 0 || b.own.n == 0) return (a.own.n == 0 ? 0 : 1) - (b.own.n == 0 ? 0 : 1);
    const int c = compare_means(a.own, b.own);
    if (c != 0) return c;
    return a.own.n < b.own.n ? -1 : (a.own.n > b.own.n ? 1 : 0);
  }
  static constexpr bool weaker(const Entry& a, const Entry& b) { return compare_estimates(a, b) < 0; }
  static constexpr bool weaker_or_equal(const Entry& a, const Entry& b) { return compare_estimates(a, b) <= 0; }

  std::array<Entry, Cap::kRules> entries_{};
  std::uint16_t size_ = 0;
};

}  // namespace vertebra::core
