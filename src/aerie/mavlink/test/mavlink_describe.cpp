// Prints the codec's message table and constants as JSON, for test/check_mappings.cjs to
// compare with the npm package mavlink-mappings (an independent reading of common.xml).
#include <array>
#include <cstdint>
#include <iostream>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "aerie/mavlink/codec.hpp"
#include "aerie/mavlink/messages.hpp"

namespace {

using namespace aerie::mavlink;
using nlohmann::json;

template <class T>
std::string type_name() {
  if constexpr (std::is_same_v<T, char>) return "char";
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "uint8_t";
  if constexpr (std::is_same_v<T, std::int8_t>) return "int8_t";
  if constexpr (std::is_same_v<T, std::uint16_t>) return "uint16_t";
  if constexpr (std::is_same_v<T, std::int16_t>) return "int16_t";
  if constexpr (std::is_same_v<T, std::uint32_t>) return "uint32_t";
  if constexpr (std::is_same_v<T, std::int32_t>) return "int32_t";
  if constexpr (std::is_same_v<T, std::uint64_t>) return "uint64_t";
  if constexpr (std::is_same_v<T, std::int64_t>) return "int64_t";
  return "?";
}

template <class T>
struct ArrayOf {
  using Element = T;
  static constexpr std::size_t kCount = 0;
};
template <class T, std::size_t N>
struct ArrayOf<std::array<T, N>> {
  using Element = T;
  static constexpr std::size_t kCount = N;
};

template <class M>
json describe() {
  json fields = json::array();
  std::size_t offset = 0;
  M message{};
  M::fields(message, [&](std::string_view name, const auto& field) {
    using Field = std::remove_cvref_t<decltype(field)>;
    using Array = ArrayOf<Field>;
    fields.push_back({{"name", name},
                      {"type", type_name<typename Array::Element>()},
                      {"array_length", Array::kCount},
                      {"offset", offset},
                      {"extension", offset >= M::kBaseLength}});
    offset += sizeof(field);
  });
  return {{"id", M::kId},
          {"name", M::kName},
          {"crc_extra", M::kCrcExtra},
          {"base_length", M::kBaseLength},
          {"length", M::kLength},
          {"fields", fields}};
}

template <class... M>
json describe_all(MessageList<M...> /*unused*/) {
  return json::array({describe<M>()...});
}

json constants() {
  json out = json::array();
  const auto add = [&out](const char* module, const char* enumeration, const char* name,
                          std::uint64_t value) {
    out.push_back({{"module", module}, {"enum", enumeration}, {"name", name}, {"value", value}});
  };
  add("minimal", "MavType", "GENERIC", mav_type::kGeneric);
  add("minimal", "MavType", "FIXED_WING", mav_type::kFixedWing);
  add("minimal", "MavType", "QUADROTOR", mav_type::kQuadrotor);
  add("minimal", "MavType", "GCS", mav_type::kGcs);
  add("minimal", "MavAutopilot", "GENERIC", mav_autopilot::kGeneric);
  add("minimal", "MavAutopilot", "INVALID", mav_autopilot::kInvalid);
  add("minimal", "MavAutopilot", "PX4", mav_autopilot::kPx4);
  add("minimal", "MavState", "UNINIT", mav_state::kUninit);
  add("minimal", "MavState", "BOOT", mav_state::kBoot);
  add("minimal", "MavState", "CALIBRATING", mav_state::kCalibrating);
  add("minimal", "MavState", "STANDBY", mav_state::kStandby);
  add("minimal", "MavState", "ACTIVE", mav_state::kActive);
  add("minimal", "MavState", "CRITICAL", mav_state::kCritical);
  add("minimal", "MavModeFlag", "CUSTOM_MODE_ENABLED", mav_mode_flag::kCustomModeEnabled);
  add("minimal", "MavModeFlag", "TEST_ENABLED", mav_mode_flag::kTestEnabled);
  add("minimal", "MavModeFlag", "AUTO_ENABLED", mav_mode_flag::kAutoEnabled);
  add("minimal", "MavModeFlag", "GUIDED_ENABLED", mav_mode_flag::kGuidedEnabled);
  add("minimal", "MavModeFlag", "STABILIZE_ENABLED", mav_mode_flag::kStabilizeEnabled);
  add("minimal", "MavModeFlag", "HIL_ENABLED", mav_mode_flag::kHilEnabled);
  add("minimal", "MavModeFlag", "MANUAL_INPUT_ENABLED", mav_mode_flag::kManualInputEnabled);
  add("minimal", "MavModeFlag", "SAFETY_ARMED", mav_mode_flag::kSafetyArmed);
  add("common", "MavCmd", "NAV_WAYPOINT", mav_cmd::kNavWaypoint);
  add("common", "MavCmd", "NAV_LOITER_UNLIM", mav_cmd::kNavLoiterUnlim);
  add("common", "MavCmd", "NAV_RETURN_TO_LAUNCH", mav_cmd::kNavReturnToLaunch);
  add("common", "MavCmd", "NAV_LAND", mav_cmd::kNavLand);
  add("common", "MavCmd", "NAV_TAKEOFF", mav_cmd::kNavTakeoff);
  add("common", "MavCmd", "DO_SET_MODE", mav_cmd::kDoSetMode);
  add("common", "MavCmd", "DO_CHANGE_SPEED", mav_cmd::kDoChangeSpeed);
  add("common", "MavCmd", "DO_REPOSITION", mav_cmd::kDoReposition);
  add("common", "MavCmd", "COMPONENT_ARM_DISARM", mav_cmd::kComponentArmDisarm);
  add("common", "MavCmd", "SET_MESSAGE_INTERVAL", mav_cmd::kSetMessageInterval);
  add("common", "MavCmd", "REQUEST_MESSAGE", mav_cmd::kRequestMessage);
  add("common", "MavResult", "ACCEPTED", mav_result::kAccepted);
  add("common", "MavResult", "TEMPORARILY_REJECTED", mav_result::kTemporarilyRejected);
  add("common", "MavResult", "DENIED", mav_result::kDenied);
  add("common", "MavResult", "UNSUPPORTED", mav_result::kUnsupported);
  add("common", "MavResult", "FAILED", mav_result::kFailed);
  add("common", "MavResult", "IN_PROGRESS", mav_result::kInProgress);
  add("common", "MavFrame", "GLOBAL", mav_frame::kGlobal);
  add("common", "MavFrame", "LOCAL_NED", mav_frame::kLocalNed);
  add("common", "MavFrame", "MISSION", mav_frame::kMission);
  add("common", "MavFrame", "GLOBAL_RELATIVE_ALT", mav_frame::kGlobalRelativeAlt);
  add("common", "MavFrame", "GLOBAL_INT", mav_frame::kGlobalInt);
  add("common", "MavFrame", "GLOBAL_RELATIVE_ALT_INT", mav_frame::kGlobalRelativeAltInt);
  add("common", "MavMissionResult", "ACCEPTED", mav_mission_result::kAccepted);
  add("common", "MavMissionResult", "ERROR", mav_mission_result::kError);
  add("common", "MavMissionResult", "UNSUPPORTED_FRAME", mav_mission_result::kUnsupportedFrame);
  add("common", "MavMissionResult", "UNSUPPORTED", mav_mission_result::kUnsupported);
  add("common", "MavMissionResult", "NO_SPACE", mav_mission_result::kNoSpace);
  add("common", "MavMissionResult", "INVALID", mav_mission_result::kInvalid);
  add("common", "MavMissionResult", "INVALID_SEQUENCE", mav_mission_result::kInvalidSequence);
  add("common", "MavMissionResult", "DENIED", mav_mission_result::kDenied);
  add("common", "MavMissionResult", "OPERATION_CANCELLED", mav_mission_result::kOperationCancelled);
  add("common", "MavMissionType", "MISSION", mav_mission_type::kMission);
  add("common", "MavMissionType", "FENCE", mav_mission_type::kFence);
  add("common", "MavMissionType", "RALLY", mav_mission_type::kRally);
  add("common", "MavMissionType", "ALL", mav_mission_type::kAll);
  add("common", "MavSeverity", "EMERGENCY", mav_severity::kEmergency);
  add("common", "MavSeverity", "ALERT", mav_severity::kAlert);
  add("common", "MavSeverity", "CRITICAL", mav_severity::kCritical);
  add("common", "MavSeverity", "ERROR", mav_severity::kError);
  add("common", "MavSeverity", "WARNING", mav_severity::kWarning);
  add("common", "MavSeverity", "NOTICE", mav_severity::kNotice);
  add("common", "MavSeverity", "INFO", mav_severity::kInfo);
  add("common", "MavSeverity", "DEBUG", mav_severity::kDebug);
  add("common", "MavParamType", "UINT8", mav_param_type::kUint8);
  add("common", "MavParamType", "INT8", mav_param_type::kInt8);
  add("common", "MavParamType", "UINT16", mav_param_type::kUint16);
  add("common", "MavParamType", "INT16", mav_param_type::kInt16);
  add("common", "MavParamType", "UINT32", mav_param_type::kUint32);
  add("common", "MavParamType", "INT32", mav_param_type::kInt32);
  add("common", "MavParamType", "REAL32", mav_param_type::kReal32);
  add("common", "PositionTargetTypemask", "X_IGNORE", position_target_typemask::kXIgnore);
  add("common", "PositionTargetTypemask", "Y_IGNORE", position_target_typemask::kYIgnore);
  add("common", "PositionTargetTypemask", "Z_IGNORE", position_target_typemask::kZIgnore);
  add("common", "PositionTargetTypemask", "VX_IGNORE", position_target_typemask::kVxIgnore);
  add("common", "PositionTargetTypemask", "VY_IGNORE", position_target_typemask::kVyIgnore);
  add("common", "PositionTargetTypemask", "VZ_IGNORE", position_target_typemask::kVzIgnore);
  add("common", "PositionTargetTypemask", "AX_IGNORE", position_target_typemask::kAxIgnore);
  add("common", "PositionTargetTypemask", "AY_IGNORE", position_target_typemask::kAyIgnore);
  add("common", "PositionTargetTypemask", "AZ_IGNORE", position_target_typemask::kAzIgnore);
  add("common", "PositionTargetTypemask", "FORCE_SET", position_target_typemask::kForceSet);
  add("common", "PositionTargetTypemask", "YAW_IGNORE", position_target_typemask::kYawIgnore);
  add("common", "PositionTargetTypemask", "YAW_RATE_IGNORE",
      position_target_typemask::kYawRateIgnore);
  return out;
}

}  // namespace

int main() {
  // The codec's runtime table (what the parser checks frames by) next to the structs' facts.
  json table = json::array();
  for (const MessageInfo& info : all_messages()) {
    table.push_back({{"id", info.id},
                     {"name", info.name},
                     {"crc_extra", info.crc_extra},
                     {"base_length", info.base_length},
                     {"length", info.length}});
  }
  json known = json::array();
  for (const MessageInfo& info : known_messages()) {
    known.push_back({{"id", info.id},
                     {"name", info.name},
                     {"crc_extra", info.crc_extra},
                     {"base_length", info.base_length},
                     {"length", info.length}});
  }
  const json out = {{"messages", describe_all(AllMessages{})},
                    {"table", table},
                    {"known", known},
                    {"constants", constants()}};
  std::cout << out.dump(1) << '\n';
  return 0;
}
