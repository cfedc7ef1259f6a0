#include "aerie/dis/pdu.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace aerie::dis {
namespace {

using ::testing::HasSubstr;

// Every field set to a distinct value; float32 fields hold values exact in float32 so the
// round trip can compare with ==.
EntityStatePdu sample_entity_state(std::uint8_t version) {
  EntityStatePdu p;
  p.header.protocol_version = version;
  p.header.exercise_id = 3;
  p.header.timestamp = 0x89ABCDEFU;
  p.header.pdu_status = version == kProtocolVersion7 ? 0x12 : 0;
  p.entity_id = {0x0102, 0x0304, 0x0506};
  p.force_id = 1;
  p.entity_type = {1, 2, 225, 50, 7, 8, 9};
  p.alternative_entity_type = {1, 2, 226, 51, 10, 11, 12};
  p.linear_velocity_ecef_mps = {12.5, -3.25, 0.125};
  p.location_ecef_m = {-1288521.123456789, -4720931.987654321, 3993224.5};
  p.orientation = {1.5, -0.25, 0.75};
  p.appearance = 0xA1B2C3D4U;
  p.dead_reckoning.algorithm = 4;
  for (std::size_t i = 0; i < p.dead_reckoning.other_parameters.size(); ++i) {
    p.dead_reckoning.other_parameters[i] = static_cast<std::uint8_t>(0xF0 + i);
  }
  p.dead_reckoning.linear_acceleration_mps2 = {0.5, -9.75, 2.0};
  p.dead_reckoning.angular_velocity_body_rad_s = {0.0625, -0.5, 1.0};
  p.marking = make_marking("UAV-07");
  p.capabilities = 0x0000FEEDU;
  // What decode reports for the fields encode derives.
  p.header.pdu_type = 1;
  p.header.protocol_family = 1;
  p.header.length_bytes = 144;
  return p;
}

RemoveEntityPdu sample_remove(std::uint8_t version) {
  RemoveEntityPdu p;
  p.header.protocol_version = version;
  p.header.exercise_id = 9;
  p.header.timestamp = 0x01020305U;
  p.header.pdu_status = version == kProtocolVersion7 ? 0x40 : 0;
  p.originating_id = {11, 22, 33};
  p.receiving_id = {0xFFFF, 0xFFFE, 0xFFFD};
  p.request_id = 0xDEADBEEFU;
  p.header.pdu_type = 12;
  p.header.protocol_family = 5;
  p.header.length_bytes = 28;
  return p;
}

std::vector<std::uint8_t> encoded(const Pdu& p) {
  std::vector<std::uint8_t> buf(512, 0xCC);
  const std::size_t n = encode(p, buf);
  buf.resize(n);
  return buf;
}

std::uint64_t be64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v = (v << 8U) | b[at + i];
  return v;
}

class PduVersions : public ::testing::TestWithParam<std::uint8_t> {};

TEST_P(PduVersions, EntityStateRoundTripsEveryField) {
  const EntityStatePdu p = sample_entity_state(GetParam());
  const std::vector<std::uint8_t> bytes = encoded(p);
  ASSERT_EQ(bytes.size(), kEntityStateSize);
  ASSERT_EQ(kEntityStateSize, 144U);
  const DecodeResult r = decode(bytes);
  ASSERT_TRUE(r) << r.error;
  const auto* got = std::get_if<EntityStatePdu>(&*r.pdu);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(*got, p);
  EXPECT_EQ(got->header.length_bytes, 144);
  EXPECT_EQ(marking_text(got->marking), "UAV-07");
}

TEST_P(PduVersions, RemoveEntityRoundTripsEveryField) {
  const RemoveEntityPdu p = sample_remove(GetParam());
  const std::vector<std::uint8_t> bytes = encoded(p);
  // IEEE 1278.1: 96-bit header + 2 x 48-bit entity ids + 32-bit request id = 224 bits.
  ASSERT_EQ(bytes.size(), 28U);
  const DecodeResult r = decode(bytes);
  ASSERT_TRUE(r) << r.error;
  const auto* got = std::get_if<RemoveEntityPdu>(&*r.pdu);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(*got, p);
}

INSTANTIATE_TEST_SUITE_P(Dis, PduVersions, ::testing::Values(std::uint8_t{6}, std::uint8_t{7}));

TEST(EntityStateLayout, BytesAtTheirStandardOffsets) {
  const std::vector<std::uint8_t> b = encoded(sample_entity_state(kProtocolVersion7));
  ASSERT_EQ(b.size(), 144U);
  EXPECT_EQ(b[0], 7);     // protocol version
  EXPECT_EQ(b[1], 3);     // exercise id
  EXPECT_EQ(b[2], 1);     // PDU type: Entity State
  EXPECT_EQ(b[3], 1);     // family: Entity Information/Interaction
  EXPECT_EQ(b[4], 0x89);  // timestamp, big-endian
  EXPECT_EQ(b[7], 0xEF);
  EXPECT_EQ(b[8], 0x00);  // length 144 = 0x0090
  EXPECT_EQ(b[9], 0x90);
  EXPECT_EQ(b[10], 0x12);  // v7 PDU status
  EXPECT_EQ(b[11], 0x00);
  const std::array<std::uint8_t, 6> id{0x01, 0x02, 0x03, 0x04, 0x05, 0x06};
  for (std::size_t i = 0; i < id.size(); ++i) EXPECT_EQ(b[12 + i], id[i]) << i;
  EXPECT_EQ(b[18], 1);     // force id
  EXPECT_EQ(b[19], 0);     // no articulation parameters
  EXPECT_EQ(b[20], 1);     // entity kind
  EXPECT_EQ(b[22], 0x00);  // country 225 = 0x00E1
  EXPECT_EQ(b[23], 0xE1);
  // Linear velocity x = 12.5f = 0x41480000 at offset 36.
  EXPECT_EQ(b[36], 0x41);
  EXPECT_EQ(b[37], 0x48);
  EXPECT_EQ(b[38], 0x00);
  EXPECT_EQ(b[39], 0x00);
  // Location x at offset 48, IEEE 754 double, most significant byte first.
  std::uint64_t want = 0;
  const double x = -1288521.123456789;
  std::memcpy(&want, &x, sizeof want);
  EXPECT_EQ(be64(b, 48), want);
  // Orientation psi = 1.5f = 0x3FC00000 at offset 72.
  EXPECT_EQ(b[72], 0x3F);
  EXPECT_EQ(b[73], 0xC0);
  EXPECT_EQ(b[84], 0xA1);  // appearance
  EXPECT_EQ(b[87], 0xD4);
  EXPECT_EQ(b[88], 4);     // dead reckoning algorithm
  EXPECT_EQ(b[89], 0xF0);  // other parameters
  EXPECT_EQ(b[103], 0xFE);
  EXPECT_EQ(b[128], 1);  // marking character set ASCII
  EXPECT_EQ(b[129], 'U');
  EXPECT_EQ(b[134], '7');
  EXPECT_EQ(b[135], 0);  // zero padding
  EXPECT_EQ(b[139], 0);
  EXPECT_EQ(b[140], 0x00);  // capabilities
  EXPECT_EQ(b[142], 0xFE);
  EXPECT_EQ(b[143], 0xED);
}

TEST(EntityStateLayout, Version6WritesPaddingForStatus) {
  EntityStatePdu p = sample_entity_state(kProtocolVersion6);
  p.header.pdu_status = 0x55;
  const std::vector<std::uint8_t> b = encoded(p);
  EXPECT_EQ(b[0], 6);
  EXPECT_EQ(b[10], 0);
  EXPECT_EQ(b[11], 0);
}

TEST(RemoveEntityLayout, BytesAtTheirStandardOffsets) {
  const std::vector<std::uint8_t> b = encoded(sample_remove(kProtocolVersion7));
  ASSERT_EQ(b.size(), 28U);
  EXPECT_EQ(b[2], 12);  // PDU type Remove Entity
  EXPECT_EQ(b[3], 5);   // family Simulation Management
  EXPECT_EQ(b[9], 28);
  EXPECT_EQ(b[12], 0);  // originating site 11
  EXPECT_EQ(b[13], 11);
  EXPECT_EQ(b[18], 0xFF);  // receiving site
  EXPECT_EQ(b[24], 0xDE);  // request id
  EXPECT_EQ(b[27], 0xEF);
}

TEST(Encode, RefusesSmallBufferAndValuesOutsideTheirWireType) {
  std::array<std::uint8_t, 143> small{};
  EXPECT_EQ(encode(sample_entity_state(7), small), 0U);
  std::array<std::uint8_t, 27> small_re{};
  EXPECT_EQ(encode(sample_remove(7), small_re), 0U);
  std::array<std::uint8_t, 144> buf{};
  EntityStatePdu p = sample_entity_state(7);
  p.linear_velocity_ecef_mps.x = 1e39;  // finite double, infinite float32
  EXPECT_EQ(encode(p, buf), 0U);
  p = sample_entity_state(7);
  p.location_ecef_m.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(encode(p, buf), 0U);
}

TEST(Decode, RefusesEveryTruncationOfAnEntityState) {
  const std::vector<std::uint8_t> b = encoded(sample_entity_state(7));
  for (std::size_t n = 0; n < 144; ++n) {
    const std::vector<std::uint8_t> cut(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n));
    const DecodeResult r = decode(cut);
    ASSERT_FALSE(r) << n;
    const std::string want = n < 12 ? "DIS header needs 12 bytes, got " + std::to_string(n)
                                    : "Entity State PDU needs 144 bytes, got " + std::to_string(n);
    EXPECT_EQ(r.error, want);
  }
}

TEST(Decode, RefusesALengthFieldLargerThanTheData) {
  std::vector<std::uint8_t> b = encoded(sample_entity_state(7));
  b[8] = 0x00;
  b[9] = 200;
  const DecodeResult r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "Entity State PDU: length field says 200 bytes, data has 144");
}

TEST(Decode, RefusesALengthFieldThatDisagreesWithThePdu) {
  std::vector<std::uint8_t> b = encoded(sample_remove(7));
  b.resize(40, 0);
  b[9] = 40;
  const DecodeResult r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "Remove Entity PDU: length field says 40 bytes, the PDU is 28");
}

TEST(Decode, RefusesUnknownProtocolVersion) {
  std::vector<std::uint8_t> b = encoded(sample_entity_state(7));
  b[0] = 5;
  const DecodeResult r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "unknown DIS protocol version 5 (supported: 6, 7)");
}

TEST(Decode, RefusesUnsupportedPduTypeByNumber) {
  std::vector<std::uint8_t> b = encoded(sample_entity_state(7));
  b[2] = 2;  // Fire PDU
  const DecodeResult r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error, HasSubstr("unsupported DIS PDU type 2"));
}

TEST(Decode, RefusesWrongProtocolFamily) {
  std::vector<std::uint8_t> b = encoded(sample_remove(7));
  b[3] = 1;
  const DecodeResult r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "Remove Entity PDU (PDU type 12) belongs to protocol family 5, got 1");
}

TEST(Decode, RefusesNonFiniteLocationVelocityOrientation) {
  const std::vector<std::uint8_t> good = encoded(sample_entity_state(7));
  // A NaN in location y (float64 at 56), velocity z (float32 at 44), orientation phi (at 80).
  std::vector<std::uint8_t> b = good;
  b[56] = 0x7F;
  b[57] = 0xF8;
  DecodeResult r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "Entity State PDU: location is not finite");
  b = good;
  b[44] = 0x7F;
  b[45] = 0x80;
  b[46] = 0;
  b[47] = 0;  // +inf
  r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "Entity State PDU: linear velocity is not finite");
  b = good;
  b[80] = 0xFF;
  b[81] = 0xC0;
  r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "Entity State PDU: orientation is not finite");
}

TEST(Decode, SkipsArticulationParameters) {
  std::vector<std::uint8_t> b = encoded(sample_entity_state(7));
  b.resize(144 + 2 * 16, 0xAB);
  b[19] = 2;
  b[9] = 144 + 32;
  DecodeResult r = decode(b);
  ASSERT_TRUE(r) << r.error;
  EntityStatePdu want = sample_entity_state(7);
  want.articulation_parameter_count = 2;
  want.header.length_bytes = 176;
  EXPECT_EQ(std::get<EntityStatePdu>(*r.pdu), want);
  // Announcing two but carrying one is truncated.
  b.resize(160);
  r = decode(b);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error, "Entity State PDU needs 176 bytes, got 160");
}

TEST(Decode, IgnoresBytesAfterThePdu) {
  std::vector<std::uint8_t> b = encoded(sample_remove(6));
  b.resize(100, 0x77);
  const DecodeResult r = decode(b);
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(std::get<RemoveEntityPdu>(*r.pdu), sample_remove(6));
}

TEST(Marking, TruncatesToElevenCharacters) {
  const Marking m = make_marking("ABCDEFGHIJKLMNOP");
  EXPECT_EQ(marking_text(m), "ABCDEFGHIJK");
  EXPECT_EQ(m.character_set, 1);
}

// The fuzz seeds were written by hand (Python struct, big-endian) from the standard's layout,
// so decoding them checks the layout against a second, independent writer.
std::vector<std::uint8_t> seed(const std::string& name) {
  std::ifstream in(std::string(AERIE_SOURCE_DIR) + "/fuzz/corpus/dis_pdu/" + name,
                   std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Seeds, HandWrittenPdusDecodeToTheirValues) {
  DecodeResult r = decode(seed("entity_state_v7"));
  ASSERT_TRUE(r) << r.error;
  const auto& es = std::get<EntityStatePdu>(*r.pdu);
  EXPECT_EQ(es.header.pdu_status, 0x10);
  EXPECT_EQ(es.header.timestamp, 0x101U);
  EXPECT_EQ(es.entity_id, (EntityId{1, 3101, 7}));
  EXPECT_EQ(es.entity_type, (EntityType{1, 2, 225, 50, 1, 0, 0}));
  EXPECT_EQ(es.linear_velocity_ecef_mps, (Vec3{-10.5, 20.25, 3.0}));
  EXPECT_EQ(es.location_ecef_m, (Vec3{-1283000.5, -4728000.25, 3992000.125}));
  EXPECT_EQ(es.orientation, (EulerAngles{0.5, -0.75, 1.25}));
  EXPECT_EQ(es.dead_reckoning.algorithm, 4);
  EXPECT_EQ(es.dead_reckoning.angular_velocity_body_rad_s.z, static_cast<double>(0.2F));
  EXPECT_EQ(marking_text(es.marking), "UAV-01");
  // Re-encoding gives the same bytes.
  const std::vector<std::uint8_t> original = seed("entity_state_v7");
  EXPECT_EQ(encoded(es), original);

  r = decode(seed("entity_state_v6_articulated"));
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(std::get<EntityStatePdu>(*r.pdu).articulation_parameter_count, 1);
  EXPECT_EQ(std::get<EntityStatePdu>(*r.pdu).header.length_bytes, 160);

  for (const char* name : {"remove_entity_v6", "remove_entity_v7"}) {
    const std::vector<std::uint8_t> bytes = seed(name);
    r = decode(bytes);
    ASSERT_TRUE(r) << name << ": " << r.error;
    const auto& re = std::get<RemoveEntityPdu>(*r.pdu);
    EXPECT_EQ(re.originating_id, (EntityId{1, 3101, 0}));
    EXPECT_EQ(re.receiving_id, (EntityId{0xFFFF, 0xFFFF, 0xFFFF}));
    EXPECT_EQ(re.request_id, 42U);
    EXPECT_EQ(encoded(re), bytes) << name;
  }
}

}  // namespace
}  // namespace aerie::dis
