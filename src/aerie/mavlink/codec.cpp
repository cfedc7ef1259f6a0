#include "aerie/mavlink/codec.hpp"

#include <algorithm>
#include <array>

namespace aerie::mavlink {
namespace {

template <class M>
constexpr MessageInfo info_of() {
  static_assert(fields_length<M>() == M::kLength, "kLength must be the sum of the fields");
  return MessageInfo{M::kId, M::kName, M::kCrcExtra, static_cast<std::uint8_t>(M::kBaseLength),
                     static_cast<std::uint8_t>(M::kLength)};
}

template <class... M>
constexpr auto make_table(MessageList<M...> /*unused*/) {
  return std::array<MessageInfo, sizeof...(M)>{info_of<M>()...};
}

constexpr auto kMessages = make_table(AllMessages{});

// Every id of AllMessages is below 256: one lookup, index + 1 (0 = unknown).
constexpr auto make_index() {
  std::array<std::uint8_t, 256> index{};
  for (std::size_t i = 0; i < kMessages.size(); ++i) {
    index[kMessages[i].id] = static_cast<std::uint8_t>(i + 1);
  }
  return index;
}
constexpr auto kIndex = make_index();

static_assert(std::is_sorted(kMessages.begin(), kMessages.end(),
                             [](const MessageInfo& a, const MessageInfo& b) {
                               return a.id < b.id;
                             }),
              "AllMessages is kept in id order");

bool is_magic(std::uint8_t byte) {
  return byte == kMagicV1 || byte == kMagicV2;
}

}  // namespace

std::span<const MessageInfo> all_messages() {
  return kMessages;
}

const MessageInfo* find_message(std::uint32_t id) {
  if (id >= kIndex.size() || kIndex[id] == 0) return nullptr;
  return &kMessages[kIndex[id] - 1];
}

const PeerStats* Parser::peer(std::uint8_t system_id, std::uint8_t component_id) const {
  const auto it = peers_.find(static_cast<std::uint16_t>((system_id << 8) | component_id));
  return it == peers_.end() ? nullptr : &it->second;
}

std::vector<PeerStats> Parser::peers() const {
  std::vector<PeerStats> out;
  out.reserve(peers_.size());
  for (const auto& [key, stats] : peers_) out.push_back(stats);
  std::sort(out.begin(), out.end(), [](const PeerStats& a, const PeerStats& b) {
    return a.system_id != b.system_id ? a.system_id < b.system_id : a.component_id < b.component_id;
  });
  return out;
}

void Parser::count_peer(const Frame& frame) {
  const auto key = static_cast<std::uint16_t>((frame.system_id << 8) | frame.component_id);
  auto [it, inserted] = peers_.try_emplace(key);
  PeerStats& stats = it->second;
  if (inserted) {
    stats.system_id = frame.system_id;
    stats.component_id = frame.component_id;
  } else {
    const auto gap = static_cast<std::uint8_t>(frame.sequence - stats.last_sequence - 1);
    stats.lost += gap;
    counters_.lost += gap;
  }
  stats.last_sequence = frame.sequence;
  ++stats.frames;
}

void Parser::feed_bytes(std::span<const std::uint8_t> bytes, Callback callback, void* context) {
  counters_.bytes += bytes.size();
  while (!bytes.empty()) {
    const std::size_t take = std::min(bytes.size(), buffer_.size() - size_);
    std::memcpy(buffer_.data() + size_, bytes.data(), take);
    size_ += take;
    bytes = bytes.subspan(take);
    const std::size_t consumed = parse(callback, context);
    std::memmove(buffer_.data(), buffer_.data() + consumed, size_ - consumed);
    size_ -= consumed;
  }
}

std::size_t Parser::parse(Callback callback, void* context) {
  const std::uint8_t* data = buffer_.data();
  std::size_t pos = 0;
  const auto skip_garbage = [&](std::size_t count) {
    counters_.dropped_bytes += count;
    pos += count;
  };
  while (pos < size_) {
    if (!is_magic(data[pos])) {
      skip_garbage(1);
      continue;
    }
    const std::uint8_t* start = data + pos;
    const std::size_t available = size_ - pos;
    const bool v2 = start[0] == kMagicV2;
    const std::size_t header_size = v2 ? kHeaderSizeV2 : kHeaderSizeV1;
    if (available < header_size) break;
    const std::size_t length = start[1];
    Frame frame;
    if (v2) {
      frame.version = Version::V2;
      frame.incompat_flags = start[2];
      frame.compat_flags = start[3];
      frame.sequence = start[4];
      frame.system_id = start[5];
      frame.component_id = start[6];
      frame.message_id = static_cast<std::uint32_t>(start[7]) |
                         (static_cast<std::uint32_t>(start[8]) << 8) |
                         (static_cast<std::uint32_t>(start[9]) << 16);
    } else {
      frame.version = Version::V1;
      frame.sequence = start[2];
      frame.system_id = start[3];
      frame.component_id = start[4];
      frame.message_id = start[5];
    }
    const bool is_signed = v2 && (frame.incompat_flags & kIncompatSigned) != 0;
    const std::size_t frame_size =
        header_size + length + kChecksumSize + (is_signed ? kSignatureSize : 0);
    frame.info = find_known_message(frame.message_id);
    if (frame.info == nullptr) {
      // No CRC_EXTRA to check it by, so it is never skipped whole: that could swallow a good
      // frame behind a false start. Counted when it looks like a frame (no dialect has ids
      // past 16 bits), then searched through like garbage.
      if (!v2 || (frame.message_id <= 0xFFFFU && (frame.incompat_flags & ~kIncompatSigned) == 0)) {
        ++counters_.unknown_id;
      }
      skip_garbage(1);
      continue;
    }
    if (available < frame_size) break;
    std::uint16_t crc =
        crc_accumulate(std::span<const std::uint8_t>(start + 1, header_size - 1 + length));
    crc = crc_accumulate(frame.info->crc_extra, crc);
    const std::uint8_t* checksum = start + header_size + length;
    if (checksum[0] != (crc & 0xFFU) || checksum[1] != (crc >> 8)) {
      ++counters_.bad_crc;
      skip_garbage(1);
      continue;
    }
    pos += frame_size;
    if ((frame.incompat_flags & ~kIncompatSigned) != 0) {
      ++counters_.unsupported_flags;
      continue;
    }
    if (is_signed) {
      ++counters_.signed_frames;
      continue;
    }
    // v1 frames carry no extensions by the spec; some senders add them anyway (as MAVLink's C
    // library accepts, so do we). Shorter than the base fields is broken.
    if (!v2 && (length < frame.info->base_length || length > frame.info->length)) {
      ++counters_.bad_length;
      continue;
    }
    frame.payload = std::span<const std::uint8_t>(start + header_size, length);
    ++counters_.frames;
    if (!v2) ++counters_.frames_v1;
    if (find_message(frame.message_id) == nullptr) ++counters_.frames_undecoded;
    count_peer(frame);
    callback(context, frame);
  }
  return pos;
}

}  // namespace aerie::mavlink
