// When a series first reached a value that is known only once the series has ended (the learning run's "first
// time the 10 s mean reached 80% of the run's own final speed"), without keeping the series.
//
// The first time the series reached X is always at one of its record highs (a value above every earlier one):
// whatever came before it was below X. So the record highs and their times answer the question exactly for
// every X, and nothing else needs keeping. They are not bounded in number as a window is, but they grow only
// when the series beats its best so far, not with its length: a speed that levels off, however long the run,
// adds one rarely, and never more than one a period.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace vertebra::sim {

class FirstReach {
 public:
  // Values below `floor` are not kept: ask only about values at or above it.
  explicit FirstReach(double floor) : floor_(floor) {}

  void add(double time, double value) {
    // NaN beats nothing, and reaches nothing: it is never a record.
    if (records_.empty() ? value >= floor_ : value > records_.back().value) records_.push_back({time, value});
  }

  // The time of the first value >= x (x >= floor), or none.
  std::optional<double> first_time_at_least(double x) const {
    for (const Record& r : records_) {
      if (r.value >= x) return r.time;
    }
    return std::nullopt;
  }

  std::size_t records() const { return records_.size(); }

 private:
  struct Record {
    double time;
    double value;
  };
  double floor_;
  std::vector<Record> records_;
};

}  // namespace vertebra::sim
