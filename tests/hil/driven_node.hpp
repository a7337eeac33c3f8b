// A module node driven by a test that plays the plant on vcan0: one cycle at a time, for module kNode alone,
// and the check that the node counts malformed and unknown frames in its STATUS page. Shared by the host-node
// tests (hil_vcan_test.cpp) and the QEMU-node test (hil_qemu_inner.cpp), which must see the same counts.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "hal/host/socketcan_port.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"
#include "protocol/service.hpp"
#include "protocol/units.hpp"
#include "tests/hil/hil_support.hpp"

namespace vertebra::hil_test {

using protocol::CanFrame;
using namespace std::chrono_literals;

inline int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

constexpr std::uint8_t kNode = 2;  // a follower of snake6

template <class M>
inline void send(hal::SocketCanPort& port, const M& m) {
  CanFrame f;
  ASSERT_TRUE(protocol::encode(m, f).ok());
  ASSERT_EQ(port.send(f), hal::SendStatus::kOk);
}

struct CycleSeen {
  bool motor = false;
  bool summary = false;
  std::optional<protocol::StatusFrameErrors> frame_errors;
};

// One cycle as the plant runs it for module kNode alone; returns what the node answered within 5 s.
inline CycleSeen drive_cycle(hal::SocketCanPort& plant, std::uint32_t k, bool episode_start, bool reward) {
  CycleSeen seen;
  send(plant, protocol::Sync{k, episode_start, true});
  protocol::Sensor s;
  s.node = kNode;
  s.cycle = protocol::cycle_low(k);
  s.horizontal = protocol::angle_to_raw(0.2 * std::sin(0.5 * k)).raw;
  send(plant, s);
  if (reward) send(plant, protocol::Reward{k - 1, 120});
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!(seen.motor && seen.summary) && std::chrono::steady_clock::now() < deadline) {
    CanFrame f;
    if (!plant.receive_for(f, 100ms)) continue;
    const protocol::Classified c = protocol::classify(f.id);
    if (c.node != kNode) continue;
    if (c.type == protocol::MessageType::kMotor) {
      protocol::Motor m;
      if (protocol::decode(f, m).ok() && protocol::is_cycle(m.cycle, k)) seen.motor = true;
    } else if (c.type == protocol::MessageType::kStatus) {
      protocol::StatusPage page;
      if (!protocol::status_page(f, page).ok()) continue;
      if (page == protocol::StatusPage::kSummary) {
        protocol::StatusSummary sum;
        if (protocol::decode(f, sum).ok() && protocol::is_cycle(sum.cycle, k)) seen.summary = true;
      } else if (page == protocol::StatusPage::kFrameErrors) {
        protocol::StatusFrameErrors e;
        if (protocol::decode(f, e).ok()) seen.frame_errors = e;
      }
    }
  }
  // Every 10th cycle an error page follows the summary (the frame-errors page on cycles 0, 70, 140, ...).
  const bool page_due = k % 10 == 0;
  bool page_in = !page_due;
  const auto page_deadline = std::chrono::steady_clock::now() + (page_due ? 5s : 20ms);
  CanFrame f;
  while (std::chrono::steady_clock::now() < page_deadline) {
    if (!plant.receive_for(f, page_in ? 20ms : 100ms)) {
      if (page_in) break;
      continue;
    }
    protocol::StatusPage page;
    if (protocol::classify(f.id).node != kNode || !protocol::status_page(f, page).ok()) continue;
    if (page == protocol::StatusPage::kSummary) continue;
    page_in = true;
    protocol::StatusFrameErrors e;
    if (page == protocol::StatusPage::kFrameErrors && protocol::decode(f, e).ok()) seen.frame_errors = e;
  }
  return seen;
}

inline bool ping(hal::SocketCanPort& plant) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    send(plant, protocol::ServiceRequest::read_param(kNode, protocol::ParamId::kNodeId));
    CanFrame f;
    while (plant.receive_for(f, 100ms)) {
      protocol::ServiceResponse r;
      if (protocol::classify(f.id).type == protocol::MessageType::kServiceResponse && protocol::decode(f, r).ok() &&
          r.value == kNode) {
        return true;
      }
    }
  }
  return false;
}

// Sends malformed, unknown and foreign frames at module kNode (which must be answering), then drives it for
// cycles 5..70 and checks that it kept deciding and that its frame-errors STATUS page counts exactly the
// malformed and unknown ones.
inline void check_counts_malformed_frames(hal::SocketCanPort& plant) {
  // Malformed: known identifiers whose frames do not decode (wrong length, values out of range).
  const std::vector<std::string> malformed = {
      "07E#010203",          // SYNC, 3 bytes instead of 5
      "0BE#04",              // REWARD, 1 byte instead of 6
      "0BE#040000000080",    // REWARD with reward -32768 (the one raw value outside the range)
      "07E#0500000080",      // SYNC with a reserved flag bit
      "143#0500FFFFFFFFFF00",// SAMPLE from module 3 with no output (output nibble 15)
      "302#0201204E0000",    // service request to module 2: exploration 20000 (> 10000)
  };
  // Unknown: identifiers outside the message set.
  const std::vector<std::string> unknown = {
      "1C1#00",    // function 7 is reserved
      "7E0#0102",  // function 31 is never used
      "045#00",    // SYNC's function with a module's node id (SYNC comes only from the plant)
  };
  // Frames the kernel keeps out of the node's sockets, and a bad SENSOR for its joint (counted by the joint).
  const std::vector<std::string> ignored = {"12345678#11", "123#R", "0C2#0500FF7F0000"};
  for (const std::string& f : malformed) ASSERT_EQ(shell("cansend " + std::string(kBus) + " " + f), 0) << f;
  for (const std::string& f : unknown) ASSERT_EQ(shell("cansend " + std::string(kBus) + " " + f), 0) << f;
  for (const std::string& f : ignored) ASSERT_EQ(shell("cansend " + std::string(kBus) + " " + f), 0) << f;

  // The refused service request got an answer saying why.
  bool refused = false;
  CanFrame f;
  while (plant.receive_for(f, 200ms)) {
    protocol::ServiceResponse r;
    if (protocol::classify(f.id).type == protocol::MessageType::kServiceResponse && protocol::decode(f, r).ok()) {
      refused = r.status == protocol::ServiceError::kValueOutOfRange && r.param == 1;
    }
  }
  EXPECT_TRUE(refused);

  // The node keeps deciding; its frame-errors STATUS page (every 70th cycle, from cycle 70 on) shows the counts.
  std::optional<protocol::StatusFrameErrors> errors;
  for (std::uint32_t k = 5; k <= 70; ++k) {
    const CycleSeen seen = drive_cycle(plant, k, false, true);
    ASSERT_TRUE(seen.motor) << "no MOTOR for cycle " << k << " after the malformed frames";
    if (seen.frame_errors) errors = seen.frame_errors;
  }
  ASSERT_TRUE(errors.has_value()) << "no frame-errors STATUS page by cycle 70";
  EXPECT_EQ(errors->node, kNode);
  EXPECT_EQ(errors->malformed_frames, malformed.size());
  EXPECT_EQ(errors->unknown_frames, unknown.size());
  EXPECT_EQ(errors->receive_overruns, 0);

}

}  // namespace vertebra::hil_test
