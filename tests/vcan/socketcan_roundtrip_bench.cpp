// Benchmark (not a test): what a frame costs over SocketCAN between two processes, the way host-in-the-loop
// nodes talk. A parent sends a frame and waits for the child's echo (round trip), then streams frames the child
// counts (one-way rate). Prints one line per measure; docs/vcan.md reports the numbers.
//   tools/vcan-run -- build/.../vcan_socketcan_roundtrip_bench [round_trips] [stream_frames]
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hal/host/socketcan_port.hpp"

namespace {

using vertebra::hal::CanFilter;
using vertebra::hal::CanFrame;
using vertebra::hal::SendStatus;
using vertebra::hal::SocketCanOptions;
using vertebra::hal::SocketCanPort;
using namespace std::chrono_literals;

constexpr std::uint32_t kPing = 0x100;
constexpr std::uint32_t kPong = 0x101;
constexpr std::uint32_t kStream = 0x102;
constexpr std::uint32_t kDone = 0x103;

SocketCanPort open_or_exit(const char* name) {
  SocketCanOptions options;
  options.receive_buffer_bytes = 1 << 20;
  auto opened = SocketCanPort::open(name, options);
  if (!opened) {
    std::fprintf(stderr, "%s\n", opened.error().c_str());
    std::exit(2);
  }
  return std::move(opened).value();
}

// Sends, retrying while the transmit queue is full.
bool send_frame(SocketCanPort& port, std::uint32_t id, std::uint32_t sequence) {
  CanFrame frame;
  frame.id = id;
  frame.length = 4;
  for (int i = 0; i < 4; ++i) frame.data[i] = static_cast<std::uint8_t>(sequence >> (8 * i));
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const SendStatus status = port.send(frame);
    if (status == SendStatus::kOk) return true;
    if (status != SendStatus::kQueueFull) return false;
    usleep(100);
  }
  return false;
}

// The child: echoes pings, counts streamed frames, reports the count in the kDone echo.
int echo_side(const char* name) {
  SocketCanPort port = open_or_exit(name);
  const CanFilter filters[] = {{kPing, 0x7FF}, {kStream, 0x7FF}, {kDone, 0x7FF}};
  if (!port.set_filters(filters, 3)) return 1;
  std::uint32_t streamed = 0;
  CanFrame frame;
  while (port.receive_for(frame, 10s)) {
    if (frame.id == kPing) {
      send_frame(port, kPong, 0);
    } else if (frame.id == kStream) {
      ++streamed;
    } else if (frame.id == kDone) {
      send_frame(port, kPong, streamed);
      return 0;
    }
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const char* name = "vcan0";
  const long round_trips = argc > 1 ? std::atol(argv[1]) : 2000;
  const long stream_frames = argc > 2 ? std::atol(argv[2]) : 20000;

  SocketCanPort port = open_or_exit(name);
  const CanFilter pong = {kPong, 0x7FF};
  if (!port.set_filters(&pong, 1)) {
    std::fprintf(stderr, "%s: the port refused the filter\n", name);
    return 1;
  }

  const pid_t child = fork();
  if (child == 0) return echo_side(name);

  // Wait until the child listens: ping until the first pong.
  CanFrame frame;
  bool ready = false;
  for (int attempt = 0; attempt < 200 && !ready; ++attempt) {
    send_frame(port, kPing, 0);
    ready = port.receive_for(frame, 50ms);
  }
  while (port.receive_for(frame, 100ms)) {
  }
  if (!ready) {
    std::fprintf(stderr, "the echo process never answered\n");
    return 1;
  }

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  long completed = 0;
  for (; completed < round_trips; ++completed) {
    if (!send_frame(port, kPing, static_cast<std::uint32_t>(completed)) || !port.receive_for(frame, 5s)) break;
  }
  const double round_trip_s = std::chrono::duration<double>(Clock::now() - start).count();

  const auto stream_start = Clock::now();
  long sent = 0;
  for (; sent < stream_frames; ++sent) {
    if (!send_frame(port, kStream, static_cast<std::uint32_t>(sent))) break;
  }
  // The child's queue may be overrunning: the end marker can be lost like any streamed frame, so repeat it.
  std::uint32_t counted = 0;
  bool answered = false;
  for (int attempt = 0; attempt < 100 && !answered; ++attempt) {
    send_frame(port, kDone, 0);
    answered = port.receive_for(frame, 100ms);
  }
  if (answered) {
    for (int i = 0; i < 4; ++i) counted |= static_cast<std::uint32_t>(frame.data[i]) << (8 * i);
  }
  const double stream_s = std::chrono::duration<double>(Clock::now() - stream_start).count();

  int status = 0;
  waitpid(child, &status, 0);
  std::printf("round trips: %ld in %.3f s: %.1f us per round trip (%.0f round trips/s)\n", completed, round_trip_s,
              1e6 * round_trip_s / static_cast<double>(completed > 0 ? completed : 1),
              static_cast<double>(completed) / round_trip_s);
  // Frames the receiver's queue could not hold are lost, as on a bus whose node falls behind: reported, not an
  // error of the measurement.
  std::printf("one-way stream: %ld sent, %u received in %.3f s: %.0f frames/s received\n", sent, counted, stream_s,
              static_cast<double>(counted) / stream_s);
  return completed == round_trips ? 0 : 1;
}
