// The experience window: a fixed-capacity ring of samples pooled from all neurons, oldest evicted first.
// Samples are addressed by a 32-bit sequence number (wrapping), so a scan can name a position that survives
// inserts and evictions. Each slot also keeps the sample's Fisher binarisation bit, fixed when it entered, so
// removing a sample subtracts exactly what adding it added.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/sample.hpp"

namespace vertebra::core {

template <class Cap>
class Window {
 public:
  // The stored form: attribute bytes as rules index them (0 = neuron, 1 + k = input k), then output, reward.
  struct Slot {
    std::array<std::uint8_t, Cap::kAttributes> key{};
    std::uint8_t output = 0;
    std::int16_t reward = 0;
  };

  // Empties the window and sets its runtime capacity (2..Cap::kWindow; other values clamp into that range).
  constexpr void reset(std::uint32_t capacity) {
    capacity_ = capacity < 2 ? 2u : (capacity > Cap::kWindow ? static_cast<std::uint32_t>(Cap::kWindow) : capacity);
    oldest_index_ = 0;
    count_ = 0;
    oldest_seq_ = 0;
    high_.fill(0u);
  }

  constexpr std::uint32_t capacity() const { return capacity_; }
  constexpr std::uint32_t size() const { return count_; }
  constexpr bool full() const { return count_ == capacity_; }
  constexpr bool empty() const { return count_ == 0; }

  // Sequence numbers of the oldest sample and one past the newest.
  constexpr std::uint32_t oldest_seq() const { return oldest_seq_; }
  constexpr std::uint32_t end_seq() const { return oldest_seq_ + count_; }
  // True when seq names a sample in the window.
  constexpr bool holds(std::uint32_t seq) const { return seq - oldest_seq_ < count_; }

  // The sample with sequence number seq (which must be held).
  constexpr const Slot& at(std::uint32_t seq) const { return slots_[index_of(seq)]; }
  constexpr bool high(std::uint32_t seq) const { return high_at(index_of(seq)); }
  // The same through the ring position, for scans that compute it once per sample.
  constexpr std::uint32_t position(std::uint32_t seq) const { return index_of(seq); }
  constexpr const Slot& slot_at(std::uint32_t position) const { return slots_[position]; }
  constexpr bool high_at(std::uint32_t position) const {
    return ((high_[position >> 5] >> (position & 31u)) & 1u) != 0u;
  }

  // Appends a sample; the caller evicts first when the window is full (returns false and stores nothing then).
  constexpr bool push(const Slot& slot, bool is_high) {
    if (full()) return false;
    const std::uint32_t i = index_of(oldest_seq_ + count_);
    slots_[i] = slot;
    const std::uint32_t bit = 1u << (i & 31u);
    if (is_high) {
      high_[i >> 5] |= bit;
    } else {
      high_[i >> 5] &= ~bit;
    }
    ++count_;
    return true;
  }

  // Removes the oldest sample (no effect on an empty window).
  constexpr void pop() {
    if (count_ == 0) return;
    ++oldest_seq_;
    ++oldest_index_;
    if (oldest_index_ == capacity_) oldest_index_ = 0;
    --count_;
  }

  static constexpr Slot to_slot(const Sample<Cap>& s) {
    Slot slot;
    slot.key[0] = s.neuron;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) slot.key[1 + k] = s.levels[k];
    slot.output = s.output;
    slot.reward = s.reward;
    return slot;
  }
  static constexpr Sample<Cap> to_sample(const Slot& slot) {
    Sample<Cap> s;
    s.neuron = slot.key[0];
    for (std::size_t k = 0; k < Cap::kInputs; ++k) s.levels[k] = slot.key[1 + k];
    s.output = slot.output;
    s.reward = slot.reward;
    return s;
  }

 private:
  constexpr std::uint32_t index_of(std::uint32_t seq) const {
    std::uint32_t i = oldest_index_ + (seq - oldest_seq_);
    if (i >= capacity_) i -= capacity_;
    return i;
  }

  std::array<Slot, Cap::kWindow> slots_{};
  std::array<std::uint32_t, (Cap::kWindow + 31) / 32> high_{};
  std::uint32_t capacity_ = static_cast<std::uint32_t>(Cap::kWindow);
  std::uint32_t oldest_index_ = 0;
  std::uint32_t count_ = 0;
  std::uint32_t oldest_seq_ = 0;
};

}  // namespace vertebra::core
