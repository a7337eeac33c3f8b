// Every protocol decoder on an arbitrary frame: each gives a status and never reads outside the frame; a frame
// that decodes re-encodes to the identical frame (every payload has exactly one encoding), and the classifier
// agrees with the decoder that accepted it.
// Input: [0..1] identifier (little-endian, 16 bits: identifiers above 0x7FF are malformed), [2] DLC (any
// value: above 8 is malformed), [3..10] data; missing bytes are 0.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "protocol/codec.hpp"
#include "protocol/ids.hpp"

namespace {

using namespace vertebra::protocol;

bool same(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.length == b.length && std::memcmp(a.data, b.data, a.length) == 0;
}

template <class M>
int check(const CanFrame& frame) {
  M message{};
  const CodecResult r = decode(frame, message);
  if (static_cast<int>(r.status) > static_cast<int>(CodecStatus::kOutOfRange)) std::abort();
  if (!r.ok()) {
    // A failed decode leaves the output as it was (compared field by field: a struct's padding is not).
    if (!(message == M{})) std::abort();
    return 0;
  }
  CanFrame again;
  if (!encode(message, again).ok()) std::abort();  // decoded, so it must encode
  if (!same(frame, again)) std::abort();           // and to the same frame
  return 1;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::uint8_t bytes[11] = {};
  std::memcpy(bytes, data, size < sizeof bytes ? size : sizeof bytes);
  CanFrame frame;
  frame.id = static_cast<std::uint32_t>(bytes[0] | (bytes[1] << 8));
  frame.length = bytes[2];
  std::memcpy(frame.data, bytes + 3, sizeof frame.data);
  // Data bytes past the DLC are not part of the frame: 0, as a receiver's port leaves them.
  if (frame.length < kMaxDataLength) std::memset(frame.data + frame.length, 0, kMaxDataLength - frame.length);

  int decoded = 0;
  decoded += check<Sync>(frame);
  decoded += check<Reward>(frame);
  decoded += check<Sensor>(frame);
  decoded += check<Motor>(frame);
  decoded += check<Sample>(frame);
  decoded += check<StatusSummary>(frame);
  decoded += check<StatusFrameErrors>(frame);
  decoded += check<StatusLearningErrors>(frame);
  decoded += check<StatusIoErrors>(frame);
  decoded += check<StatusLiveness>(frame);
  decoded += check<StatusRoleAndJoint>(frame);
  decoded += check<StatusLostFrames>(frame);
  decoded += check<StatusMendedFrames>(frame);
  decoded += check<ServiceRequest>(frame);
  decoded += check<ServiceResponse>(frame);
  StatusPage page{};
  const bool paged = status_page(frame, page).ok();
  const Classified c = classify(frame.id);
  // One frame is at most one message (STATUS: one page), and only a frame whose identifier classifies.
  if (decoded > 1) std::abort();
  if (decoded == 1 && c.type == MessageType::kUnknown) std::abort();
  if (decoded == 1 && c.type == MessageType::kStatus && !paged) std::abort();
  if (c.type != MessageType::kUnknown && make_id(c.type, c.node) != frame.id) std::abort();
  return 0;
}
