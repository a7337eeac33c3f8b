#include "hal/host/in_process_bus.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "protocol/ids.hpp"

namespace vertebra::hal {

InProcessPort::InProcessPort(InProcessBus& bus, std::size_t index, std::size_t queue_capacity)
    : bus_(&bus), index_(index), queue_(queue_capacity) {}

SendStatus InProcessPort::send(const CanFrame& frame) {
  if (!protocol::is_well_formed(frame)) {
    ++counters_.send_dropped;
    ++bus_->stats_.rejected;
    return SendStatus::kInvalid;
  }
  if (!connected_) {
    ++counters_.send_dropped;
    return SendStatus::kBusOff;
  }
  ++counters_.sent;
  bus_->transmit(*this, frame);
  return SendStatus::kOk;
}

bool InProcessPort::receive(CanFrame& out) {
  if (count_ == 0) return false;
  out = queue_[head_];
  head_ = (head_ + 1) % queue_.size();
  --count_;
  ++counters_.received;
  return true;
}

bool InProcessPort::set_filters(const CanFilter* filters, std::uint8_t count) {
  if (count > kMaxFilters || (count > 0 && filters == nullptr)) return false;
  for (std::uint8_t i = 0; i < count; ++i) filters_[i] = filters[i];
  filter_count_ = count;
  return true;
}

bool InProcessPort::accepts(std::uint32_t id) const {
  if (filter_count_ == 0) return true;
  for (std::uint8_t i = 0; i < filter_count_; ++i) {
    if ((id & filters_[i].mask) == (filters_[i].id & filters_[i].mask)) return true;
  }
  return false;
}

bool InProcessPort::deliver(const CanFrame& frame) {
  if (count_ == queue_.size()) {
    ++counters_.receive_overruns;
    return false;
  }
  queue_[(head_ + count_) % queue_.size()] = frame;
  ++count_;
  return true;
}

InProcessPort& InProcessBus::attach(std::size_t queue_capacity) {
  if (queue_capacity == 0) throw std::invalid_argument("InProcessBus::attach: receive queue capacity must be >= 1");
  ports_.push_back(std::unique_ptr<InProcessPort>(new InProcessPort(*this, ports_.size(), queue_capacity)));
  return *ports_.back();
}

void InProcessBus::transmit(const InProcessPort& sender, const CanFrame& sent) {
  // Only `length` bytes exist on a real bus: receivers never see what lay beyond them in the sender's struct.
  CanFrame frame = sent;
  for (std::size_t i = frame.length; i < protocol::kMaxDataLength; ++i) frame.data[i] = 0;
  ++stats_.frames;
  ++stats_.frames_by_type[static_cast<std::size_t>(protocol::classify(frame.id).type)];
  stats_.bits += protocol::worst_case_frame_bits(frame.length);
  stats_.unstuffed_bits += protocol::unstuffed_frame_bits(frame.length);
  if (fault_ != nullptr) release(fault_->now_us());
  for (const auto& port : ports_) {
    if (port.get() == &sender || !port->connected_ || !port->accepts(frame.id)) continue;
    if (fault_ != nullptr) {
      const std::optional<std::uint64_t> due = fault_->due_us(frame, sender.index_, port->index_);
      if (!due) {
        ++stats_.fault_drops;
        continue;
      }
      if (*due > fault_->now_us()) {
        ++stats_.fault_delays;
        delayed_.push_back({*due, delayed_order_++, port->index_, frame});
        continue;
      }
    }
    place(*port, frame);
  }
  if (monitor_) monitor_(frame, sender.index_);
}

void InProcessBus::place(InProcessPort& port, const CanFrame& frame) {
  if (port.deliver(frame)) {
    ++stats_.deliveries;
  } else {
    ++stats_.overruns;
  }
}

void InProcessBus::release(std::uint64_t now_us) {
  if (delayed_.empty()) return;
  std::stable_sort(delayed_.begin(), delayed_.end(), [](const Delayed& a, const Delayed& b) {
    return a.due_us != b.due_us ? a.due_us < b.due_us : a.order < b.order;
  });
  std::size_t n = 0;
  while (n < delayed_.size() && delayed_[n].due_us <= now_us) ++n;
  for (std::size_t i = 0; i < n; ++i) {
    InProcessPort& port = *ports_[delayed_[i].receiver];
    if (port.connected_) place(port, delayed_[i].frame);
  }
  delayed_.erase(delayed_.begin(), delayed_.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace vertebra::hal
