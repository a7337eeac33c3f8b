// The board's hal implementations: clock and the loopback CAN port.
#include <cstdint>

#include "firmware/boards/mps2_an386/board_clock.hpp"
#include "firmware/boards/mps2_an386/loopback_can_port.hpp"
#include "tests/target/harness/target_test.hpp"

namespace {

using vertebra::board::BoardClock;
using vertebra::board::LoopbackCanPort;
using vertebra::hal::CanFilter;
using vertebra::hal::CanFrame;
using vertebra::hal::SendStatus;

CanFrame frame_with_id(std::uint32_t id, std::uint8_t first_byte = 0u) {
  CanFrame frame;
  frame.id = id;
  frame.length = 1u;
  frame.data[0] = first_byte;
  return frame;
}

}  // namespace

VTEST(BoardClock, MonotonicAndAdvancing) {
  const BoardClock clock;
  const std::uint64_t first = clock.now_us();
  std::uint64_t previous = first;
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t now = clock.now_us();
    VCHECK_GE(now, previous);
    previous = now;
  }
  volatile std::uint32_t sink = 0u;
  for (std::uint32_t i = 0u; i < 50000u; ++i) {
    sink = sink + i;
  }
  VCHECK_GT(clock.now_us(), first);
}

VTEST(LoopbackCanPort, SendQueuesAndCounts) {
  LoopbackCanPort<2> port;
  VCHECK(port.send(frame_with_id(0x100u)) == SendStatus::kOk);
  VCHECK(port.send(frame_with_id(0x101u)) == SendStatus::kOk);
  VCHECK(port.send(frame_with_id(0x102u)) == SendStatus::kQueueFull);
  CanFrame bad = frame_with_id(0x800u);
  VCHECK(port.send(bad) == SendStatus::kInvalid);
  VCHECK_EQ(port.counters().sent, 2u);
  VCHECK_EQ(port.counters().send_dropped, 2u);
  CanFrame out;
  VREQUIRE(port.take_sent(out));
  VCHECK_EQ(out.id, 0x100u);
  VREQUIRE(port.take_sent(out));
  VCHECK_EQ(out.id, 0x101u);
  VCHECK(!port.take_sent(out));
}

VTEST(LoopbackCanPort, FiltersGuardTheReceiveQueue) {
  LoopbackCanPort<3, 2> port;
  VCHECK(port.deliver(frame_with_id(0x123u, 7u)));  // no filters: everything passes
  const CanFilter filters[2] = {{0x080u, 0x780u}, {0x010u, 0x7FFu}};
  VREQUIRE(port.set_filters(filters, 2u));
  const CanFilter too_many[3] = {};
  VCHECK(!port.set_filters(too_many, 3u));
  VCHECK(port.accepts(0x0A5u));  // first filter kept in force after the refused call
  VCHECK(!port.deliver(frame_with_id(0x200u)));
  VCHECK(port.deliver(frame_with_id(0x010u, 9u)));
  VCHECK(port.deliver(frame_with_id(0x0FFu)));
  VCHECK(!port.deliver(frame_with_id(0x081u)));  // queue full
  VCHECK_EQ(port.counters().receive_overruns, 1u);
  CanFrame out;
  VREQUIRE(port.receive(out));
  VCHECK_EQ(out.id, 0x123u);
  VCHECK_EQ(out.data[0], 7u);
  VREQUIRE(port.receive(out));
  VCHECK_EQ(out.id, 0x010u);
  VREQUIRE(port.receive(out));
  VCHECK(!port.receive(out));
  VCHECK_EQ(port.counters().received, 3u);
}
