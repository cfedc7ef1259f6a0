#pragma once
// IEEE 1278.1 DIS PDUs: the header, the Entity State PDU and the Remove Entity PDU, encoded
// big-endian with their exact standard sizes.
//
// Contract:
// - encode() writes into the caller's buffer, never allocates, and returns the bytes written;
//   it returns 0 (writing nothing useful) when the buffer is too small or a value does not fit
//   its wire type (a float32 field that is not finite once rounded), so it never emits a PDU
//   that decode() would refuse. The header's pdu_type, protocol_family and length are written
//   from the PDU kind, whatever the struct holds; protocol version 6 writes padding where 7
//   writes the PDU status byte.
// - decode() accepts any bytes and never reads outside them: it gives the PDU, or an error
//   saying why not (truncated, length field, version, PDU type, non-finite number). Bytes past
//   the header's length field are ignored (a datagram may carry more than one PDU).
// - Float32 wire fields are held as doubles here and rounded to float32 on encode.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "aerie/base/vec3.hpp"

namespace aerie::dis {

inline constexpr std::size_t kHeaderSize = 12;
inline constexpr std::size_t kEntityStateSize = 144;  // with no articulation parameters
inline constexpr std::size_t kArticulationParameterSize = 16;
inline constexpr std::size_t kRemoveEntitySize = 28;  // 224 bits in 1278.1 (5.2.6.2)
inline constexpr std::size_t kMarkingLength = 11;

inline constexpr std::uint8_t kProtocolVersion6 = 6;  // IEEE 1278.1-1995
inline constexpr std::uint8_t kProtocolVersion7 = 7;  // IEEE 1278.1-2012

enum class PduType : std::uint8_t { kEntityState = 1, kRemoveEntity = 12 };
enum class ProtocolFamily : std::uint8_t { kEntityInformation = 1, kSimulationManagement = 5 };

struct PduHeader {
  std::uint8_t protocol_version = kProtocolVersion7;
  std::uint8_t exercise_id = 1;
  std::uint8_t pdu_type = 0;         // set by encode from the PDU kind
  std::uint8_t protocol_family = 0;  // set by encode from the PDU kind
  std::uint32_t timestamp = 0;       // DIS time units, bit 0 = absolute; passed through raw
  std::uint16_t length_bytes = 0;    // set by encode; the whole PDU including this header
  std::uint8_t pdu_status = 0;       // v7 only; v6 has padding there (decoded as 0)
  friend bool operator==(const PduHeader&, const PduHeader&) = default;
};

struct EntityId {
  std::uint16_t site = 0;
  std::uint16_t application = 0;
  std::uint16_t entity = 0;
  friend bool operator==(const EntityId&, const EntityId&) = default;
};

struct EntityType {
  std::uint8_t kind = 0;
  std::uint8_t domain = 0;
  std::uint16_t country = 0;
  std::uint8_t category = 0;
  std::uint8_t subcategory = 0;
  std::uint8_t specific = 0;
  std::uint8_t extra = 0;
  friend bool operator==(const EntityType&, const EntityType&) = default;
};

// Body orientation relative to ECEF, 3-2-1 (z-y-x) order: see orientation.hpp.
struct EulerAngles {
  double psi_rad = 0.0;
  double theta_rad = 0.0;
  double phi_rad = 0.0;
  friend bool operator==(const EulerAngles&, const EulerAngles&) = default;
};

struct DeadReckoning {
  std::uint8_t algorithm = 5;  // DRM_FVW (5 in 1278.1 table E.1; 4 is DRM_RVW): the default
  std::array<std::uint8_t, 15> other_parameters{};
  Vec3 linear_acceleration_mps2{};     // float32 on the wire
  Vec3 angular_velocity_body_rad_s{};  // float32 on the wire
  friend bool operator==(const DeadReckoning&, const DeadReckoning&) = default;
};

struct Marking {
  std::uint8_t character_set = 1;                 // 1 = ASCII
  std::array<char, kMarkingLength> characters{};  // zero-padded, not zero-terminated
  friend bool operator==(const Marking&, const Marking&) = default;
};
// The first 11 characters of text, zero-padded, ASCII character set.
Marking make_marking(std::string_view text);
// The characters up to the first zero.
std::string_view marking_text(const Marking& m);

struct EntityStatePdu {
  PduHeader header{};
  EntityId entity_id{};
  std::uint8_t force_id = 0;
  // As decoded from the wire; encode always writes 0 and no parameters, and decode skips
  // 16 bytes for each one announced.
  std::uint8_t articulation_parameter_count = 0;
  EntityType entity_type{};
  EntityType alternative_entity_type{};
  Vec3 linear_velocity_ecef_mps{};  // float32 on the wire
  Vec3 location_ecef_m{};           // float64 on the wire, WGS84 geocentric
  EulerAngles orientation{};        // float32 on the wire
  std::uint32_t appearance = 0;
  DeadReckoning dead_reckoning{};
  Marking marking{};
  std::uint32_t capabilities = 0;
  friend bool operator==(const EntityStatePdu&, const EntityStatePdu&) = default;
};

struct RemoveEntityPdu {
  PduHeader header{};
  EntityId originating_id{};
  EntityId receiving_id{};
  std::uint32_t request_id = 0;
  friend bool operator==(const RemoveEntityPdu&, const RemoveEntityPdu&) = default;
};

using Pdu = std::variant<EntityStatePdu, RemoveEntityPdu>;

// Either a PDU or an error (one line), never both.
struct DecodeResult {
  std::optional<Pdu> pdu;
  std::string error;
  explicit operator bool() const { return pdu.has_value(); }
};

std::size_t encode(const EntityStatePdu& pdu, std::span<std::uint8_t> out);
std::size_t encode(const RemoveEntityPdu& pdu, std::span<std::uint8_t> out);
std::size_t encode(const Pdu& pdu, std::span<std::uint8_t> out);

DecodeResult decode(std::span<const std::uint8_t> data);

}  // namespace aerie::dis
