#include "sim_host/hil/sync_listener.hpp"

#include <utility>

#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"

namespace vertebra::sim::hil {

SyncListener::SyncListener(hal::SocketCanPort port) : port_(std::move(port)) {
  const hal::CanFilter sync{protocol::make_id(protocol::MessageType::kSync, protocol::kPlantNodeId),
                            protocol::kMaxStandardId};
  filtered_ = port_.set_filters(&sync, 1);
}

std::optional<std::uint32_t> SyncListener::cycle() {
  protocol::CanFrame f;
  while (port_.receive(f)) {
    protocol::Sync s;
    if (!protocol::decode(f, s).ok()) continue;
    if (!latest_ || s.cycle > *latest_) latest_ = s.cycle;
  }
  return latest_;
}

}  // namespace vertebra::sim::hil
