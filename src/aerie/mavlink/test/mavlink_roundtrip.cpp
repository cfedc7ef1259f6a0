// The C++ side of the round trip with node-mavlink (test/roundtrip.cjs):
//   mavlink_roundtrip write FRAMES      encodes sample messages, v2 then v1, into FRAMES and
//                                       prints what they hold as JSON;
//   mavlink_roundtrip read FRAMES JSON  parses FRAMES (written by node-mavlink) and checks
//                                       every frame's header and fields against JSON.
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerie/mavlink/codec.hpp"
#include "aerie/mavlink/test/json_messages.hpp"

namespace {

using namespace aerie::mavlink;
using nlohmann::json;

struct Writer {
  std::vector<std::uint8_t> bytes;
  json expected = json::array();

  template <class M>
  void add(Encoder& encoder, const M& message) {
    const std::uint8_t sequence = encoder.next_sequence();
    const auto frame = encoder.encode(message);
    bytes.insert(bytes.end(), frame.begin(), frame.end());
    json fields = test::message_json(message);
    if (encoder.version() == Version::V1) {
      // v1 carries no extensions: the peer reads them as zero.
      std::size_t offset = 0;
      M::fields(message, [&](std::string_view name, const auto& field) {
        if (offset >= M::kBaseLength) {
          const std::remove_cvref_t<decltype(field)> zero{};
          fields[std::string(name)] = test::field_json(zero);
        }
        offset += sizeof(field);
      });
    }
    expected.push_back({{"version", encoder.version() == Version::V1 ? 1 : 2},
                        {"sequence", sequence},
                        {"system_id", encoder.system_id()},
                        {"component_id", encoder.component_id()},
                        {"id", M::kId},
                        {"name", M::kName},
                        {"length", frame.size() - (encoder.version() == Version::V1 ? 8 : 12)},
                        {"fields", fields}});
  }
};

template <class... M>
void write_all(Writer& writer, Encoder& encoder, int seed, MessageList<M...> /*unused*/) {
  (writer.add(encoder, test::sample_message<M>(seed + static_cast<int>(M::kId))), ...);
}

// Messages whose extensions are zero: v2 cuts them (and any trailing zero) off the wire.
template <class... M>
void write_truncated(Writer& writer, Encoder& encoder, MessageList<M...> /*unused*/) {
  (
      [&] {
        if constexpr (M::kBaseLength < M::kLength) {
          M message = test::sample_message<M>(3);
          std::size_t offset = 0;
          M::fields(message, [&](std::string_view, auto& field) {
            if (offset >= M::kBaseLength) field = {};
            offset += sizeof(field);
          });
          writer.add(encoder, message);
        }
      }(),
      ...);
}

int write(const std::string& path) {
  Writer writer;
  Encoder v2(7, 200, Version::V2);
  write_all(writer, v2, 1, AllMessages{});
  write_truncated(writer, v2, AllMessages{});
  writer.add(v2, MissionCurrent{});  // all zero: one payload byte remains
  Encoder v1(9, 1, Version::V1);
  write_all(writer, v1, 5, AllMessages{});
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(writer.bytes.data()),
            static_cast<std::streamsize>(writer.bytes.size()));
  if (!out) {
    std::cerr << path << ": cannot write\n";
    return 1;
  }
  std::cout << writer.expected.dump() << '\n';
  return 0;
}

int read(const std::string& frames_path, const std::string& expected_path) {
  std::ifstream in(frames_path, std::ios::binary);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  std::ifstream expected_in(expected_path);
  const json expected = json::parse(expected_in);
  Parser parser;
  json got = json::array();
  // Fed in 7-byte chunks: frames straddle feed() calls.
  for (std::size_t i = 0; i < bytes.size(); i += 7) {
    const std::size_t n = std::min<std::size_t>(7, bytes.size() - i);
    parser.feed(std::span(bytes.data() + i, n), [&got](const Frame& frame) {
      json entry = {{"version", frame.version == Version::V1 ? 1 : 2},
                    {"sequence", frame.sequence},
                    {"system_id", frame.system_id},
                    {"component_id", frame.component_id},
                    {"id", frame.message_id},
                    {"length", frame.payload.size()}};
      dispatch(frame, [&entry](const auto& message) {
        entry["name"] = std::decay_t<decltype(message)>::kName;
        entry["fields"] = test::message_json(message);
      });
      got.push_back(entry);
    });
  }
  int failures = 0;
  const ParserCounters& c = parser.counters();
  if (c.bad_crc + c.unknown_id + c.bad_length + c.dropped_bytes + c.unsupported_flags +
          c.signed_frames + c.lost !=
      0) {
    std::cerr << "parser rejected bytes: bad_crc " << c.bad_crc << " unknown_id " << c.unknown_id
              << " bad_length " << c.bad_length << " dropped_bytes " << c.dropped_bytes << " lost "
              << c.lost << '\n';
    ++failures;
  }
  if (got.size() != expected.size()) {
    std::cerr << "frames: got " << got.size() << ", node-mavlink wrote " << expected.size() << '\n';
    ++failures;
  }
  for (std::size_t i = 0; i < std::min(got.size(), expected.size()); ++i) {
    for (const auto& [key, value] : expected[i].items()) {
      if (key == "fields") {
        for (const auto& [field, field_value] : value.items()) {
          if (got[i]["fields"][field] != field_value) {
            std::cerr << "frame " << i << " " << expected[i]["name"] << "." << field << ": got "
                      << got[i]["fields"][field] << ", node-mavlink wrote " << field_value << '\n';
            ++failures;
          }
        }
        if (got[i]["fields"].size() != value.size()) {
          std::cerr << "frame " << i << ": " << got[i]["fields"].size() << " fields, node-mavlink "
                    << value.size() << '\n';
          ++failures;
        }
      } else if (got[i][key] != value) {
        std::cerr << "frame " << i << " " << key << ": got " << got[i][key]
                  << ", node-mavlink wrote " << value << '\n';
        ++failures;
      }
    }
  }
  if (failures != 0) return 1;
  std::cout << "decoded " << got.size() << " frames written by node-mavlink (" << c.frames_v1
            << " v1), all fields as written\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "write") return write(args[1]);
  if (args.size() == 3 && args[0] == "read") return read(args[1], args[2]);
  std::cerr << "usage: mavlink_roundtrip write FRAMES | read FRAMES EXPECTED.json\n";
  return 2;
}
