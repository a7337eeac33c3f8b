// Frame loss and jitter on the frames a module node receives (docs/robustness.md), in two places that draw them
// the same way:
//   FrameFaults      the draw for one frame: lost with probability `loss`, otherwise delayed by a uniform whole
//                    number of microseconds in [0, jitter], only for frames of the covered message types; it
//                    counts what it offered, dropped and delayed. The in-process bus's fault
//                    (lockstep::BusFaults) draws with it on simulated time.
//   FaultyPort<Port, Clock>  a hal::CanPort that applies a FrameFaults to every frame it receives from `Port`
//                    and holds delayed frames until `Clock` reaches their due time, then hands them out in due
//                    order (then arrival order). Sending, filters and the port's counters pass through.
//                    `vertebra node --frame-loss/--jitter` wraps its SocketCAN port in it, with the steady clock:
//                    there the delay is wall-clock time, counted from when the node reads the frame.
// Seeded by the caller (std::mt19937_64): the same seed and the same frames give the same losses and delays.
// With neither loss nor jitter nothing is drawn and every frame passes through unchanged.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "hal/can_port.hpp"
#include "protocol/ids.hpp"

namespace vertebra::hal {

struct FrameFaultCounters {
  std::uint64_t offered = 0;       // frames of the covered types the draw was made for
  std::uint64_t dropped = 0;
  std::uint64_t delayed = 0;       // delivered with a delay above zero
  std::uint64_t delay_sum_us = 0;  // over every frame offered and not dropped
  std::uint64_t max_delay_us = 0;
};

class FrameFaults {
 public:
  static constexpr std::uint32_t kAllTypes = 0xFFFFFFFFu;  // bit (1 << protocol::MessageType) per type

  FrameFaults(double loss, std::uint64_t jitter_us, std::uint32_t types, std::uint64_t seed)
      : loss_(loss), jitter_us_(jitter_us), types_(types), rng_(seed) {}

  bool any() const { return loss_ > 0.0 || jitter_us_ > 0; }
  bool covers(const CanFrame& frame) const {
    const auto type = static_cast<unsigned>(protocol::classify(frame.id).type);
    return (types_ & (1u << type)) != 0;
  }
  // nullopt: the frame is lost; otherwise its delay in us (0 for a frame of a type not covered, not counted).
  std::optional<std::uint64_t> draw(const CanFrame& frame) {
    if (!covers(frame)) return 0;
    ++counters_.offered;
    if (loss_ > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < loss_) {
      ++counters_.dropped;
      return std::nullopt;
    }
    if (jitter_us_ == 0) return 0;
    const std::uint64_t d = std::uniform_int_distribution<std::uint64_t>(0, jitter_us_)(rng_);
    if (d > 0) ++counters_.delayed;
    counters_.delay_sum_us += d;
    counters_.max_delay_us = std::max(counters_.max_delay_us, d);
    return d;
  }
  const FrameFaultCounters& counters() const { return counters_; }

 private:
  double loss_;
  std::uint64_t jitter_us_;
  std::uint32_t types_;
  std::mt19937_64 rng_;
  FrameFaultCounters counters_;
};

template <CanPort Port, class Clock>
class FaultyPort {
 public:
  FaultyPort(Port& port, const Clock& clock, FrameFaults faults) : port_(port), clock_(clock), faults_(faults) {}

  SendStatus send(const CanFrame& frame) { return port_.send(frame); }
  bool set_filters(const CanFilter* filters, std::uint8_t count) { return port_.set_filters(filters, count); }
  CanPortCounters counters() const { return port_.counters(); }

  // Takes every frame the port has waiting (each one drawn for), then hands out the earliest one that is due.
  bool receive(CanFrame& out) {
    if (!faults_.any()) return port_.receive(out);
    CanFrame f;
    while (port_.receive(f)) {
      const std::optional<std::uint64_t> delay = faults_.draw(f);
      if (!delay) continue;
      held_.push_back({clock_.now_us() + *delay, order_++, f});
      std::push_heap(held_.begin(), held_.end(), later);
    }
    if (held_.empty() || held_.front().due_us > clock_.now_us()) return false;
    std::pop_heap(held_.begin(), held_.end(), later);
    out = held_.back().frame;
    held_.pop_back();
    return true;
  }

  // When the earliest frame held is due (clock time, us), for a caller that sleeps; nullopt when none is held.
  std::optional<std::uint64_t> next_due_us() const {
    if (held_.empty()) return std::nullopt;
    return held_.front().due_us;
  }
  std::size_t held() const { return held_.size(); }
  const FrameFaultCounters& fault_counters() const { return faults_.counters(); }
  bool any() const { return faults_.any(); }

 private:
  struct Held {
    std::uint64_t due_us = 0;
    std::uint64_t order = 0;
    CanFrame frame;
  };
  // Heap order: the earliest due (then the earliest taken) at the front.
  static bool later(const Held& a, const Held& b) {
    return a.due_us != b.due_us ? a.due_us > b.due_us : a.order > b.order;
  }

  Port& port_;
  const Clock& clock_;
  FrameFaults faults_;
  std::vector<Held> held_;
  std::uint64_t order_ = 0;
};

}  // namespace vertebra::hal
