// The simulated time as `vertebra hil`'s supervisor follows it for --kill and --revive: a socket on the run's
// interface, filtered in the kernel to the plant's SYNC frames, whose latest cycle is the simulator's. It only
// listens (sends nothing), so the run's frames and their counts are what they are without it.
#pragma once

#include <cstdint>
#include <optional>

#include "hal/host/socketcan_port.hpp"
#include "sim_host/hil/supervisor.hpp"

namespace vertebra::sim::hil {

class SyncListener final : public CycleSource {
 public:
  // Listens on `port` (opened on the run's interface); filtered() is false when the filter was refused.
  explicit SyncListener(hal::SocketCanPort port);
  bool filtered() const { return filtered_; }
  int fd() const override { return port_.fd(); }
  // Reads every SYNC waiting; the highest cycle heard so far.
  std::optional<std::uint32_t> cycle() override;

 private:
  hal::SocketCanPort port_;
  bool filtered_ = false;
  std::optional<std::uint32_t> latest_;
};

}  // namespace vertebra::sim::hil
