// The HAL interfaces as the firmware sees them: minimal MCU-style implementations (no heap, no OS) satisfy
// the concepts, and a node-like template can be written against them alone. Compiled with the firmware flags
// (-fno-exceptions -fno-rtti, conversion warnings); GoogleTest stays out of this file so the two flag sets
// never meet in one translation unit. firmware_interfaces_test.cpp runs it.
#include <array>
#include <cstdint>
#include <cstring>

#include "hal/can_port.hpp"
#include "hal/cycle_clock.hpp"
#include "hal/joint_io.hpp"
#include "hal/storage.hpp"

namespace vertebra::hal {

int run_firmware_interface_probe();

namespace {

struct FixedPort {
  std::array<CanFrame, 4> sent = {};
  std::uint8_t count = 0;
  SendStatus send(const CanFrame& frame) {
    if (count == sent.size()) return SendStatus::kQueueFull;
    sent[count++] = frame;
    return SendStatus::kOk;
  }
  bool receive(CanFrame&) { return false; }
  bool set_filters(const CanFilter*, std::uint8_t n) { return n <= 2; }
  CanPortCounters counters() const { return {}; }
};

struct FixedJoint {
  JointTargets last = {};
  JointReading read() { return {0.5f, -0.5f, 9, true, true}; }
  JointStatus set_targets(const JointTargets& t, std::uint32_t) {
    last = t;
    return JointStatus::kOk;
  }
};

struct TickClock {
  std::uint64_t ticks = 0;
  std::uint64_t now_us() const { return ticks; }
};

// A flash sector written in place: the blob's size is programmed last, so an unfinished save leaves none.
struct FlashSector {
  std::array<std::uint8_t, 32> cells = {};
  std::size_t used = 0;
  std::size_t written = 0;
  bool writing = false;
  std::size_t capacity() { return cells.size(); }
  StorageStatus begin_save() {
    used = 0;
    written = 0;
    writing = true;
    return StorageStatus::kOk;
  }
  StorageStatus append(const std::uint8_t* data, std::size_t size) {
    if (!writing) return StorageStatus::kNotWriting;
    if (size > cells.size() - written) {
      writing = false;
      return StorageStatus::kTooLarge;
    }
    std::memcpy(cells.data() + written, data, size);
    written += size;
    return StorageStatus::kOk;
  }
  StorageStatus commit() {
    if (!writing) return StorageStatus::kNotWriting;
    used = written;
    writing = false;
    return StorageStatus::kOk;
  }
  LoadResult saved() { return used == 0 ? LoadResult{StorageStatus::kEmpty, 0} : LoadResult{StorageStatus::kOk, used}; }
  StorageStatus read(std::size_t offset, std::uint8_t* out, std::size_t size) {
    if (offset > used || size > used - offset) return StorageStatus::kOutOfRange;
    std::memcpy(out, cells.data() + offset, size);
    return StorageStatus::kOk;
  }
  StorageStatus erase() {
    used = 0;
    return StorageStatus::kOk;
  }
};

static_assert(CanPort<FixedPort>);
static_assert(JointIo<FixedJoint>);
static_assert(CycleClock<TickClock>);
static_assert(Storage<FlashSector>);

struct NotAPort {
  bool send(const CanFrame&) { return true; }  // wrong return type
};
static_assert(!CanPort<NotAPort>);
static_assert(!JointIo<FixedPort>);
static_assert(!Storage<FixedJoint>);

// A node-shaped template that uses only the concepts.
template <CanPort Port, JointIo Joint, CycleClock Clock>
std::uint32_t echo_joint(Port& port, Joint& joint, const Clock& clock) {
  const JointReading reading = joint.read();
  joint.set_targets({reading.horizontal, reading.vertical}, reading.cycle);
  CanFrame frame;
  frame.id = 0x100;
  frame.length = 1;
  frame.data[0] = static_cast<std::uint8_t>(clock.now_us() & 0xFFu);
  return port.send(frame) == SendStatus::kOk ? 1u : 0u;
}

}  // namespace

// 0 when every check passed, else the number of the first failed check.
int run_firmware_interface_probe() {
  FixedPort port;
  FixedJoint joint;
  TickClock clock{0x1234};
  if (echo_joint(port, joint, clock) != 1u) return 1;
  if (port.sent[0].data[0] != 0x34) return 2;
  if (joint.last.horizontal != 0.5f) return 3;
  FlashSector flash;
  const std::uint8_t blob[3] = {7, 8, 9};
  if (save_blob(flash, blob, 3) != StorageStatus::kOk) return 4;
  std::uint8_t out[2];
  if (load_blob(flash, out, 2).status != StorageStatus::kBufferTooSmall) return 5;
  std::uint8_t all[3];
  const LoadResult loaded = load_blob(flash, all, 3);
  if (loaded.status != StorageStatus::kOk || loaded.size != 3 || all[2] != 9) return 6;
  if (std::strcmp(to_string(StorageStatus::kCorrupt), "saved blob is corrupt") != 0) return 8;
  return 0;
}

}  // namespace vertebra::hal
