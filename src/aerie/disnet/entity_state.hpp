#pragma once
// What aerie puts in its DIS PDUs for one player: entity id, force, type, marking,
// appearance, location, velocity, orientation and dead-reckoning parameters, from the
// player's published state. Pure functions; dis_net_io.hpp sends what they build.
//
// Choices (docs/dis.md, "DIS output"):
//   force id     Side blue 1 Friendly, red 2 Opposing, white 3 Neutral; yellow, cyan and
//                gray 0 Other (OpenEaagles's NIB does the same)
//   marking      the player's label in the scenario (`north1:`), else its type and id
//                ("Rascal-101"), ASCII, at most 11 characters, the id kept whole
//   appearance   air platform: bit 22 power plant on while alive; a player that is not
//                alive is damage 3 (destroyed, bits 3-4) with the power plant off
//   timestamp    relative DIS time (bit 0 = 0): simulation time past the hour in units of
//                3600 s / 2^31

#include <cstdint>
#include <string>
#include <string_view>

#include "aerie/core/snapshot.hpp"
#include "aerie/dis/pdu.hpp"
#include "aerie/disnet/dead_reckoning.hpp"

namespace aerie::disnet {

// What is the same for every PDU a DisNetIO sends.
struct EntitySettings {
  std::uint8_t protocol_version = dis::kProtocolVersion7;
  std::uint8_t exercise_id = 1;
  std::uint16_t site_id = 1;
  std::uint16_t application_id = 1;
  dis::EntityType entity_type{};
  DrAlgorithm dead_reckoning = DrAlgorithm::Fvw;
};

inline constexpr std::uint8_t kForceOther = 0;
inline constexpr std::uint8_t kForceFriendly = 1;
inline constexpr std::uint8_t kForceOpposing = 2;
inline constexpr std::uint8_t kForceNeutral = 3;
std::uint8_t force_id(core::Side side);

inline constexpr std::uint32_t kAppearanceDestroyed = 3U << 3U;      // damage: destroyed
inline constexpr std::uint32_t kAppearancePowerPlantOn = 1U << 22U;  // air platform
std::uint32_t appearance(const core::PlayerState& state);

// The marking text (see the file comment): `label` if not empty, else "<type>-<id>".
std::string marking_text(std::string_view label, std::string_view type, std::uint32_t id);

// DIS relative timestamp for a simulation time.
std::uint32_t dis_timestamp(double time_s);
// DIS absolute timestamp (bit 0 = 1) for a UTC time in seconds since 1970.
std::uint32_t dis_absolute_timestamp(double utc_s);
// The seconds past the hour a timestamp of either kind says.
double dis_timestamp_past_hour_s(std::uint32_t timestamp);

// Location, velocity and orientation in ECEF from the published state (rates left zero).
Kinematics kinematics_of(const core::PlayerState& state);

// The Entity State PDU of a player, with the rates of `k` as dead-reckoning parameters.
dis::EntityStatePdu entity_state_pdu(const EntitySettings& settings, const core::PlayerState& state,
                                     const Kinematics& k, std::string_view marking);

// The Remove Entity PDU for `entity`: from the application (site, application, 0) to it.
dis::RemoveEntityPdu remove_entity_pdu(const EntitySettings& settings, std::uint16_t entity,
                                       std::uint32_t request_id, double time_s);

// The state a receiver decodes from `pdu` at `time_s` (float32 values as on the wire): what
// the sender dead-reckons from.
Kinematics as_received(const dis::EntityStatePdu& pdu, double time_s);

}  // namespace aerie::disnet
