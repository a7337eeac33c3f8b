// The rule-record transfer on the client side: arbitrary service-response frames fed to a RuleAssembler. The
// assembler never accepts a frame that is not the next segment of its rule, completes only after segments
// 0..4 in order, and the record it then holds decodes or fails with kOutOfRange; a record that decodes
// re-encodes to the same bytes, and its segments, made again, assemble to the same record.
// Input: [0..1] the rule being read, then frames of 11 bytes ([0..1] identifier, [2] DLC, [3..10] data); a
// frame's first byte with bit 7 set restarts the assembler on the rule in its next two bytes instead.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/rule_record.hpp"

namespace {

using namespace vertebra::protocol;

void check_record(const RuleBytes& bytes) {
  RuleRecord rule{};
  const CodecResult r = decode_rule_record(bytes, rule);
  if (!r.ok()) {
    if (r.status != CodecStatus::kOutOfRange || r.offset >= kRuleRecordSize) std::abort();
    return;
  }
  RuleBytes again{};
  if (!encode_rule_record(rule, again).ok() || again != bytes) std::abort();
  // Served again as segments by a module and assembled by a fresh client: the same bytes.
  RuleAssembler client;
  client.start(7);
  for (std::uint8_t s = 0; s < kRuleRecordSegments; ++s) {
    ServiceResponse segment;
    if (!make_rule_segment(3, 7, again, s, segment).ok()) std::abort();
    CanFrame frame;
    if (!encode(segment, frame).ok()) std::abort();
    ServiceResponse heard;
    if (!decode(frame, heard).ok()) std::abort();
    const AssemblyStatus a = client.add(heard);
    if (a != (s + 1 == kRuleRecordSegments ? AssemblyStatus::kComplete : AssemblyStatus::kIncomplete)) std::abort();
  }
  if (client.bytes() != bytes) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  RuleAssembler assembler;
  assembler.start(static_cast<std::uint16_t>(data[0] | (data[1] << 8)));
  std::size_t at = 2;
  while (at < size) {
    std::uint8_t bytes[11] = {};
    const std::size_t n = size - at < sizeof bytes ? size - at : sizeof bytes;
    std::memcpy(bytes, data + at, n);
    at += n;
    if ((bytes[0] & 0x80u) != 0) {
      assembler.start(static_cast<std::uint16_t>(bytes[1] | (bytes[2] << 8)));
      continue;
    }
    CanFrame frame;
    frame.id = static_cast<std::uint32_t>(bytes[0] | (bytes[1] << 8));
    frame.length = bytes[2] <= kMaxDataLength ? bytes[2] : static_cast<std::uint8_t>(bytes[2] % 9u);
    std::memcpy(frame.data, bytes + 3, frame.length);
    ServiceResponse response;
    if (!decode(frame, response).ok()) continue;
    const std::uint8_t before = assembler.next_segment();
    const bool was_complete = assembler.complete();
    const AssemblyStatus s = assembler.add(response);
    const bool accepted = s == AssemblyStatus::kIncomplete || s == AssemblyStatus::kComplete;
    if (accepted) {
      if (was_complete || assembler.next_segment() != before + 1) std::abort();
      if (response.rule != assembler.rule() || response.segment != before) std::abort();
      if ((s == AssemblyStatus::kComplete) != assembler.complete()) std::abort();
      if (s == AssemblyStatus::kComplete) check_record(assembler.bytes());
    } else if (assembler.next_segment() != before) {
      std::abort();  // an ignored frame changes nothing
    }
  }
  // The record bytes themselves, whatever the assembler made of the frames: straight from the input too.
  RuleBytes raw{};
  std::memcpy(raw.data(), data + 2, size - 2 < raw.size() ? size - 2 : raw.size());
  check_record(raw);
  return 0;
}
