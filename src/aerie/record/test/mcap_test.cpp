// Our MCAP writer and reader: the CRC, a round trip over several chunks, the summary the
// indexed readers need, every cut of a file (a killed run), and corrupt input.
#include "aerie/record/mcap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace aerie::record {
namespace {

class MemorySink final : public ByteSink {
 public:
  void write(std::span<const std::uint8_t> b) override {
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  void chunk_done() override { chunk_ends.push_back(bytes.size()); }
  std::vector<std::uint8_t> bytes;
  std::vector<std::size_t> chunk_ends;  // file size after each chunk
};

std::uint64_t le(const std::vector<std::uint8_t>& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t{b.at(at + i)} << (8 * i);
  return v;
}

std::vector<std::uint8_t> payload(int k) {
  std::vector<std::uint8_t> p(40 + k % 7);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>(k * 31 + i);
  return p;
}

// Two channels, 300 messages, a chunk every 50 messages of channel 1.
MemorySink sample_file() {
  MemorySink sink;
  McapWriter w(sink);
  const auto s = w.add_schema("test/msg/A", "ros2msg", "uint8 x\n");
  const auto a = w.add_channel(s, "/a", "cdr", {{"k", "v"}});
  const auto b = w.add_channel(s, "/b", "cdr");
  w.add_metadata("run", {{"seed", "7"}});
  for (int k = 0; k < 300; ++k) {
    if (k > 0 && k % 50 == 0) w.end_chunk();
    w.write_message(k % 3 == 0 ? b : a, 1000U * k, 1000U * k + 1, payload(k));
  }
  w.finish();
  return sink;
}

std::vector<McapMessage> read_all(const std::vector<std::uint8_t>& file, bool* truncated) {
  std::istringstream in(std::string(file.begin(), file.end()));
  McapReader r(in, "test.mcap");
  std::vector<McapMessage> out;
  McapMessage m;
  while (r.next(m)) out.push_back(m);
  if (truncated != nullptr) *truncated = r.truncated();
  return out;
}

TEST(Mcap, Crc32IsTheStandardOne) {
  const std::string s = "123456789";
  const std::span<const std::uint8_t> b(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  EXPECT_EQ(crc32_update(0, b), 0xCBF43926U);
  EXPECT_EQ(crc32_update(crc32_update(0, b.first(4)), b.subspan(4)), 0xCBF43926U);
}

TEST(Mcap, RoundTripsEveryMessageInOrder) {
  const MemorySink f = sample_file();
  std::istringstream in(std::string(f.bytes.begin(), f.bytes.end()));
  McapReader r(in, "test.mcap");
  std::vector<McapMessage> got;
  McapMessage m;
  while (r.next(m)) got.push_back(m);
  EXPECT_FALSE(r.truncated());
  ASSERT_EQ(got.size(), 300U);
  EXPECT_EQ(r.chunks(), 6U);
  for (int k = 0; k < 300; ++k) {
    EXPECT_EQ(got[k].log_time_ns, 1000U * k);
    EXPECT_EQ(got[k].publish_time_ns, 1000U * k + 1);
    EXPECT_EQ(got[k].data, payload(k));
    EXPECT_EQ(got[k].channel_id, k % 3 == 0 ? 2 : 1);
  }
  EXPECT_EQ(got[3].sequence, 1U);  // the second message of /b
  ASSERT_EQ(r.schemas().size(), 1U);
  EXPECT_EQ(r.schemas().at(1).name, "test/msg/A");
  EXPECT_EQ(std::string(r.schemas().at(1).data.begin(), r.schemas().at(1).data.end()), "uint8 x\n");
  EXPECT_EQ(r.channel_id("/b"), 2);
  EXPECT_EQ(r.channels().at(1).metadata.at("k"), "v");
  EXPECT_EQ(r.metadata().at("run").at("seed"), "7");
}

TEST(Mcap, FooterSummaryAndCrcsAreConsistent) {
  const std::vector<std::uint8_t> b = sample_file().bytes;
  // magic, Footer (opcode 2, length 20), magic at the end.
  const std::size_t footer = b.size() - 8 - 29;
  ASSERT_EQ(b[footer], 0x02);
  EXPECT_EQ(le(b, footer + 1, 8), 20U);
  const std::size_t summary = le(b, footer + 9, 8);
  const std::size_t offsets = le(b, footer + 17, 8);
  ASSERT_LT(summary, offsets);
  EXPECT_EQ(b[summary], 0x03);  // the summary starts with the Schema record
  EXPECT_EQ(b[offsets], 0x0E);  // SummaryOffset records
  // Summary CRC: from the summary start through the footer's two offsets.
  const std::uint32_t crc =
      crc32_update(0, std::span<const std::uint8_t>(b.data() + summary, footer + 25 - summary));
  EXPECT_EQ(le(b, footer + 25, 4), crc);
  // DataEnd sits just before the summary; its CRC covers the file up to it.
  const std::size_t data_end = summary - 13;
  ASSERT_EQ(b[data_end], 0x0F);
  EXPECT_EQ(le(b, data_end + 9, 4),
            crc32_update(0, std::span<const std::uint8_t>(b.data(), data_end)));
}

TEST(Mcap, ACutFileKeepsEveryCompleteChunk) {
  const MemorySink f = sample_file();
  const std::vector<std::uint8_t>& b = f.bytes;
  // Each chunk holds 50 messages; the first chunk end is after the schema/channel records.
  ASSERT_GE(f.chunk_ends.size(), 6U);
  const std::size_t footer = b.size() - 8 - 29;
  const std::size_t data_end = le(b, footer + 9, 8) - 13;
  for (std::size_t cut = 0; cut + 1 < b.size(); cut += 7) {
    const std::vector<std::uint8_t> part(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(cut));
    bool truncated = false;
    std::vector<McapMessage> got;
    if (cut < 8) {
      EXPECT_THROW(read_all(part, &truncated), FormatError) << cut;
      continue;
    }
    ASSERT_NO_THROW(got = read_all(part, &truncated)) << cut;
    std::size_t complete = 0;
    for (std::size_t i = 0; i < 6; ++i) complete += f.chunk_ends[i] <= cut ? 50 : 0;
    // Cut before DataEnd is whole: truncated. After it, the summary repeats what the reader
    // needs not, so the data is complete.
    EXPECT_EQ(truncated, cut < data_end + 13) << cut;
    // A chunk whose record is whole is read even if its message indexes are cut.
    EXPECT_GE(got.size(), complete) << cut;
    EXPECT_LE(got.size(), complete + 50) << cut;
    for (std::size_t k = 0; k < got.size(); ++k)
      ASSERT_EQ(got[k].data, payload(static_cast<int>(k)));
  }
}

TEST(Mcap, CorruptFilesAreRefusedWithTheirPlace) {
  std::vector<std::uint8_t> b = sample_file().bytes;
  std::vector<std::uint8_t> magic = b;
  magic[1] = 'X';
  try {
    read_all(magic, nullptr);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("test.mcap: byte 0: not an MCAP file"), std::string::npos)
        << e.what();
  }
  // A flipped byte inside the first chunk's compressed records.
  std::size_t chunk = 8;
  while (b[chunk] != 0x06) chunk += 9 + le(b, chunk + 1, 8);
  std::vector<std::uint8_t> flipped = b;
  flipped[chunk + 60] ^= 0x55U;
  try {
    read_all(flipped, nullptr);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("byte " + std::to_string(chunk) + ": chunk"),
              std::string::npos)
        << e.what();
  }
  // A record length past the end of a chunk's content.
  std::vector<std::uint8_t> long_len = b;
  long_len[chunk + 1 + 7] = 0x40;
  bool truncated = false;
  EXPECT_NO_THROW(read_all(long_len, &truncated));  // as a cut file: it runs past the end
  EXPECT_TRUE(truncated);
}

// The fuzz target's seeds (fuzz/corpus/record_mcap) are what they say they are.
TEST(Mcap, FuzzSeedsDecode) {
  const std::string dir = AERIE_SOURCE_DIR "/fuzz/corpus/record_mcap/";
  const auto read = [&](const std::string& name, bool& truncated) {
    std::ifstream in(dir + name, std::ios::binary);
    EXPECT_TRUE(in) << name;
    McapReader r(in, name);
    std::vector<std::string> topics;
    McapMessage m;
    while (r.next(m)) {
      topics.push_back(r.channels().at(m.channel_id).topic);
      if (topics.back() == kStatsTopic) {
        EXPECT_GT(decode_stats(m.data).frame, 0U);
      }
      if (topics.back() == kFrameTopic) {
        EXPECT_EQ(decode_frame(m.data).players.size(), 4U);
      }
    }
    truncated = r.truncated();
    return topics;
  };
  bool truncated = false;
  const auto raw = read("raw_chunk_stats.mcap", truncated);
  ASSERT_EQ(raw.size(), 1U);
  EXPECT_FALSE(truncated);
  const auto demo = read("demo2_one_uav.mcap", truncated);
  EXPECT_EQ(std::count(demo.begin(), demo.end(), std::string(kFrameTopic)), 6);
  EXPECT_FALSE(truncated);
  read("demo2_cut.mcap", truncated);
  EXPECT_TRUE(truncated);
}

}  // namespace
}  // namespace aerie::record
