// The last `capacity` values of a series that may run for days: what a figure over the end of a run (the last
// minute, the last 10 s) needs, in memory that does not grow with the run. Allocated once; adding a value to a
// full window drops the oldest.
#pragma once

#include <cstddef>
#include <vector>

namespace vertebra::sim {

template <class T>
class RecentValues {
 public:
  RecentValues() = default;
  explicit RecentValues(std::size_t capacity) : values_(capacity) {}

  void add(const T& value) {
    ++added_;
    if (values_.empty()) return;
    values_[next_] = value;
    next_ = next_ + 1 == values_.size() ? 0 : next_ + 1;
    if (kept_ < values_.size()) ++kept_;
  }

  std::size_t capacity() const { return values_.size(); }
  std::size_t size() const { return kept_; }       // the values kept, at most capacity()
  std::size_t added() const { return added_; }     // every value ever added
  // The k-th newest value kept: 0 is the last one added; k < size().
  const T& from_newest(std::size_t k) const {
    const std::size_t back = k + 1;
    return values_[next_ >= back ? next_ - back : next_ + values_.size() - back];
  }
  // The k-th oldest value kept: 0 is the oldest; k < size().
  const T& from_oldest(std::size_t k) const { return from_newest(kept_ - 1 - k); }

 private:
  std::vector<T> values_;
  std::size_t next_ = 0;  // where the next value goes
  std::size_t kept_ = 0;
  std::size_t added_ = 0;
};

}  // namespace vertebra::sim
