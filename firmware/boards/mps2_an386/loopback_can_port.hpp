// hal::CanPort with no controller behind it: the mps2-an386 has no CAN peripheral, so a module image under QEMU
// talks to an in-image peer (a simulated plant, a test) through a pair of these queues. `send()` puts a frame in
// this port's transmit queue, which the peer drains with `take_sent()`; the peer `deliver()`s frames to the receive
// queue, which the filters guard. Fixed capacity, no heap; full queues drop and count, as a controller would.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/can_port.hpp"

namespace vertebra::board {

template <std::size_t QueueCapacity, std::uint8_t MaxFilters = 8>
class LoopbackCanPort {
 public:
  static_assert(QueueCapacity >= 1);
  static constexpr std::uint8_t kMaxFilters = MaxFilters;

  // hal::CanPort
  hal::SendStatus send(const hal::CanFrame& frame) {
    if (!protocol::is_well_formed(frame)) {
      ++counters_.send_dropped;
      return hal::SendStatus::kInvalid;
    }
    if (!transmit_.push(frame)) {
      ++counters_.send_dropped;
      return hal::SendStatus::kQueueFull;
    }
    ++counters_.sent;
    return hal::SendStatus::kOk;
  }

  bool receive(hal::CanFrame& out) {
    if (!receive_.pop(out)) {
      return false;
    }
    ++counters_.received;
    return true;
  }

  [[nodiscard]] bool set_filters(const hal::CanFilter* filters, std::uint8_t count) {
    if (count > MaxFilters || (count != 0u && filters == nullptr)) {
      return false;
    }
    for (std::uint8_t i = 0; i < count; ++i) {
      filters_[i] = filters[i];
    }
    filter_count_ = count;
    return true;
  }

  hal::CanPortCounters counters() const { return counters_; }

  // The peer's side.
  // Offers a frame to the receive queue: false if the filters reject it or it is malformed (not counted), or the
  // queue is full (counted as an overrun).
  bool deliver(const hal::CanFrame& frame) {
    if (!protocol::is_well_formed(frame) || !accepts(frame.id)) {
      return false;
    }
    if (!receive_.push(frame)) {
      ++counters_.receive_overruns;
      return false;
    }
    return true;
  }
  // Takes the oldest frame this port sent; false when none is waiting.
  bool take_sent(hal::CanFrame& out) { return transmit_.pop(out); }

  bool accepts(std::uint32_t id) const {
    if (filter_count_ == 0u) {
      return true;
    }
    for (std::uint8_t i = 0; i < filter_count_; ++i) {
      if ((id & filters_[i].mask) == (filters_[i].id & filters_[i].mask)) {
        return true;
      }
    }
    return false;
  }

 private:
  class Queue {
   public:
    bool push(const hal::CanFrame& frame) {
      if (count_ == QueueCapacity) {
        return false;
      }
      std::size_t slot = head_ + count_;
      if (slot >= QueueCapacity) {
        slot -= QueueCapacity;
      }
      frames_[slot] = frame;
      ++count_;
      return true;
    }
    bool pop(hal::CanFrame& out) {
      if (count_ == 0u) {
        return false;
      }
      out = frames_[head_];
      head_ = head_ + 1u == QueueCapacity ? 0u : head_ + 1u;
      --count_;
      return true;
    }

   private:
    std::array<hal::CanFrame, QueueCapacity> frames_{};
    std::size_t head_ = 0u;
    std::size_t count_ = 0u;
  };

  Queue transmit_;
  Queue receive_;
  std::array<hal::CanFilter, MaxFilters> filters_{};
  std::uint8_t filter_count_ = 0u;
  hal::CanPortCounters counters_{};
};

static_assert(hal::CanPort<LoopbackCanPort<4>>);

}  // namespace vertebra::board
