// A CAN bus inside one process: the plant and every module node attach an endpoint; a frame one endpoint
// sends is copied, at once and in send order, into the receive queue of every other endpoint whose filters
// accept it (own frames are not looped back, as with SocketCAN's default). Delivery is therefore
// deterministic: the lockstep runner drives everything from one thread (the bus is not thread-safe).
//
// Each endpoint's receive queue has a capacity fixed when it attaches; a frame arriving at a full queue is
// dropped for that endpoint and counted (receive_overruns), like a CAN controller's FIFO overrun. The bus
// counts frames per message type and the worst-case bits they occupy on a real bus (protocol/bus_load.hpp),
// so a run can report the load it would put on a 500 kbit/s or 1 Mbit/s bus.
//
// Fault injection (tests, `vertebra learn --frame-loss/--jitter`): with a DeliveryFault set, every copy of a
// frame is first offered to it: it may drop the copy (counted in fault_drops) or delay it to a later time of the
// fault's clock; delayed copies wait in the bus and are placed in their queues, in the order they fall due, by
// release(now) or by the next transmit. Without one, delivery is as above.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "hal/can_port.hpp"
#include "protocol/bus_load.hpp"

namespace vertebra::hal {

struct BusStats {
  protocol::TypeCounts frames_by_type = {};  // indexed by static_cast<size_t>(protocol::MessageType)
  std::uint64_t frames = 0;                  // frames put on the bus
  std::uint64_t bits = 0;                    // worst-case bits with stuffing and intermission
  std::uint64_t unstuffed_bits = 0;
  std::uint64_t deliveries = 0;              // copies placed into receive queues
  std::uint64_t overruns = 0;                // copies dropped at full receive queues (all endpoints)
  std::uint64_t rejected = 0;                // malformed frames send() refused
  std::uint64_t fault_drops = 0;             // copies a DeliveryFault dropped
  std::uint64_t fault_delays = 0;            // copies a DeliveryFault delivered later than sent

  std::uint64_t frames_of(protocol::MessageType type) const {
    return frames_by_type[static_cast<std::size_t>(type)];
  }
  // Worst-case share of a bus at `bitrate` these frames used over `seconds`.
  double load(double seconds, std::uint32_t bitrate) const { return protocol::bus_load(bits, seconds, bitrate); }
};

class InProcessBus;

// What happens to one copy of a frame on its way to one endpoint (see the top). Not owned by the bus.
class DeliveryFault {
 public:
  DeliveryFault() = default;
  DeliveryFault(const DeliveryFault&) = delete;
  DeliveryFault& operator=(const DeliveryFault&) = delete;
  DeliveryFault(DeliveryFault&&) = delete;
  DeliveryFault& operator=(DeliveryFault&&) = delete;
  virtual ~DeliveryFault() = default;
  // The fault's clock, in us (the lockstep runner's simulated clock).
  virtual std::uint64_t now_us() const = 0;
  // nullopt: the copy is lost; otherwise the time (>= now_us()) at which it reaches the receiver's queue.
  virtual std::optional<std::uint64_t> due_us(const CanFrame& frame, std::size_t sender, std::size_t receiver) = 0;
};

// One endpoint. Satisfies hal::CanPort. Owned by its bus; neither copyable nor movable.
class InProcessPort {
 public:
  static constexpr std::uint8_t kMaxFilters = 16;

  InProcessPort(const InProcessPort&) = delete;
  ~InProcessPort() = default;
  InProcessPort& operator=(const InProcessPort&) = delete;

  SendStatus send(const CanFrame& frame);
  bool receive(CanFrame& out);
  [[nodiscard]] bool set_filters(const CanFilter* filters, std::uint8_t count);
  CanPortCounters counters() const { return counters_; }

  // Whether a frame with this identifier passes the filters.
  bool accepts(std::uint32_t id) const;
  std::size_t pending() const { return count_; }
  std::size_t queue_capacity() const { return queue_.size(); }
  std::size_t index() const { return index_; }  // attach order, 0-based

  // A disconnected endpoint (a module cut off the bus) sends nothing (kBusOff, counted as send_dropped) and
  // receives nothing; frames already queued stay readable.
  void set_connected(bool connected) { connected_ = connected; }
  bool connected() const { return connected_; }

 private:
  friend class InProcessBus;
  InProcessPort(InProcessBus& bus, std::size_t index, std::size_t queue_capacity);
  bool deliver(const CanFrame& frame);  // false when the queue was full (counted)

  InProcessBus* bus_;
  std::size_t index_;
  std::vector<CanFrame> queue_;  // ring buffer, allocated once at attach
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::array<CanFilter, kMaxFilters> filters_ = {};
  std::uint8_t filter_count_ = 0;
  CanPortCounters counters_ = {};
  bool connected_ = true;
};

class InProcessBus {
 public:
  static constexpr std::size_t kDefaultQueueCapacity = 256;

  // Called with every frame put on the bus and the sender's index, after delivery (a trace, a recorder).
  using Monitor = std::function<void(const CanFrame& frame, std::size_t sender)>;

  InProcessBus() = default;
  InProcessBus(const InProcessBus&) = delete;
  ~InProcessBus() = default;
  InProcessBus& operator=(const InProcessBus&) = delete;

  // A new endpoint whose receive queue holds `queue_capacity` frames (>= 1, else std::invalid_argument).
  // The reference stays valid as long as the bus lives.
  InProcessPort& attach(std::size_t queue_capacity = kDefaultQueueCapacity);

  std::size_t endpoint_count() const { return ports_.size(); }
  InProcessPort& endpoint(std::size_t index) { return *ports_.at(index); }

  const BusStats& stats() const { return stats_; }
  void reset_stats() { stats_ = BusStats{}; }
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }

  // Fault injection (see the top); nullptr removes it (copies still waiting are then delivered by release()).
  void set_delivery_fault(DeliveryFault* fault) { fault_ = fault; }
  // Places every delayed copy due at or before `now_us` into its queue, in due order (then send order).
  void release(std::uint64_t now_us);
  std::size_t delayed() const { return delayed_.size(); }

 private:
  friend class InProcessPort;
  void transmit(const InProcessPort& sender, const CanFrame& frame);
  void place(InProcessPort& port, const CanFrame& frame);

  struct Delayed {
    std::uint64_t due_us = 0;
    std::uint64_t order = 0;
    std::size_t receiver = 0;
    CanFrame frame;
  };

  std::vector<std::unique_ptr<InProcessPort>> ports_;
  DeliveryFault* fault_ = nullptr;
  std::vector<Delayed> delayed_;
  std::uint64_t delayed_order_ = 0;
  BusStats stats_;
  Monitor monitor_;
};

static_assert(CanPort<InProcessPort>);

}  // namespace vertebra::hal
