#pragma once
// MCAP (https://mcap.dev/spec), our own writer and reader: the chunked, indexed container of
// the recordings (docs/views.md, "Recording format").
//
// The writer lays a file out as
//   magic Header [Schema Channel]* (Chunk MessageIndex*)* DataEnd
//   Schema* Channel* Statistics ChunkIndex*          (summary section)
//   SummaryOffset*                                   (summary offset section)
//   Footer magic
// Schemas and channels are written outside the chunks as soon as they are added, so every
// chunk that follows can be decoded from a file that ends anywhere after it. Chunks are
// zstd-compressed; the chunk, data-section and summary CRCs are all written (CRC-32, the
// polynomial of zlib and of the spec). Not thread-safe: one thread writes.
//
// The reader goes through a file record by record (it never needs the summary), so it reads
// every complete chunk of a file cut short by a crash and says that it was truncated; broken
// records (a length past the end, a bad CRC, a chunk that does not decompress) are refused
// with FormatError naming the byte offset.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <map>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/record/frame_message.hpp"

namespace aerie::record {

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32): crc32_update(0, bytes) of a whole buffer,
// or chained over pieces.
std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> bytes);

// Where the writer's bytes go (a file, memory in tests).
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  // A chunk ended: make what was written survive the process (see docs/views.md).
  virtual void chunk_done() {}
};

class McapWriter final {
 public:
  struct Options {
    int zstd_level = 3;
    std::string profile;  // the Header's profile ("" : none of the well-known ones)
    std::string library = "aerie";
  };
  // Writes the magic and the Header.
  McapWriter(ByteSink& sink, Options options);
  McapWriter(ByteSink& sink) : McapWriter(sink, Options{}) {}  // NOLINT: a default
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;
  ~McapWriter();

  // Ids from 1, in order of addition.
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                            std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // A Metadata record (name and key/value pairs), indexed in the summary.
  void add_metadata(std::string_view name, const std::map<std::string, std::string>& entries);

  // Appends a message to the open chunk (the sequence number counts per channel).
  void write_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                     std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
  // The open chunk: empty, or the log time of its first message and its size so far.
  bool chunk_empty() const;
  std::uint64_t chunk_start_ns() const;
  std::size_t chunk_bytes() const;
  // Compresses and writes the open chunk and its message indexes (nothing if empty).
  void end_chunk();
  // Ends the chunk, writes DataEnd, the summary, the summary offsets, the Footer and the
  // magic. Nothing may be written after it.
  void finish();

  std::uint64_t messages() const { return message_count_; }
  std::uint32_t chunks() const;
  std::uint64_t bytes_written() const { return offset_; }

 private:
  struct ChunkIndex;
  struct Channel;
  void emit(std::span<const std::uint8_t> bytes, bool data_section = true);
  void emit(const std::vector<std::uint8_t>& record, bool data_section = true) {
    emit(std::span<const std::uint8_t>(record), data_section);
  }

  ByteSink& sink_;
  Options options_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  bool finished_ = false;
  std::vector<std::vector<std::uint8_t>> schema_records_;
  std::vector<std::vector<std::uint8_t>> channel_records_;
  std::vector<Channel> channels_;
  std::vector<std::pair<std::string, std::uint64_t>> metadata_index_;  // name, offset
  std::vector<std::uint64_t> metadata_lengths_;
  // The open chunk.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_ns_ = 0;
  std::uint64_t chunk_end_ns_ = 0;
  std::vector<ChunkIndex> chunk_indexes_;
  std::uint64_t message_count_ = 0;
  std::uint64_t message_start_ns_ = 0;
  std::uint64_t message_end_ns_ = 0;
  struct Zstd;
  std::unique_ptr<Zstd> zstd_;
  std::vector<std::uint8_t> scratch_;
};

// ---- reading ----------------------------------------------------------------------------------

struct McapSchema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::vector<std::uint8_t> data;
};
struct McapChannel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};
struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

// Reads a file front to back, one message at a time, in file order.
class McapReader final {
 public:
  // `in` outlives the reader. `name` is how errors name the file.
  McapReader(std::istream& in, std::string name);
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;
  ~McapReader();

  // The next message (schemas and channels seen on the way are collected); false at the
  // end of the data, whether the file is complete or cut short.
  bool next(McapMessage& out);

  const std::map<std::uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, McapChannel>& channels() const { return channels_; }
  // The channel of this topic, or 0.
  std::uint16_t channel_id(std::string_view topic) const;
  const std::map<std::string, std::map<std::string, std::string>>& metadata() const {
    return metadata_;
  }
  // After next() returned false: the file ended inside the data section (no DataEnd, or a
  // record cut off); every complete chunk before the cut was read.
  bool truncated() const { return truncated_; }
  // Chunks read so far.
  std::uint64_t chunks() const { return chunks_; }

 private:
  bool read_record(std::uint8_t& opcode, std::vector<std::uint8_t>& content, std::uint64_t& at);
  void handle(std::uint8_t opcode, std::span<const std::uint8_t> content, std::uint64_t at,
              bool in_chunk);
  void open_chunk(std::span<const std::uint8_t> content, std::uint64_t at);
  [[noreturn]] void fail(std::uint64_t at, const std::string& why) const;

  std::istream& in_;
  std::string name_;
  std::uint64_t offset_ = 0;
  bool started_ = false;
  bool done_ = false;
  bool truncated_ = false;
  std::uint64_t chunks_ = 0;
  std::map<std::uint16_t, McapSchema> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::map<std::string, std::map<std::string, std::string>> metadata_;
  std::vector<std::uint8_t> record_;
  // The chunk being read: its decompressed records and the read position.
  std::vector<std::uint8_t> chunk_;
  std::size_t chunk_pos_ = 0;
  std::uint64_t chunk_at_ = 0;
  McapMessage* pending_ = nullptr;
  bool got_message_ = false;
};

}  // namespace aerie::record
