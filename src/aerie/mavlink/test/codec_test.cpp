#include "aerie/mavlink/codec.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/mavlink/test/json_messages.hpp"

namespace aerie::mavlink {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <class M>
Bytes frame_of(const M& message, Version version = Version::V2, std::uint8_t sequence = 0,
               std::uint8_t system_id = 1, std::uint8_t component_id = 1) {
  Bytes out(kMaxFrameSize);
  out.resize(encode(message, version, FrameHeader{sequence, system_id, component_id}, out));
  return out;
}

// A v2 frame built by hand: any id, flags and payload, with a correct CRC for `crc_extra`.
Bytes raw_v2(std::uint32_t id, const Bytes& payload, std::uint8_t crc_extra,
             std::uint8_t incompat_flags = 0, std::uint8_t sequence = 0) {
  Bytes out = {kMagicV2,
               static_cast<std::uint8_t>(payload.size()),
               incompat_flags,
               0,
               sequence,
               1,
               1,
               static_cast<std::uint8_t>(id & 0xFFU),
               static_cast<std::uint8_t>((id >> 8) & 0xFFU),
               static_cast<std::uint8_t>((id >> 16) & 0xFFU)};
  out.insert(out.end(), payload.begin(), payload.end());
  std::uint16_t crc = crc_accumulate(std::span(out).subspan(1));
  crc = crc_accumulate(crc_extra, crc);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFFU));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

void append(Bytes& to, const Bytes& from) {
  to.insert(to.end(), from.begin(), from.end());
}

struct Collected {
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> sequences;
  std::vector<std::size_t> lengths;
  std::vector<HilSensor> sensors;
};

Collected parse_all(Parser& parser, const Bytes& bytes, std::size_t chunk = 0) {
  Collected got;
  const auto on_frame = [&got](const Frame& frame) {
    got.ids.push_back(frame.message_id);
    got.sequences.push_back(frame.sequence);
    got.lengths.push_back(frame.payload.size());
    HilSensor sensor;
    if (decode(frame, sensor)) got.sensors.push_back(sensor);
  };
  if (chunk == 0) {
    parser.feed(bytes, on_frame);
  } else {
    for (std::size_t i = 0; i < bytes.size(); i += chunk) {
      parser.feed(std::span(bytes).subspan(i, std::min(chunk, bytes.size() - i)), on_frame);
    }
  }
  return got;
}

HilSensor sample_sensor(std::uint64_t time_usec) {
  HilSensor sensor = test::sample_message<HilSensor>(1);
  sensor.time_usec = time_usec;
  return sensor;
}

TEST(Crc, KnownVectors) {
  // CRC-16/MCRF4XX check value (the CRC catalogue's "123456789").
  constexpr std::string_view kCheck = "123456789";
  const Bytes check(kCheck.begin(), kCheck.end());
  EXPECT_EQ(crc_accumulate(check), 0x6F91);
  EXPECT_EQ(crc_accumulate(Bytes{}), 0xFFFF);
  // Byte by byte is the same as the span.
  std::uint16_t crc = kCrcInit;
  for (const std::uint8_t b : check) crc = crc_accumulate(b, crc);
  EXPECT_EQ(crc, 0x6F91);
}

TEST(Crc, HeartbeatFrameMatchesItsChecksum) {
  // A v1 HEARTBEAT of a fixed-wing PX4, armed, custom mode 0x04030000 (AUTO/LOITER).
  Heartbeat heartbeat;
  heartbeat.custom_mode = px4::custom_mode(px4::kMainAuto, px4::kSubAutoLoiter);
  heartbeat.type = mav_type::kFixedWing;
  heartbeat.autopilot = mav_autopilot::kPx4;
  heartbeat.base_mode = mav_mode_flag::kCustomModeEnabled | mav_mode_flag::kSafetyArmed;
  heartbeat.system_status = mav_state::kActive;
  const Bytes frame = frame_of(heartbeat, Version::V1, 7, 1, 1);
  ASSERT_EQ(frame.size(), 6U + 9U + 2U);
  const Bytes header_and_payload(frame.begin() + 1, frame.end() - 2);
  const std::uint16_t crc = crc_accumulate(50, crc_accumulate(header_and_payload));
  EXPECT_EQ(frame[frame.size() - 2], crc & 0xFFU);
  EXPECT_EQ(frame[frame.size() - 1], crc >> 8);
  EXPECT_EQ(frame[6], 0x00);  // custom_mode, little-endian
  EXPECT_EQ(frame[8], 0x04);
  EXPECT_EQ(frame[9], 0x03);
  EXPECT_EQ(frame[10], mav_type::kFixedWing);
}

TEST(Messages, TableIsCompleteAndSorted) {
  EXPECT_EQ(all_messages().size(), 29U);
  for (const MessageInfo& info : all_messages()) {
    const MessageInfo* found = find_message(info.id);
    ASSERT_NE(found, nullptr) << info.name;
    EXPECT_EQ(found->name, info.name);
    EXPECT_LE(info.base_length, info.length);
  }
  EXPECT_EQ(find_message(9999), nullptr);
  EXPECT_EQ(find_message(HilSensor::kId)->crc_extra, 108);
  EXPECT_EQ(fields_length<HilSensor>(), 65U);
}

TEST(Messages, TextFields) {
  Statustext status;
  set_text(status.text, "Arming denied: system not ready");
  EXPECT_EQ(text_of(status.text), "Arming denied: system not ready");
  const std::string long_text(80, 'x');
  set_text(status.text, long_text);
  EXPECT_EQ(text_of(status.text).size(), 50U);  // full field, no NUL
}

TEST(Messages, Px4CustomMode) {
  const std::uint32_t hold = px4::custom_mode(px4::kMainAuto, px4::kSubAutoLoiter);
  EXPECT_EQ(hold, 0x03040000U);
  EXPECT_EQ(px4::main_mode(hold), px4::kMainAuto);
  EXPECT_EQ(px4::sub_mode(hold), px4::kSubAutoLoiter);
}

// Every message round-trips in v1 and v2 with sample values in every field.
template <class M>
void expect_round_trip() {
  const M message = test::sample_message<M>(static_cast<int>(M::kId) + 3);
  for (const Version version : {Version::V1, Version::V2}) {
    Parser parser;
    const Bytes bytes = frame_of(message, version);
    int delivered = 0;
    parser.feed(bytes, [&](const Frame& frame) {
      ++delivered;
      M decoded{};
      ASSERT_TRUE(decode(frame, decoded));
      auto expected = test::message_json(message);
      if (version == Version::V1) {
        std::size_t offset = 0;
        M::fields(message, [&](std::string_view name, const auto& field) {
          if (offset >= M::kBaseLength) {
            expected[std::string(name)] = test::field_json(std::remove_cvref_t<decltype(field)>{});
          }
          offset += sizeof(field);
        });
      }
      EXPECT_EQ(test::message_json(decoded), expected) << M::kName;
    });
    EXPECT_EQ(delivered, 1) << M::kName << " v" << static_cast<int>(version);
    EXPECT_EQ(parser.counters().dropped_bytes, 0U);
  }
}
template <class... M>
void expect_round_trips(MessageList<M...> /*unused*/) {
  (expect_round_trip<M>(), ...);
}
TEST(Codec, EveryMessageRoundTripsV1AndV2) {
  expect_round_trips(AllMessages{});
}

TEST(Codec, V1CarriesNoExtensions) {
  const HilSensor sensor = sample_sensor(5);
  const Bytes frame = frame_of(sensor, Version::V1);
  EXPECT_EQ(frame[0], kMagicV1);
  EXPECT_EQ(frame[1], HilSensor::kBaseLength);
  EXPECT_EQ(frame.size(), kHeaderSizeV1 + 64 + kChecksumSize);
}

TEST(Codec, V2TruncatesTrailingZerosAndZeroExtends) {
  HilSensor sensor = sample_sensor(5);
  sensor.id = 0;
  sensor.fields_updated = 0x00001FFF;  // its two top bytes are zero too
  const Bytes frame = frame_of(sensor);
  EXPECT_EQ(frame[1], 62);
  Parser parser;
  const Collected got = parse_all(parser, frame);
  ASSERT_EQ(got.sensors.size(), 1U);
  EXPECT_EQ(got.lengths[0], 62U);
  EXPECT_EQ(got.sensors[0].fields_updated, 0x00001FFFU);
  EXPECT_EQ(got.sensors[0].id, 0);
  EXPECT_EQ(got.sensors[0].temperature, sensor.temperature);

  // All zero: the first payload byte stays.
  const Bytes zero = frame_of(MissionCurrent{});
  EXPECT_EQ(zero[1], 1);
  EXPECT_EQ(zero.size(), kHeaderSizeV2 + 1 + kChecksumSize);

  // An extension set survives.
  sensor.id = 2;
  EXPECT_EQ(frame_of(sensor)[1], 65);
}

TEST(Codec, LongerPayloadFromANewerPeerDecodes) {
  // A peer with a newer common.xml sends two more extension bytes: decoded, extras ignored.
  Bytes payload(MissionRequestInt::kLength + 2, 0);
  payload[0] = 9;  // seq
  payload[2] = 1;  // target system
  payload[4] = 0;  // mission type
  payload[5] = 0xAA;
  payload[6] = 0xBB;
  Parser parser;
  MissionRequestInt request;
  int delivered = 0;
  parser.feed(raw_v2(MissionRequestInt::kId, payload, MissionRequestInt::kCrcExtra),
              [&](const Frame& frame) { delivered += decode(frame, request) ? 1 : 0; });
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(request.seq, 9);
  EXPECT_EQ(request.target_system, 1);
}

TEST(Codec, EncodeRefusesASmallBuffer) {
  std::array<std::uint8_t, 20> small{};
  EXPECT_EQ(encode(HilSensor{}, Version::V2, FrameHeader{}, small), 0U);
}

TEST(Codec, EncoderNumbersItsFramesAndWraps) {
  Encoder encoder(3, 4);
  Parser parser;
  Bytes stream;
  for (int i = 0; i < 300; ++i) {
    const auto frame = encoder.encode(Heartbeat{});
    stream.insert(stream.end(), frame.begin(), frame.end());
  }
  const Collected got = parse_all(parser, stream);
  ASSERT_EQ(got.sequences.size(), 300U);
  EXPECT_EQ(got.sequences[255], 255);
  EXPECT_EQ(got.sequences[256], 0);
  EXPECT_EQ(parser.counters().lost, 0U);
  ASSERT_NE(parser.peer(3, 4), nullptr);
  EXPECT_EQ(parser.peer(3, 4)->frames, 300U);
  EXPECT_EQ(parser.peer(3, 5), nullptr);
}

TEST(Parser, AnyChunkingGivesTheSameFrames) {
  Bytes stream;
  for (std::uint8_t i = 0; i < 20; ++i) {
    append(stream, frame_of(sample_sensor(i), i % 3 == 0 ? Version::V1 : Version::V2, i));
  }
  Parser whole;
  const Collected expected = parse_all(whole, stream);
  ASSERT_EQ(expected.ids.size(), 20U);
  for (const std::size_t chunk : {1U, 2U, 7U, 64U, 1000U}) {
    Parser parser;
    const Collected got = parse_all(parser, stream, chunk);
    EXPECT_EQ(got.sequences, expected.sequences) << "chunk " << chunk;
    EXPECT_EQ(parser.counters().frames, 20U);
    EXPECT_EQ(parser.pending_bytes(), 0U);
  }
}

TEST(Parser, ResynchronisesAfterGarbage) {
  std::mt19937 random(42);
  std::uniform_int_distribution<int> byte(0, 255);
  Bytes stream;
  std::size_t garbage = 0;
  for (std::uint8_t i = 0; i < 50; ++i) {
    const std::size_t n = 1 + static_cast<std::size_t>(random() % 40);
    for (std::size_t k = 0; k < n; ++k) {
      // Plenty of magic bytes in the garbage: false starts the parser must back out of.
      const int b = k % 5 == 0 ? kMagicV2 : (k % 7 == 0 ? kMagicV1 : byte(random));
      stream.push_back(static_cast<std::uint8_t>(b));
    }
    garbage += n;
    append(stream, frame_of(sample_sensor(i), Version::V2, i));
  }
  // A false start holds the frames behind it until enough bytes came to reject it: at most one
  // frame's worth (here, garbage that follows).
  stream.resize(stream.size() + kMaxFrameSize, 0);
  garbage += kMaxFrameSize;
  Parser parser;
  const Collected got = parse_all(parser, stream, 13);
  ASSERT_EQ(got.sensors.size(), 50U);
  for (std::uint8_t i = 0; i < 50; ++i) EXPECT_EQ(got.sensors[i].time_usec, i);
  EXPECT_EQ(parser.counters().dropped_bytes, garbage);
  EXPECT_EQ(parser.counters().lost, 0U);
}

TEST(Parser, TruncatedFrameIsDroppedAndTheNextOneFound) {
  const Bytes first = frame_of(sample_sensor(1), Version::V2, 0);
  const Bytes second = frame_of(sample_sensor(2), Version::V2, 1);
  Bytes stream(first.begin(), first.begin() + 30);  // cut mid-payload
  append(stream, second);
  Parser parser;
  const Collected got = parse_all(parser, stream);
  ASSERT_EQ(got.sensors.size(), 1U);
  EXPECT_EQ(got.sensors[0].time_usec, 2U);
  EXPECT_EQ(parser.counters().bad_crc, 1U);
  EXPECT_EQ(parser.counters().dropped_bytes, 30U);
}

TEST(Parser, IncompleteFrameWaitsForTheRest) {
  const Bytes frame = frame_of(sample_sensor(1));
  Parser parser;
  Collected got = parse_all(parser, Bytes(frame.begin(), frame.end() - 1));
  EXPECT_TRUE(got.ids.empty());
  EXPECT_EQ(parser.pending_bytes(), frame.size() - 1);
  got = parse_all(parser, Bytes(frame.end() - 1, frame.end()));
  EXPECT_EQ(got.ids.size(), 1U);
  EXPECT_EQ(parser.pending_bytes(), 0U);
}

TEST(Parser, WrongCrcIsCountedAndSkipped) {
  Bytes bad = frame_of(sample_sensor(1), Version::V2, 0);
  bad[20] ^= 0x01;  // a payload bit
  Bytes bad_v1 = frame_of(sample_sensor(2), Version::V1, 1);
  bad_v1[bad_v1.size() - 1] ^= 0x80;  // the checksum itself
  Bytes stream = bad;
  append(stream, bad_v1);
  append(stream, frame_of(sample_sensor(3), Version::V2, 2));
  Parser parser;
  const Collected got = parse_all(parser, stream);
  ASSERT_EQ(got.sensors.size(), 1U);
  EXPECT_EQ(got.sensors[0].time_usec, 3U);
  EXPECT_EQ(parser.counters().bad_crc, 2U);
  EXPECT_EQ(parser.counters().frames, 1U);
}

TEST(Parser, UnknownIdsAreCountedAndSearchedThrough) {
  const Bytes unknown = raw_v2(9999, Bytes(40, 0x5A), 0);
  const Bytes unknown_magic = raw_v2(40000, Bytes(10, 0xFD), 0);  // payload all magic bytes
  Bytes stream = unknown;
  append(stream, frame_of(Heartbeat{}));
  append(stream, unknown_magic);
  append(stream, frame_of(Heartbeat{}));
  // False starts inside the magic payload wait for their length: zeros reject them.
  stream.resize(stream.size() + kMaxFrameSize, 0);
  Parser parser;
  const Collected got = parse_all(parser, stream);
  EXPECT_EQ(got.ids, (std::vector<std::uint32_t>{0, 0}));
  EXPECT_EQ(parser.counters().unknown_id, 2U);
  EXPECT_EQ(parser.counters().dropped_bytes, unknown.size() + unknown_magic.size() + kMaxFrameSize);
  EXPECT_EQ(parser.pending_bytes(), 0U);
}

TEST(Parser, CommonMessagesWithoutAStructAreCheckedAndDelivered) {
  // VFR_HUD (74), which PX4 streams: CRC_EXTRA 20, 20 bytes.
  const MessageInfo* vfr_hud = find_known_message(74);
  ASSERT_NE(vfr_hud, nullptr);
  EXPECT_EQ(vfr_hud->name, "VFR_HUD");
  EXPECT_EQ(find_message(74), nullptr);
  Bytes stream = raw_v2(74, Bytes(20, 7), vfr_hud->crc_extra);
  append(stream, raw_v2(74, Bytes(20, 7), vfr_hud->crc_extra ^ 1));  // wrong CRC_EXTRA
  Parser parser;
  const Collected got = parse_all(parser, stream);
  EXPECT_EQ(got.ids, (std::vector<std::uint32_t>{74}));
  EXPECT_EQ(parser.counters().frames_undecoded, 1U);
  EXPECT_EQ(parser.counters().bad_crc, 1U);
}

TEST(Parser, UnknownIncompatibilityFlagsDropTheFrame) {
  Bytes payload(HilSensor::kLength, 1);
  Bytes stream = raw_v2(HilSensor::kId, payload, HilSensor::kCrcExtra, 0x02);
  append(stream, frame_of(sample_sensor(4)));
  Parser parser;
  const Collected got = parse_all(parser, stream);
  ASSERT_EQ(got.sensors.size(), 1U);
  EXPECT_EQ(got.sensors[0].time_usec, 4U);
  EXPECT_EQ(parser.counters().unsupported_flags, 1U);
  EXPECT_EQ(parser.counters().dropped_bytes, 0U);
}

TEST(Parser, SignedFramesAreSkippedByLengthAndCounted) {
  Bytes signed_frame = raw_v2(Heartbeat::kId, Bytes(9, 3), Heartbeat::kCrcExtra, kIncompatSigned);
  // link id, 6-byte timestamp, 6-byte signature: include magic bytes to be sure they are skipped.
  append(signed_frame, Bytes{1, 0xFD, 0xFE, 3, 4, 5, 6, 0xFD, 8, 9, 10, 11, 12});
  Bytes stream = signed_frame;
  append(stream, frame_of(sample_sensor(6)));
  Parser parser;
  const Collected got = parse_all(parser, stream, 5);
  ASSERT_EQ(got.sensors.size(), 1U);
  EXPECT_EQ(got.ids.size(), 1U);
  EXPECT_EQ(parser.counters().signed_frames, 1U);
  EXPECT_EQ(parser.counters().dropped_bytes, 0U);
}

TEST(Parser, V1FrameShorterThanItsMessageIsRefused) {
  // A v1 HIL_SENSOR that claims 10 payload bytes, CRC right for that: bad length.
  Bytes frame = {kMagicV1, 10, 0, 1, 1, static_cast<std::uint8_t>(HilSensor::kId)};
  frame.resize(6 + 10, 0);
  const std::uint16_t crc =
      crc_accumulate(HilSensor::kCrcExtra, crc_accumulate(std::span(frame).subspan(1)));
  frame.push_back(static_cast<std::uint8_t>(crc & 0xFFU));
  frame.push_back(static_cast<std::uint8_t>(crc >> 8));
  Parser parser;
  EXPECT_TRUE(parse_all(parser, frame).ids.empty());
  EXPECT_EQ(parser.counters().bad_length, 1U);
}

TEST(Parser, SequenceLossCountedPerPeer) {
  Bytes stream;
  for (const std::uint8_t seq : {0, 1, 2, 5, 6, 254, 255, 0, 1}) {  // lost 3, 4 and 7..253
    append(stream, frame_of(Heartbeat{}, Version::V2, seq, 1, 1));
  }
  for (const std::uint8_t seq : {10, 11, 12}) {  // another component: no loss
    append(stream, frame_of(Heartbeat{}, Version::V2, seq, 1, 190));
  }
  append(stream, frame_of(Heartbeat{}, Version::V1, 40, 2, 1));
  append(stream, frame_of(Heartbeat{}, Version::V1, 42, 2, 1));  // lost 41
  Parser parser;
  parse_all(parser, stream);
  ASSERT_NE(parser.peer(1, 1), nullptr);
  EXPECT_EQ(parser.peer(1, 1)->lost, 2U + 247U);
  EXPECT_EQ(parser.peer(1, 1)->frames, 9U);
  EXPECT_EQ(parser.peer(1, 190)->lost, 0U);
  EXPECT_EQ(parser.peer(2, 1)->lost, 1U);
  EXPECT_EQ(parser.counters().lost, 250U);
  const auto peers = parser.peers();
  ASSERT_EQ(peers.size(), 3U);
  EXPECT_EQ(peers[0].component_id, 1);
  EXPECT_EQ(peers[1].component_id, 190);
  EXPECT_EQ(peers[2].system_id, 2);
}

TEST(Parser, FloodOfFramesAndGarbageIsCountedExactly) {
  std::mt19937 random(7);
  Bytes stream;
  Encoder encoder(1, 1);
  constexpr int kFrames = 20000;
  std::size_t garbage = 0;
  for (int i = 0; i < kFrames; ++i) {
    const auto frame = encoder.encode(sample_sensor(static_cast<std::uint64_t>(i)));
    stream.insert(stream.end(), frame.begin(), frame.end());
    if (i % 10 == 0) {
      for (int k = 0; k < 5; ++k) stream.push_back(static_cast<std::uint8_t>(random() % 0xFD));
      garbage += 5;
    }
  }
  Parser parser;
  const Collected got = parse_all(parser, stream, 4096);
  EXPECT_EQ(got.sensors.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(parser.counters().frames, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(parser.counters().dropped_bytes, garbage);
  EXPECT_EQ(parser.counters().bytes, stream.size());
  EXPECT_EQ(parser.counters().lost, 0U);
}

TEST(Parser, RandomBytesNeverDeliverAndNeverOverrun) {
  std::mt19937 random(1234);
  Parser parser;
  Bytes noise(200000);
  for (auto& b : noise) b = static_cast<std::uint8_t>(random());
  const Collected got = parse_all(parser, noise, 333);
  // A random frame passing a 16-bit CRC is possible but rare: at most a handful.
  EXPECT_LE(got.ids.size(), 3U);
  EXPECT_LE(parser.pending_bytes(), kMaxFrameSize + 1);
  EXPECT_EQ(parser.counters().bytes, noise.size());
}

TEST(Dispatch, DecodesIntoTheRightType) {
  CommandLong command;
  command.command = mav_cmd::kComponentArmDisarm;
  command.param1 = 1;
  Parser parser;
  int commands = 0;
  parser.feed(frame_of(command), [&](const Frame& frame) {
    EXPECT_TRUE(dispatch(frame, [&](const auto& message) {
      if constexpr (std::is_same_v<std::decay_t<decltype(message)>, CommandLong>) {
        EXPECT_EQ(message.command, mav_cmd::kComponentArmDisarm);
        EXPECT_EQ(message.param1, 1.0F);
        ++commands;
      }
    }));
  });
  EXPECT_EQ(commands, 1);
}

// The fuzz target's seeds are what they say they are.
Bytes seed(const std::string& name) {
  std::ifstream in(std::string(AERIE_SOURCE_DIR) + "/fuzz/corpus/mavlink_parser/" + name,
                   std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzSeeds, ParseAsNamed) {
  const auto ids_of = [](const Bytes& bytes) {
    Parser parser;
    return parse_all(parser, bytes).ids;
  };
  EXPECT_EQ(ids_of(seed("hil_sensor_v2")), std::vector<std::uint32_t>{HilSensor::kId});
  EXPECT_EQ(ids_of(seed("hil_gps_v2")), std::vector<std::uint32_t>{HilGps::kId});
  EXPECT_EQ(ids_of(seed("heartbeat_v1")), std::vector<std::uint32_t>{Heartbeat::kId});
  EXPECT_EQ(ids_of(seed("command_long_v2")), std::vector<std::uint32_t>{CommandLong::kId});
  const Bytes ack = seed("command_ack_v2_truncated");
  EXPECT_EQ(ids_of(ack), std::vector<std::uint32_t>{CommandAck::kId});
  EXPECT_LT(ack.size(), kHeaderSizeV2 + CommandAck::kLength + kChecksumSize);
  Parser parser;
  EXPECT_EQ(parse_all(parser, seed("stream_with_garbage")).ids,
            (std::vector<std::uint32_t>{HilActuatorControls::kId, Statustext::kId}));
  EXPECT_GT(parser.counters().dropped_bytes, 0U);
  EXPECT_GT(parser.pending_bytes(), 0U);  // a cut v1 MISSION_ITEM_INT at the end
}

}  // namespace
}  // namespace aerie::mavlink
