#pragma once
// MAVLink v1/v2 framing for the messages of messages.hpp: encode into a caller's buffer, a
// streaming Parser fed arbitrary byte chunks, and decode of a parsed frame into a message.
//
// Contract:
// - encode() never allocates and writes one whole frame: v1 (0xFE) carries the base fields
//   only; v2 (0xFD) carries the extensions too, with trailing zero bytes of the payload cut
//   (never the first byte), as MAVLink 2 asks. The CRC is X.25 (CRC-16/MCRF4XX) over the
//   frame after the magic byte, then the message's CRC_EXTRA. It returns 0 when `out` is
//   shorter than max_frame_size<M>() or the version is not V1/V2. Nothing here signs frames.
// - Parser::feed() takes any bytes in any chunking and calls back once for each well-formed
//   frame of a known message (any of minimal.xml and common.xml, find_known_message(); those
//   of messages.hpp decode with decode() or dispatch()) whose CRC matches. It never throws, never
//   reads outside what it was given, keeps at most one frame of bytes between calls and counts
//   everything it drops (ParserCounters), globally and per peer (system id, component id). It
//   resynchronises after garbage or a bad CRC by searching again from the byte after the rejected
//   magic. Frames it cannot use are skipped whole and counted: v2 frames with incompatibility flags
//   other than signing; signed frames (flag 0x01, 13 signature bytes), since signing is not
//   supported yet; v1 frames shorter than the message's base fields or longer than all of
//   its fields. A frame of an id it does not know cannot be checked: it is counted as
//   unknown_id (when its header looks like one) and searched through like garbage, so that a
//   false start never swallows a good frame behind it. A false start of a known id holds the
//   bytes behind it until its claimed length has arrived (at most kMaxFrameSize), as in any
//   MAVLink parser: on a link that carries garbage, frames may arrive that much late.
// - decode() zero-extends a short (truncated) v2 payload, ignores bytes past the fields it
//   knows (a newer peer's extensions) and gives the raw values: floats may be NaN or infinite
//   on a hostile link, the caller checks what it uses.

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "aerie/mavlink/messages.hpp"

namespace aerie::mavlink {

static_assert(std::endian::native == std::endian::little,
              "the codec copies fields as they lie in memory: MAVLink is little-endian");

enum class Version : std::uint8_t { V1 = 1, V2 = 2 };

inline constexpr std::uint8_t kMagicV1 = 0xFE;
inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::size_t kHeaderSizeV1 = 6;
inline constexpr std::size_t kHeaderSizeV2 = 10;
inline constexpr std::size_t kChecksumSize = 2;
inline constexpr std::size_t kSignatureSize = 13;
inline constexpr std::uint8_t kIncompatSigned = 0x01;
inline constexpr std::size_t kMaxPayloadSize = 255;
inline constexpr std::size_t kMaxFrameSize =
    kHeaderSizeV2 + kMaxPayloadSize + kChecksumSize + kSignatureSize;  // 280

// ---------------------------------------------------------------------------------------------
// X.25 CRC (CRC-16/MCRF4XX: reflected polynomial 0x8408, initial 0xFFFF, no final xor).

namespace detail {
struct CrcTable {
  std::uint16_t entry[256];
};
constexpr CrcTable make_crc_table() {
  CrcTable table{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned crc = i;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1U) != 0 ? (crc >> 1) ^ 0x8408U : crc >> 1;
    table.entry[i] = static_cast<std::uint16_t>(crc);
  }
  return table;
}
inline constexpr CrcTable kCrcTable = make_crc_table();
}  // namespace detail

inline constexpr std::uint16_t kCrcInit = 0xFFFF;

constexpr std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc) {
  return static_cast<std::uint16_t>((crc >> 8) ^ detail::kCrcTable.entry[(crc ^ byte) & 0xFFU]);
}
constexpr std::uint16_t crc_accumulate(std::span<const std::uint8_t> bytes,
                                       std::uint16_t crc = kCrcInit) {
  for (const std::uint8_t byte : bytes) crc = crc_accumulate(byte, crc);
  return crc;
}

// ---------------------------------------------------------------------------------------------
// What the codec knows of each message of messages.hpp.

struct MessageInfo {
  std::uint32_t id = 0;
  std::string_view name;
  std::uint8_t crc_extra = 0;
  std::uint8_t base_length = 0;  // payload bytes without extensions (a v1 frame's length)
  std::uint8_t length = 0;       // payload bytes with extensions
};

// Every message of AllMessages (those with a struct), in id order.
std::span<const MessageInfo> all_messages();
// The message of AllMessages with this id, or nullptr.
const MessageInfo* find_message(std::uint32_t id);
// Every message of minimal.xml and common.xml, in id order: the parser checks frames of any of
// them (known_messages.cpp).
std::span<const MessageInfo> known_messages();
// The message of minimal.xml / common.xml with this id, or nullptr.
const MessageInfo* find_known_message(std::uint32_t id);

// Payload bytes of all of M's fields, by walking them (checks M::kLength in a test).
template <class M>
constexpr std::size_t fields_length() {
  std::size_t length = 0;
  M message{};
  M::fields(message, [&length](std::string_view, const auto& field) { length += sizeof(field); });
  return length;
}

template <class M>
constexpr std::size_t max_frame_size() {
  return kHeaderSizeV2 + M::kLength + kChecksumSize;
}

// ---------------------------------------------------------------------------------------------
// Encoding.

struct FrameHeader {
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
};

namespace detail {
template <class M>
void put_payload(const M& message, std::uint8_t* out) {
  M::fields(message, [&out](std::string_view, const auto& field) {
    std::memcpy(out, &field, sizeof(field));
    out += sizeof(field);
  });
}
inline std::size_t finish_frame(std::uint8_t* frame, std::size_t header_size,
                                std::size_t payload_length, std::uint8_t crc_extra) {
  std::uint16_t crc =
      crc_accumulate(std::span<const std::uint8_t>(frame + 1, header_size - 1 + payload_length));
  crc = crc_accumulate(crc_extra, crc);
  std::uint8_t* checksum = frame + header_size + payload_length;
  checksum[0] = static_cast<std::uint8_t>(crc & 0xFFU);
  checksum[1] = static_cast<std::uint8_t>(crc >> 8);
  return header_size + payload_length + kChecksumSize;
}
}  // namespace detail

// Writes one frame of `message` into `out`; returns its size, or 0 (see the contract above).
template <class M>
std::size_t encode(const M& message, Version version, const FrameHeader& header,
                   std::span<std::uint8_t> out) {
  static_assert(M::kLength <= kMaxPayloadSize && M::kBaseLength <= M::kLength);
  if (out.size() < max_frame_size<M>()) return 0;
  std::uint8_t* frame = out.data();
  if (version == Version::V2) {
    std::uint8_t* payload = frame + kHeaderSizeV2;
    detail::put_payload(message, payload);
    std::size_t length = M::kLength;
    while (length > 1 && payload[length - 1] == 0) --length;
    frame[0] = kMagicV2;
    frame[1] = static_cast<std::uint8_t>(length);
    frame[2] = 0;  // incompatibility flags: not signed
    frame[3] = 0;  // compatibility flags
    frame[4] = header.sequence;
    frame[5] = header.system_id;
    frame[6] = header.component_id;
    frame[7] = static_cast<std::uint8_t>(M::kId & 0xFFU);
    frame[8] = static_cast<std::uint8_t>((M::kId >> 8) & 0xFFU);
    frame[9] = static_cast<std::uint8_t>((M::kId >> 16) & 0xFFU);
    return detail::finish_frame(frame, kHeaderSizeV2, length, M::kCrcExtra);
  }
  if (version == Version::V1) {
    static_assert(M::kId < 256, "MAVLink 1 carries message ids below 256 only");
    // The extensions land where the checksum goes and are overwritten: out is large enough.
    detail::put_payload(message, frame + kHeaderSizeV1);
    frame[0] = kMagicV1;
    frame[1] = static_cast<std::uint8_t>(M::kBaseLength);
    frame[2] = header.sequence;
    frame[3] = header.system_id;
    frame[4] = header.component_id;
    frame[5] = static_cast<std::uint8_t>(M::kId);
    return detail::finish_frame(frame, kHeaderSizeV1, M::kBaseLength, M::kCrcExtra);
  }
  return 0;
}

// One sender (system id, component id) with its own sequence numbers and a frame buffer.
class Encoder {
 public:
  Encoder(std::uint8_t system_id, std::uint8_t component_id, Version version = Version::V2)
      : system_id_(system_id), component_id_(component_id), version_(version) {}

  // The frame of `message`, valid until the next call; each call takes the next sequence
  // number.
  template <class M>
  std::span<const std::uint8_t> encode(const M& message) {
    const std::size_t size = mavlink::encode(
        message, version_, FrameHeader{sequence_, system_id_, component_id_}, buffer_);
    ++sequence_;
    return {buffer_.data(), size};
  }

  std::uint8_t system_id() const { return system_id_; }
  std::uint8_t component_id() const { return component_id_; }
  Version version() const { return version_; }
  void set_version(Version version) { version_ = version; }
  std::uint8_t next_sequence() const { return sequence_; }

 private:
  std::array<std::uint8_t, kMaxFrameSize> buffer_{};
  std::uint8_t system_id_;
  std::uint8_t component_id_;
  Version version_;
  std::uint8_t sequence_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Parsing.

// A well-formed, CRC-checked frame of a known message (info from find_known_message()). payload is
// as received (a v2 payload may be truncated) and is valid only during the callback.
struct Frame {
  Version version = Version::V2;
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint32_t message_id = 0;
  const MessageInfo* info = nullptr;
  std::span<const std::uint8_t> payload;
};

// Fills `out` from `frame` when it is a frame of M; false (out untouched) otherwise.
template <class M>
bool decode(const Frame& frame, M& out) {
  if (frame.message_id != M::kId) return false;
  std::array<std::uint8_t, M::kLength> payload{};
  std::memcpy(payload.data(), frame.payload.data(), std::min(frame.payload.size(), M::kLength));
  const std::uint8_t* in = payload.data();
  M::fields(out, [&in](std::string_view, auto& field) {
    std::memcpy(&field, in, sizeof(field));
    in += sizeof(field);
  });
  return true;
}

namespace detail {
template <class F, class... M>
bool dispatch(const Frame& frame, F& on_message, MessageList<M...> /*unused*/) {
  return ([&] {
    if (frame.message_id != M::kId) return false;
    M message{};
    decode(frame, message);
    on_message(message);
    return true;
  }() || ...);
}
}  // namespace detail

// Decodes `frame` into its message type and calls on_message(const M&); false for an id that
// is not in AllMessages.
template <class F>
bool dispatch(const Frame& frame, F&& on_message) {
  return detail::dispatch(frame, on_message, AllMessages{});
}

struct ParserCounters {
  std::uint64_t bytes = 0;             // fed
  std::uint64_t frames = 0;            // delivered: known message, CRC good, usable
  std::uint64_t frames_undecoded = 0;  // of them, messages without a struct in messages.hpp
  std::uint64_t frames_v1 = 0;
  std::uint64_t bad_crc = 0;            // a known message's frame whose CRC did not match
  std::uint64_t unknown_id = 0;         // frame starts of ids not in known_messages(), dropped
  std::uint64_t bad_length = 0;         // v1 frames shorter than the base fields, or too long
  std::uint64_t unsupported_flags = 0;  // v2 frames with unknown incompatibility flags
  std::uint64_t signed_frames = 0;      // signed v2 frames: signing is not supported yet
  std::uint64_t dropped_bytes = 0;  // outside any good frame: garbage, bad or unknown frames' bytes
  std::uint64_t lost = 0;           // frames missing by sequence number, all peers
};

struct PeerStats {
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint64_t frames = 0;  // delivered from this peer
  std::uint64_t lost = 0;    // gaps in its sequence numbers
  std::uint8_t last_sequence = 0;
};

class Parser {
 public:
  Parser() = default;

  // Parses `bytes` after whatever earlier calls left; calls on_frame(const Frame&) for each
  // frame, in order. on_frame must not call feed() on this parser.
  template <class F>
  void feed(std::span<const std::uint8_t> bytes, F&& on_frame) {
    using Callable = std::remove_reference_t<F>;  // may be const
    feed_bytes(
        bytes, [](void* context, const Frame& frame) { (*static_cast<Callable*>(context))(frame); },
        const_cast<void*>(static_cast<const void*>(std::addressof(on_frame))));
  }

  const ParserCounters& counters() const { return counters_; }
  // The peer's statistics, or nullptr if no frame of it arrived.
  const PeerStats* peer(std::uint8_t system_id, std::uint8_t component_id) const;
  // Every peer seen, by (system id, component id).
  std::vector<PeerStats> peers() const;
  // Bytes kept from earlier calls (an incomplete frame).
  std::size_t pending_bytes() const { return size_; }

 private:
  using Callback = void (*)(void* context, const Frame& frame);
  void feed_bytes(std::span<const std::uint8_t> bytes, Callback callback, void* context);
  std::size_t parse(Callback callback, void* context);  // returns the bytes consumed
  void count_peer(const Frame& frame);

  // An incomplete frame (at most kMaxFrameSize + 1 bytes) plus room for new input.
  std::array<std::uint8_t, 4 * kMaxFrameSize> buffer_{};
  std::size_t size_ = 0;
  ParserCounters counters_;
  std::unordered_map<std::uint16_t, PeerStats> peers_;
};

}  // namespace aerie::mavlink
