#include "aerie/record/mcap.hpp"

#include <zstd.h>

#include <algorithm>
#include <array>
#include <cstring>

namespace aerie::record {

namespace {

constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// CRC-32 tables for "slicing by 8" (eight bytes a step): table 0 is the classic bytewise
// one; table k advances a byte's contribution through k more zero bytes.
using CrcTables = std::array<std::array<std::uint32_t, 256>, 8>;
constexpr CrcTables make_crc_tables() {
  CrcTables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1U) : c >> 1U;
    t[0][i] = c;
  }
  for (std::size_t k = 1; k < 8; ++k) {
    for (std::size_t i = 0; i < 256; ++i) t[k][i] = t[0][t[k - 1][i] & 0xFFU] ^ (t[k - 1][i] >> 8U);
  }
  return t;
}
constexpr CrcTables kCrc = make_crc_tables();

// Little-endian record fields (the spec's types).
class Out {
 public:
  explicit Out(std::vector<std::uint8_t>& b) : b_(b) {}
  void u8(std::uint8_t v) { b_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    b_.insert(b_.end(), s.begin(), s.end());
  }
  void bytes(std::span<const std::uint8_t> s) { b_.insert(b_.end(), s.begin(), s.end()); }
  void map(const std::map<std::string, std::string>& m) {
    std::uint32_t n = 0;
    for (const auto& [k, v] : m) n += static_cast<std::uint32_t>(8 + k.size() + v.size());
    u32(n);
    for (const auto& [k, v] : m) {
      str(k);
      str(v);
    }
  }
  // Starts a record; end_record() fills in its length.
  std::size_t begin_record(std::uint8_t opcode) {
    u8(opcode);
    const std::size_t at = b_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t at) {
    const std::uint64_t n = b_.size() - at - 8;
    for (int i = 0; i < 8; ++i) b_[at + i] = static_cast<std::uint8_t>(n >> (8 * i));
  }
  std::size_t size() const { return b_.size(); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& b_;
};

// Bounds-checked reading of a record's content.
class In {
 public:
  In(std::span<const std::uint8_t> b, const char* record) : b_(b), record_(record) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str() {
    const std::uint32_t n = u32();
    need(n);
    std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::span<const std::uint8_t> bytes(std::uint64_t n) {
    need(n);
    auto s = b_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::span<const std::uint8_t> rest() { return bytes(b_.size() - pos_); }
  std::map<std::string, std::string> map() {
    const std::uint32_t n = u32();
    need(n);
    In sub(b_.subspan(pos_, n), record_);
    pos_ += n;
    std::map<std::string, std::string> m;
    while (sub.pos_ < sub.b_.size()) {
      std::string k = sub.str();
      m[std::move(k)] = sub.str();
    }
    return m;
  }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::uint64_t n) const {
    if (n > b_.size() - pos_) {
      throw FormatError(std::string(record_) + " record: a field runs past its end (byte " +
                        std::to_string(pos_) + " of " + std::to_string(b_.size()) + ")");
    }
  }
  std::uint64_t le(int n) {
    need(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t{b_[pos_ + i]} << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  std::span<const std::uint8_t> b_;
  const char* record_;
  std::size_t pos_ = 0;
};

}  // namespace

std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  std::uint32_t c = ~crc;
  const std::uint8_t* p = bytes.data();
  std::size_t n = bytes.size();
  for (; n >= 8; n -= 8, p += 8) {
    const std::uint32_t lo = c ^ (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8U |
                                  std::uint32_t{p[2]} << 16U | std::uint32_t{p[3]} << 24U);
    c = kCrc[7][lo & 0xFFU] ^ kCrc[6][(lo >> 8U) & 0xFFU] ^ kCrc[5][(lo >> 16U) & 0xFFU] ^
        kCrc[4][lo >> 24U] ^ kCrc[3][p[4]] ^ kCrc[2][p[5]] ^ kCrc[1][p[6]] ^ kCrc[0][p[7]];
  }
  for (; n > 0; --n, ++p) c = kCrc[0][(c ^ *p) & 0xFFU] ^ (c >> 8U);
  return ~c;
}

// ---- writer -----------------------------------------------------------------------------------

struct McapWriter::Zstd {
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ~Zstd() { ZSTD_freeCCtx(cctx); }
  Zstd() = default;
  Zstd(const Zstd&) = delete;
  Zstd& operator=(const Zstd&) = delete;
};

struct McapWriter::Channel {
  std::uint32_t sequence = 0;
  std::uint64_t count = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> index;  // open chunk: time, offset
};

struct McapWriter::ChunkIndex {
  std::uint64_t start_ns = 0;
  std::uint64_t end_ns = 0;
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::map<std::uint16_t, std::uint64_t> index_offsets;
  std::uint64_t index_length = 0;
  std::uint64_t compressed = 0;
  std::uint64_t uncompressed = 0;
};

McapWriter::McapWriter(ByteSink& sink, Options options)
    : sink_(sink), options_(std::move(options)), zstd_(std::make_unique<Zstd>()) {
  if (zstd_->cctx == nullptr) throw std::runtime_error("zstd: cannot create a compression context");
  emit(std::span<const std::uint8_t>(kMagic));
  std::vector<std::uint8_t> r;
  Out o(r);
  const std::size_t at = o.begin_record(kHeader);
  o.str(options_.profile);
  o.str(options_.library);
  o.end_record(at);
  emit(r);
}

McapWriter::~McapWriter() = default;

void McapWriter::emit(std::span<const std::uint8_t> bytes, bool data_section) {
  if (data_section) data_crc_ = crc32_update(data_crc_, bytes);
  sink_.write(bytes);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  std::vector<std::uint8_t> r;
  Out o(r);
  const std::size_t at = o.begin_record(kSchema);
  o.u16(id);
  o.str(name);
  o.str(encoding);
  o.str(data);  // uint32 length and the bytes, as a string
  o.end_record(at);
  emit(r);
  schema_records_.push_back(std::move(r));
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size() + 1);
  std::vector<std::uint8_t> r;
  Out o(r);
  const std::size_t at = o.begin_record(kChannel);
  o.u16(id);
  o.u16(schema_id);
  o.str(topic);
  o.str(message_encoding);
  o.map(metadata);
  o.end_record(at);
  emit(r);
  channel_records_.push_back(std::move(r));
  channels_.emplace_back();
  return id;
}

void McapWriter::add_metadata(std::string_view name,
                              const std::map<std::string, std::string>& entries) {
  std::vector<std::uint8_t> r;
  Out o(r);
  const std::size_t at = o.begin_record(kMetadata);
  o.str(name);
  o.map(entries);
  o.end_record(at);
  metadata_index_.emplace_back(std::string(name), offset_);
  metadata_lengths_.push_back(r.size());
  emit(r);
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                               std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  if (finished_) throw std::logic_error("McapWriter::write_message after finish");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::logic_error("McapWriter::write_message: unknown channel " +
                           std::to_string(channel_id));
  }
  Channel& c = channels_[channel_id - 1];
  if (chunk_.empty()) {
    chunk_start_ns_ = log_time_ns;
    chunk_end_ns_ = log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  if (message_count_ == 0) {
    message_start_ns_ = log_time_ns;
    message_end_ns_ = log_time_ns;
  }
  message_start_ns_ = std::min(message_start_ns_, log_time_ns);
  message_end_ns_ = std::max(message_end_ns_, log_time_ns);
  c.index.emplace_back(log_time_ns, chunk_.size());
  Out o(chunk_);
  const std::size_t at = o.begin_record(kMessage);
  o.u16(channel_id);
  o.u32(c.sequence++);
  o.u64(log_time_ns);
  o.u64(publish_time_ns);
  o.bytes(data);
  o.end_record(at);
  ++c.count;
  ++message_count_;
}

std::uint32_t McapWriter::chunks() const {
  return static_cast<std::uint32_t>(chunk_indexes_.size());
}

bool McapWriter::chunk_empty() const {
  return chunk_.empty();
}
std::uint64_t McapWriter::chunk_start_ns() const {
  return chunk_start_ns_;
}
std::size_t McapWriter::chunk_bytes() const {
  return chunk_.size();
}

void McapWriter::end_chunk() {
  if (chunk_.empty()) return;
  const std::uint32_t crc = crc32_update(0, chunk_);
  scratch_.resize(ZSTD_compressBound(chunk_.size()));
  const std::size_t z = ZSTD_compressCCtx(zstd_->cctx, scratch_.data(), scratch_.size(),
                                          chunk_.data(), chunk_.size(), options_.zstd_level);
  if (ZSTD_isError(z) != 0U) {
    throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(z));
  }
  ChunkIndex ci;
  ci.start_ns = chunk_start_ns_;
  ci.end_ns = chunk_end_ns_;
  ci.offset = offset_;
  ci.compressed = z;
  ci.uncompressed = chunk_.size();
  std::vector<std::uint8_t> r;
  r.reserve(z + 64);
  Out o(r);
  const std::size_t at = o.begin_record(kChunk);
  o.u64(chunk_start_ns_);
  o.u64(chunk_end_ns_);
  o.u64(chunk_.size());
  o.u32(crc);
  o.str("zstd");
  o.u64(z);
  o.bytes(std::span<const std::uint8_t>(scratch_.data(), z));
  o.end_record(at);
  ci.length = r.size();
  emit(r);

  const std::uint64_t index_start = offset_;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    Channel& c = channels_[i];
    if (c.index.empty()) continue;
    const auto id = static_cast<std::uint16_t>(i + 1);
    ci.index_offsets[id] = offset_;
    r.clear();
    Out m(r);
    const std::size_t mat = m.begin_record(kMessageIndex);
    m.u16(id);
    m.u32(static_cast<std::uint32_t>(c.index.size() * 16));
    for (const auto& [t, off] : c.index) {
      m.u64(t);
      m.u64(off);
    }
    m.end_record(mat);
    emit(r);
    c.index.clear();
  }
  ci.index_length = offset_ - index_start;
  chunk_indexes_.push_back(std::move(ci));
  chunk_.clear();
  sink_.chunk_done();
}

void McapWriter::finish() {
  if (finished_) return;
  end_chunk();
  finished_ = true;
  std::vector<std::uint8_t> r;
  {
    Out o(r);
    const std::size_t at = o.begin_record(kDataEnd);
    o.u32(data_crc_);
    o.end_record(at);
    emit(r, false);
  }
  // The summary: its CRC runs from here through the Footer's offsets.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  auto put = [&](const std::vector<std::uint8_t>& rec) {
    summary_crc = crc32_update(summary_crc, rec);
    emit(rec, false);
  };
  auto group = [&](std::uint8_t opcode, const std::vector<std::vector<std::uint8_t>>& recs) {
    if (recs.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& rec : recs) put(rec);
    groups.push_back({opcode, start, offset_ - start});
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);

  std::vector<std::vector<std::uint8_t>> stats(1);
  {
    Out o(stats[0]);
    const std::size_t at = o.begin_record(kStatistics);
    o.u64(message_count_);
    o.u16(static_cast<std::uint16_t>(schema_records_.size()));
    o.u32(static_cast<std::uint32_t>(channel_records_.size()));
    o.u32(0);  // attachments
    o.u32(static_cast<std::uint32_t>(metadata_index_.size()));
    o.u32(static_cast<std::uint32_t>(chunk_indexes_.size()));
    o.u64(message_start_ns_);
    o.u64(message_end_ns_);
    std::uint32_t n = 0;
    for (const Channel& c : channels_) n += c.count > 0 ? 10 : 0;
    o.u32(n);
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      if (channels_[i].count == 0) continue;
      o.u16(static_cast<std::uint16_t>(i + 1));
      o.u64(channels_[i].count);
    }
    o.end_record(at);
  }
  group(kStatistics, stats);

  std::vector<std::vector<std::uint8_t>> indexes;
  indexes.reserve(chunk_indexes_.size());
  for (const ChunkIndex& ci : chunk_indexes_) {
    auto& rec = indexes.emplace_back();
    Out o(rec);
    const std::size_t at = o.begin_record(kChunkIndex);
    o.u64(ci.start_ns);
    o.u64(ci.end_ns);
    o.u64(ci.offset);
    o.u64(ci.length);
    o.u32(static_cast<std::uint32_t>(ci.index_offsets.size() * 10));
    for (const auto& [id, off] : ci.index_offsets) {
      o.u16(id);
      o.u64(off);
    }
    o.u64(ci.index_length);
    o.str("zstd");
    o.u64(ci.compressed);
    o.u64(ci.uncompressed);
    o.end_record(at);
  }
  group(kChunkIndex, indexes);

  std::vector<std::vector<std::uint8_t>> meta;
  for (std::size_t i = 0; i < metadata_index_.size(); ++i) {
    auto& rec = meta.emplace_back();
    Out o(rec);
    const std::size_t at = o.begin_record(kMetadataIndex);
    o.u64(metadata_index_[i].second);
    o.u64(metadata_lengths_[i]);
    o.str(metadata_index_[i].first);
    o.end_record(at);
  }
  group(kMetadataIndex, meta);

  const std::uint64_t summary_offset_start = offset_;
  for (const Group& g : groups) {
    r.clear();
    Out o(r);
    const std::size_t at = o.begin_record(kSummaryOffset);
    o.u8(g.opcode);
    o.u64(g.start);
    o.u64(g.length);
    o.end_record(at);
    put(r);
  }
  r.clear();
  Out o(r);
  o.u8(kFooter);
  o.u64(8 + 8 + 4);  // the length first: the CRC covers it
  o.u64(summary_start);
  o.u64(summary_offset_start);
  summary_crc = crc32_update(summary_crc, r);  // opcode, length and the two offsets
  o.u32(summary_crc);
  emit(r, false);
  emit(std::span<const std::uint8_t>(kMagic), false);
  sink_.chunk_done();
}

// ---- reader -----------------------------------------------------------------------------------

// Our chunks hold about a second (76 MB at 10,000 UAVs); a larger claim is corruption.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 30U;

struct ZstdDctx {
  ZSTD_DCtx* ctx = ZSTD_createDCtx();
  ~ZstdDctx() { ZSTD_freeDCtx(ctx); }
  ZstdDctx() = default;
  ZstdDctx(const ZstdDctx&) = delete;
  ZstdDctx& operator=(const ZstdDctx&) = delete;
};

McapReader::McapReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
McapReader::~McapReader() = default;

void McapReader::fail(std::uint64_t at, const std::string& why) const {
  throw FormatError(name_ + ": byte " + std::to_string(at) + ": " + why);
}

std::uint16_t McapReader::channel_id(std::string_view topic) const {
  for (const auto& [id, c] : channels_) {
    if (c.topic == topic) return id;
  }
  return 0;
}

// One record of the file: false at a clean or a cut end (truncated_ says which).
bool McapReader::read_record(std::uint8_t& opcode, std::vector<std::uint8_t>& content,
                             std::uint64_t& at) {
  at = offset_;
  std::array<std::uint8_t, 9> head{};
  in_.read(reinterpret_cast<char*>(head.data()), head.size());
  const auto got = static_cast<std::size_t>(in_.gcount());
  offset_ += got;
  if (got < head.size()) {
    truncated_ = true;  // the file ends without a footer
    return false;
  }
  opcode = head[0];
  std::uint64_t n = 0;
  for (int i = 0; i < 8; ++i) n |= std::uint64_t{head[1 + i]} << (8 * i);
  // Grow in steps so a corrupt length cannot ask for terabytes before the file runs out.
  content.clear();
  constexpr std::uint64_t kStep = 1U << 24U;
  while (content.size() < n) {
    const std::size_t before = content.size();
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(n - before, kStep));
    content.resize(before + want);
    in_.read(reinterpret_cast<char*>(content.data() + before), static_cast<std::streamsize>(want));
    const auto r = static_cast<std::size_t>(in_.gcount());
    offset_ += r;
    if (r < want) {
      content.resize(before + r);
      truncated_ = true;  // the record is cut off
      return false;
    }
  }
  return true;
}

bool McapReader::next(McapMessage& out) {
  pending_ = &out;
  got_message_ = false;
  if (!started_) {
    std::array<std::uint8_t, 8> magic{};
    in_.read(reinterpret_cast<char*>(magic.data()), magic.size());
    offset_ = static_cast<std::uint64_t>(in_.gcount());
    if (offset_ < magic.size() || magic != kMagic) fail(0, "not an MCAP file (bad magic)");
    started_ = true;
  }
  for (;;) {
    // Messages of the chunk being read first.
    while (chunk_pos_ < chunk_.size()) {
      const std::size_t at = chunk_pos_;
      if (chunk_.size() - at < 9) fail(chunk_at_, "a record inside a chunk is cut off");
      std::uint64_t n = 0;
      for (int i = 0; i < 8; ++i) n |= std::uint64_t{chunk_[at + 1 + i]} << (8 * i);
      if (n > chunk_.size() - at - 9) fail(chunk_at_, "a record inside a chunk runs past it");
      const std::uint8_t op = chunk_[at];
      chunk_pos_ = at + 9 + static_cast<std::size_t>(n);
      handle(op, std::span<const std::uint8_t>(chunk_.data() + at + 9, n), chunk_at_, true);
      if (got_message_) return true;
    }
    chunk_.clear();
    chunk_pos_ = 0;
    if (done_) return false;
    std::uint8_t op = 0;
    std::uint64_t at = 0;
    if (!read_record(op, record_, at)) {
      done_ = true;
      return false;
    }
    handle(op, record_, at, false);
    if (got_message_) return true;
  }
}

void McapReader::handle(std::uint8_t opcode, std::span<const std::uint8_t> content,
                        std::uint64_t at, bool in_chunk) {
  try {
    switch (opcode) {
      case kSchema: {
        In r(content, "Schema");
        McapSchema s;
        s.id = r.u16();
        s.name = r.str();
        s.encoding = r.str();
        const std::uint32_t n = r.u32();
        const auto d = r.bytes(n);
        s.data.assign(d.begin(), d.end());
        schemas_[s.id] = std::move(s);
        break;
      }
      case kChannel: {
        In r(content, "Channel");
        McapChannel c;
        c.id = r.u16();
        c.schema_id = r.u16();
        c.topic = r.str();
        c.message_encoding = r.str();
        c.metadata = r.map();
        channels_[c.id] = std::move(c);
        break;
      }
      case kMessage: {
        In r(content, "Message");
        McapMessage& m = *pending_;
        m.channel_id = r.u16();
        m.sequence = r.u32();
        m.log_time_ns = r.u64();
        m.publish_time_ns = r.u64();
        const auto d = r.rest();
        m.data.assign(d.begin(), d.end());
        if (channels_.find(m.channel_id) == channels_.end()) {
          fail(at, "message on channel " + std::to_string(m.channel_id) +
                       ", which no Channel record defined before it");
        }
        got_message_ = true;
        break;
      }
      case kChunk:
        if (in_chunk) fail(at, "a chunk inside a chunk");
        open_chunk(content, at);
        break;
      case kMetadata: {
        In r(content, "Metadata");
        std::string name = r.str();
        metadata_[std::move(name)] = r.map();
        break;
      }
      case kDataEnd:
        done_ = true;  // the summary that follows repeats what was read
        break;
      case kFooter:
        done_ = true;
        break;
      default:
        break;  // MessageIndex, attachments, records of later versions: not needed here
    }
  } catch (const FormatError& e) {
    if (std::string_view(e.what()).starts_with(name_ + ":")) throw;
    fail(at, e.what());
  }
}

void McapReader::open_chunk(std::span<const std::uint8_t> content, std::uint64_t at) {
  In r(content, "Chunk");
  r.u64();  // start time
  r.u64();  // end time
  const std::uint64_t size = r.u64();
  const std::uint32_t crc = r.u32();
  const std::string compression = r.str();
  const std::uint64_t n = r.u64();
  const auto records = r.bytes(n);
  if (compression.empty()) {
    chunk_.assign(records.begin(), records.end());
  } else if (compression == "zstd") {
    // The uncompressed size is bounded by what zstd says the frame holds.
    const unsigned long long frame = ZSTD_getFrameContentSize(records.data(), records.size());
    if (frame == ZSTD_CONTENTSIZE_ERROR) fail(at, "chunk: not a zstd frame");
    if (frame != ZSTD_CONTENTSIZE_UNKNOWN && frame != size) {
      fail(at, "chunk: uncompressed size " + std::to_string(size) + " but the zstd frame holds " +
                   std::to_string(frame));
    }
    if (size > kMaxChunkBytes) {
      fail(at, "chunk: uncompressed size " + std::to_string(size) + " is over the 1 GiB limit");
    }
    chunk_.resize(static_cast<std::size_t>(size));
    static thread_local ZstdDctx dctx;
    const std::size_t got =
        ZSTD_decompressDCtx(dctx.ctx, chunk_.data(), chunk_.size(), records.data(), records.size());
    if (ZSTD_isError(got) != 0U) fail(at, std::string("chunk: zstd: ") + ZSTD_getErrorName(got));
    if (got != size) fail(at, "chunk: decompressed to fewer bytes than its uncompressed size");
  } else {
    fail(at, "chunk compression '" + compression + "' is not supported (zstd or none)");
  }
  if (chunk_.size() != size) fail(at, "chunk: records length differs from its uncompressed size");
  if (crc != 0 && crc32_update(0, chunk_) != crc) fail(at, "chunk: CRC mismatch");
  chunk_pos_ = 0;
  chunk_at_ = at;
  ++chunks_;
}

}  // namespace aerie::record
