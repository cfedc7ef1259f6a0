// libFuzzer target for the MAVLink parser: any bytes, in chunks of any size (the first byte
// picks them), never crash, never read outside the input, never keep more than one frame and
// a byte between calls, and count every byte either in a delivered frame or as dropped. Each
// delivered frame of a message with a struct decodes, re-encodes (v2) and parses back to the
// same payload.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "aerie/mavlink/codec.hpp"

namespace {

using namespace aerie::mavlink;

// The payload as the decoder sees it: zero-extended or cut to the message's length.
template <class M>
std::array<std::uint8_t, M::kLength> padded(std::span<const std::uint8_t> payload) {
  std::array<std::uint8_t, M::kLength> out{};
  std::copy_n(payload.begin(), std::min(payload.size(), M::kLength), out.begin());
  return out;
}

void check_reencodes(const Frame& frame) {
  const bool known = dispatch(frame, [&frame](const auto& message) {
    using M = std::decay_t<decltype(message)>;
    std::array<std::uint8_t, max_frame_size<M>()> buffer{};
    const std::size_t size =
        encode(message, Version::V2, FrameHeader{frame.sequence, 1, 1}, buffer);
    if (size == 0) __builtin_trap();
    Parser again;
    int frames = 0;
    again.feed(std::span(buffer.data(), size), [&](const Frame& back) {
      ++frames;
      if (back.message_id != M::kId || padded<M>(back.payload) != padded<M>(frame.payload)) {
        __builtin_trap();
      }
    });
    if (frames != 1) __builtin_trap();
  });
  if (known != (find_message(frame.message_id) != nullptr)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  const std::span<const std::uint8_t> input(data + 1, size - 1);
  Parser parser;
  std::uint64_t framed = 0;
  for (std::size_t i = 0; i < input.size(); i += chunk) {
    parser.feed(input.subspan(i, std::min(chunk, input.size() - i)), [&](const Frame& frame) {
      if (frame.info == nullptr || frame.info->id != frame.message_id) __builtin_trap();
      const std::size_t header = frame.version == Version::V2 ? kHeaderSizeV2 : kHeaderSizeV1;
      framed += header + frame.payload.size() + kChecksumSize;
      check_reencodes(frame);
    });
    if (parser.pending_bytes() > kMaxFrameSize) __builtin_trap();
  }
  const ParserCounters& c = parser.counters();
  if (c.bytes != input.size()) __builtin_trap();
  // Skipped frames (flags, signed, bad length) are the only bytes neither framed nor dropped.
  if (c.unsupported_flags + c.signed_frames + c.bad_length == 0 &&
      framed + c.dropped_bytes + parser.pending_bytes() != input.size()) {
    __builtin_trap();
  }
  return 0;
}
