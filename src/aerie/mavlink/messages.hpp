#pragma once
// MAVLink messages of the common set that aerie speaks, one struct each, with the facts of
// common.xml as of 2025-08 (id, CRC_EXTRA, payload lengths) and the fields in wire order: MAVLink
// sorts the base fields by type size (largest first, stable) and appends the extension fields in
// declaration order. A test compares every fact here with the npm package mavlink-mappings.
// Extensions newer than a peer's common.xml are harmless: it does not send them (we read
// zeros) and ignores them when we do.
//
// Each struct's static fields(m, f) calls f(name, member) for every field in wire order; the
// codec (codec.hpp) encodes and decodes through it, so the order is written once. Fields at
// or past kBaseLength bytes are extensions: v1 frames do not carry them, and a v2 frame that
// ends before them decodes them as zero. Units are those of common.xml, noted where not obvious.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace aerie::mavlink {

// ---------------------------------------------------------------------------------------------
// Constants of common.xml / minimal.xml the simulator and the autopilot stand-in use.

namespace mav_type {
inline constexpr std::uint8_t kGeneric = 0;
inline constexpr std::uint8_t kFixedWing = 1;
inline constexpr std::uint8_t kQuadrotor = 2;
inline constexpr std::uint8_t kGcs = 6;
}  // namespace mav_type

namespace mav_autopilot {
inline constexpr std::uint8_t kGeneric = 0;
inline constexpr std::uint8_t kInvalid = 8;  // not a flight controller (a GCS, a simulator)
inline constexpr std::uint8_t kPx4 = 12;
}  // namespace mav_autopilot

namespace mav_state {
inline constexpr std::uint8_t kUninit = 0;
inline constexpr std::uint8_t kBoot = 1;
inline constexpr std::uint8_t kCalibrating = 2;
inline constexpr std::uint8_t kStandby = 3;
inline constexpr std::uint8_t kActive = 4;
inline constexpr std::uint8_t kCritical = 5;
}  // namespace mav_state

// HEARTBEAT.base_mode / SET_MODE.base_mode bits (MAV_MODE_FLAG).
namespace mav_mode_flag {
inline constexpr std::uint8_t kCustomModeEnabled = 1;
inline constexpr std::uint8_t kTestEnabled = 2;
inline constexpr std::uint8_t kAutoEnabled = 4;
inline constexpr std::uint8_t kGuidedEnabled = 8;
inline constexpr std::uint8_t kStabilizeEnabled = 16;
inline constexpr std::uint8_t kHilEnabled = 32;
inline constexpr std::uint8_t kManualInputEnabled = 64;
inline constexpr std::uint8_t kSafetyArmed = 128;
}  // namespace mav_mode_flag

namespace mav_cmd {
inline constexpr std::uint16_t kNavWaypoint = 16;
inline constexpr std::uint16_t kNavLoiterUnlim = 17;
inline constexpr std::uint16_t kNavReturnToLaunch = 20;
inline constexpr std::uint16_t kNavLand = 21;
inline constexpr std::uint16_t kNavTakeoff = 22;
inline constexpr std::uint16_t kDoSetMode = 176;
inline constexpr std::uint16_t kDoChangeSpeed = 178;
inline constexpr std::uint16_t kDoReposition = 192;
inline constexpr std::uint16_t kComponentArmDisarm = 400;
inline constexpr std::uint16_t kSetMessageInterval = 511;
inline constexpr std::uint16_t kRequestMessage = 512;
}  // namespace mav_cmd

namespace mav_result {
inline constexpr std::uint8_t kAccepted = 0;
inline constexpr std::uint8_t kTemporarilyRejected = 1;
inline constexpr std::uint8_t kDenied = 2;
inline constexpr std::uint8_t kUnsupported = 3;
inline constexpr std::uint8_t kFailed = 4;
inline constexpr std::uint8_t kInProgress = 5;
}  // namespace mav_result

namespace mav_frame {
inline constexpr std::uint8_t kGlobal = 0;
inline constexpr std::uint8_t kLocalNed = 1;
inline constexpr std::uint8_t kMission = 2;
inline constexpr std::uint8_t kGlobalRelativeAlt = 3;
inline constexpr std::uint8_t kGlobalInt = 5;
inline constexpr std::uint8_t kGlobalRelativeAltInt = 6;
}  // namespace mav_frame

// MISSION_ACK.type (MAV_MISSION_RESULT).
namespace mav_mission_result {
inline constexpr std::uint8_t kAccepted = 0;
inline constexpr std::uint8_t kError = 1;
inline constexpr std::uint8_t kUnsupportedFrame = 2;
inline constexpr std::uint8_t kUnsupported = 3;
inline constexpr std::uint8_t kNoSpace = 4;
inline constexpr std::uint8_t kInvalid = 5;
inline constexpr std::uint8_t kInvalidSequence = 13;
inline constexpr std::uint8_t kDenied = 14;
inline constexpr std::uint8_t kOperationCancelled = 15;
}  // namespace mav_mission_result

namespace mav_mission_type {
inline constexpr std::uint8_t kMission = 0;
inline constexpr std::uint8_t kFence = 1;
inline constexpr std::uint8_t kRally = 2;
inline constexpr std::uint8_t kAll = 255;
}  // namespace mav_mission_type

namespace mav_severity {
inline constexpr std::uint8_t kEmergency = 0;
inline constexpr std::uint8_t kAlert = 1;
inline constexpr std::uint8_t kCritical = 2;
inline constexpr std::uint8_t kError = 3;
inline constexpr std::uint8_t kWarning = 4;
inline constexpr std::uint8_t kNotice = 5;
inline constexpr std::uint8_t kInfo = 6;
inline constexpr std::uint8_t kDebug = 7;
}  // namespace mav_severity

// PARAM_VALUE.param_type / PARAM_SET.param_type (MAV_PARAM_TYPE).
namespace mav_param_type {
inline constexpr std::uint8_t kUint8 = 1;
inline constexpr std::uint8_t kInt8 = 2;
inline constexpr std::uint8_t kUint16 = 3;
inline constexpr std::uint8_t kInt16 = 4;
inline constexpr std::uint8_t kUint32 = 5;
inline constexpr std::uint8_t kInt32 = 6;
inline constexpr std::uint8_t kReal32 = 9;
}  // namespace mav_param_type

// SET_POSITION_TARGET_*.type_mask bits (POSITION_TARGET_TYPEMASK): a set bit ignores the field.
namespace position_target_typemask {
inline constexpr std::uint16_t kXIgnore = 1;
inline constexpr std::uint16_t kYIgnore = 2;
inline constexpr std::uint16_t kZIgnore = 4;
inline constexpr std::uint16_t kVxIgnore = 8;
inline constexpr std::uint16_t kVyIgnore = 16;
inline constexpr std::uint16_t kVzIgnore = 32;
inline constexpr std::uint16_t kAxIgnore = 64;
inline constexpr std::uint16_t kAyIgnore = 128;
inline constexpr std::uint16_t kAzIgnore = 256;
inline constexpr std::uint16_t kForceSet = 512;
inline constexpr std::uint16_t kYawIgnore = 1024;
inline constexpr std::uint16_t kYawRateIgnore = 2048;
}  // namespace position_target_typemask

// HIL_SENSOR.fields_updated bits (HIL_SENSOR_UPDATED_FLAGS).
namespace hil_sensor_updated {
inline constexpr std::uint32_t kXacc = 1U << 0;
inline constexpr std::uint32_t kYacc = 1U << 1;
inline constexpr std::uint32_t kZacc = 1U << 2;
inline constexpr std::uint32_t kXgyro = 1U << 3;
inline constexpr std::uint32_t kYgyro = 1U << 4;
inline constexpr std::uint32_t kZgyro = 1U << 5;
inline constexpr std::uint32_t kXmag = 1U << 6;
inline constexpr std::uint32_t kYmag = 1U << 7;
inline constexpr std::uint32_t kZmag = 1U << 8;
inline constexpr std::uint32_t kAbsPressure = 1U << 9;
inline constexpr std::uint32_t kDiffPressure = 1U << 10;
inline constexpr std::uint32_t kPressureAlt = 1U << 11;
inline constexpr std::uint32_t kTemperature = 1U << 12;
inline constexpr std::uint32_t kReset = 1U << 31;
inline constexpr std::uint32_t kAccel = kXacc | kYacc | kZacc;
inline constexpr std::uint32_t kGyro = kXgyro | kYgyro | kZgyro;
inline constexpr std::uint32_t kMag = kXmag | kYmag | kZmag;
inline constexpr std::uint32_t kBaro = kAbsPressure | kPressureAlt | kTemperature;
}  // namespace hil_sensor_updated

// HIL_ACTUATOR_CONTROLS.flags bits (HIL_ACTUATOR_CONTROLS_FLAGS).
inline constexpr std::uint64_t kHilActuatorFlagLockstep = 1;

// PX4's custom_mode: main mode in bits 16-23, sub mode in bits 24-31 (PX4's px4_custom_mode.h).
namespace px4 {
inline constexpr std::uint8_t kMainManual = 1;
inline constexpr std::uint8_t kMainAltctl = 2;
inline constexpr std::uint8_t kMainPosctl = 3;
inline constexpr std::uint8_t kMainAuto = 4;
inline constexpr std::uint8_t kMainAcro = 5;
inline constexpr std::uint8_t kMainOffboard = 6;
inline constexpr std::uint8_t kMainStabilized = 7;
inline constexpr std::uint8_t kSubAutoReady = 1;
inline constexpr std::uint8_t kSubAutoTakeoff = 2;
inline constexpr std::uint8_t kSubAutoLoiter = 3;  // "Hold"
inline constexpr std::uint8_t kSubAutoMission = 4;
inline constexpr std::uint8_t kSubAutoRtl = 5;
inline constexpr std::uint8_t kSubAutoLand = 6;

constexpr std::uint32_t custom_mode(std::uint8_t main_mode, std::uint8_t sub_mode = 0) {
  return (std::uint32_t{main_mode} << 16) | (std::uint32_t{sub_mode} << 24);
}
constexpr std::uint8_t main_mode(std::uint32_t custom_mode) {
  return static_cast<std::uint8_t>((custom_mode >> 16) & 0xFFU);
}
constexpr std::uint8_t sub_mode(std::uint32_t custom_mode) {
  return static_cast<std::uint8_t>((custom_mode >> 24) & 0xFFU);
}
}  // namespace px4

// A char[N] field: text up to the first NUL (a full field has none).
template <std::size_t N>
std::string_view text_of(const std::array<char, N>& field) {
  std::size_t length = 0;
  while (length < N && field[length] != '\0') ++length;
  return {field.data(), length};
}
// Sets a char[N] field, cutting the text at N bytes and NUL-padding the rest.
template <std::size_t N>
void set_text(std::array<char, N>& field, std::string_view text) {
  field.fill('\0');
  for (std::size_t i = 0; i < N && i < text.size(); ++i) field[i] = text[i];
}

// ---------------------------------------------------------------------------------------------
// Messages, by id.

struct Heartbeat {
  static constexpr std::uint32_t kId = 0;
  static constexpr std::string_view kName = "HEARTBEAT";
  static constexpr std::uint8_t kCrcExtra = 50;
  static constexpr std::size_t kBaseLength = 9;
  static constexpr std::size_t kLength = 9;
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0;
  std::uint8_t autopilot = 0;
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 0;
  std::uint8_t mavlink_version = 3;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("custom_mode", m.custom_mode);
    f("type", m.type);
    f("autopilot", m.autopilot);
    f("base_mode", m.base_mode);
    f("system_status", m.system_status);
    f("mavlink_version", m.mavlink_version);
  }
};

struct SysStatus {
  static constexpr std::uint32_t kId = 1;
  static constexpr std::string_view kName = "SYS_STATUS";
  static constexpr std::uint8_t kCrcExtra = 124;
  static constexpr std::size_t kBaseLength = 31;
  static constexpr std::size_t kLength = 43;
  std::uint32_t onboard_control_sensors_present = 0;
  std::uint32_t onboard_control_sensors_enabled = 0;
  std::uint32_t onboard_control_sensors_health = 0;
  std::uint16_t load = 0;             // d%
  std::uint16_t voltage_battery = 0;  // mV
  std::int16_t current_battery = 0;   // cA, -1 unknown
  std::uint16_t drop_rate_comm = 0;   // c%
  std::uint16_t errors_comm = 0;
  std::uint16_t errors_count1 = 0;
  std::uint16_t errors_count2 = 0;
  std::uint16_t errors_count3 = 0;
  std::uint16_t errors_count4 = 0;
  std::int8_t battery_remaining = 0;                           // %, -1 unknown
  std::uint32_t onboard_control_sensors_present_extended = 0;  // extension
  std::uint32_t onboard_control_sensors_enabled_extended = 0;  // extension
  std::uint32_t onboard_control_sensors_health_extended = 0;   // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("onboard_control_sensors_present", m.onboard_control_sensors_present);
    f("onboard_control_sensors_enabled", m.onboard_control_sensors_enabled);
    f("onboard_control_sensors_health", m.onboard_control_sensors_health);
    f("load", m.load);
    f("voltage_battery", m.voltage_battery);
    f("current_battery", m.current_battery);
    f("drop_rate_comm", m.drop_rate_comm);
    f("errors_comm", m.errors_comm);
    f("errors_count1", m.errors_count1);
    f("errors_count2", m.errors_count2);
    f("errors_count3", m.errors_count3);
    f("errors_count4", m.errors_count4);
    f("battery_remaining", m.battery_remaining);
    f("onboard_control_sensors_present_extended", m.onboard_control_sensors_present_extended);
    f("onboard_control_sensors_enabled_extended", m.onboard_control_sensors_enabled_extended);
    f("onboard_control_sensors_health_extended", m.onboard_control_sensors_health_extended);
  }
};

struct SystemTime {
  static constexpr std::uint32_t kId = 2;
  static constexpr std::string_view kName = "SYSTEM_TIME";
  static constexpr std::uint8_t kCrcExtra = 137;
  static constexpr std::size_t kBaseLength = 12;
  static constexpr std::size_t kLength = 12;
  std::uint64_t time_unix_usec = 0;
  std::uint32_t time_boot_ms = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_unix_usec", m.time_unix_usec);
    f("time_boot_ms", m.time_boot_ms);
  }
};

struct SetMode {
  static constexpr std::uint32_t kId = 11;
  static constexpr std::string_view kName = "SET_MODE";
  static constexpr std::uint8_t kCrcExtra = 89;
  static constexpr std::size_t kBaseLength = 6;
  static constexpr std::size_t kLength = 6;
  std::uint32_t custom_mode = 0;
  std::uint8_t target_system = 0;
  std::uint8_t base_mode = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("custom_mode", m.custom_mode);
    f("target_system", m.target_system);
    f("base_mode", m.base_mode);
  }
};

struct ParamRequestRead {
  static constexpr std::uint32_t kId = 20;
  static constexpr std::string_view kName = "PARAM_REQUEST_READ";
  static constexpr std::uint8_t kCrcExtra = 214;
  static constexpr std::size_t kBaseLength = 20;
  static constexpr std::size_t kLength = 20;
  std::int16_t param_index = -1;  // -1: use param_id
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::array<char, 16> param_id{};
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("param_index", m.param_index);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("param_id", m.param_id);
  }
};

struct ParamValue {
  static constexpr std::uint32_t kId = 22;
  static constexpr std::string_view kName = "PARAM_VALUE";
  static constexpr std::uint8_t kCrcExtra = 220;
  static constexpr std::size_t kBaseLength = 25;
  static constexpr std::size_t kLength = 25;
  float param_value = 0;
  std::uint16_t param_count = 0;
  std::uint16_t param_index = 0;
  std::array<char, 16> param_id{};
  std::uint8_t param_type = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("param_value", m.param_value);
    f("param_count", m.param_count);
    f("param_index", m.param_index);
    f("param_id", m.param_id);
    f("param_type", m.param_type);
  }
};

struct ParamSet {
  static constexpr std::uint32_t kId = 23;
  static constexpr std::string_view kName = "PARAM_SET";
  static constexpr std::uint8_t kCrcExtra = 168;
  static constexpr std::size_t kBaseLength = 23;
  static constexpr std::size_t kLength = 23;
  float param_value = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::array<char, 16> param_id{};
  std::uint8_t param_type = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("param_value", m.param_value);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("param_id", m.param_id);
    f("param_type", m.param_type);
  }
};

struct Attitude {
  static constexpr std::uint32_t kId = 30;
  static constexpr std::string_view kName = "ATTITUDE";
  static constexpr std::uint8_t kCrcExtra = 39;
  static constexpr std::size_t kBaseLength = 28;
  static constexpr std::size_t kLength = 28;
  std::uint32_t time_boot_ms = 0;
  float roll = 0;  // rad
  float pitch = 0;
  float yaw = 0;
  float rollspeed = 0;  // rad/s
  float pitchspeed = 0;
  float yawspeed = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_boot_ms", m.time_boot_ms);
    f("roll", m.roll);
    f("pitch", m.pitch);
    f("yaw", m.yaw);
    f("rollspeed", m.rollspeed);
    f("pitchspeed", m.pitchspeed);
    f("yawspeed", m.yawspeed);
  }
};

struct GlobalPositionInt {
  static constexpr std::uint32_t kId = 33;
  static constexpr std::string_view kName = "GLOBAL_POSITION_INT";
  static constexpr std::uint8_t kCrcExtra = 104;
  static constexpr std::size_t kBaseLength = 28;
  static constexpr std::size_t kLength = 28;
  std::uint32_t time_boot_ms = 0;
  std::int32_t lat = 0;           // degE7
  std::int32_t lon = 0;           // degE7
  std::int32_t alt = 0;           // mm above MSL
  std::int32_t relative_alt = 0;  // mm above home
  std::int16_t vx = 0;            // cm/s north
  std::int16_t vy = 0;            // cm/s east
  std::int16_t vz = 0;            // cm/s down
  std::uint16_t hdg = 0;          // cdeg, 65535 unknown
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_boot_ms", m.time_boot_ms);
    f("lat", m.lat);
    f("lon", m.lon);
    f("alt", m.alt);
    f("relative_alt", m.relative_alt);
    f("vx", m.vx);
    f("vy", m.vy);
    f("vz", m.vz);
    f("hdg", m.hdg);
  }
};

struct MissionItem {
  static constexpr std::uint32_t kId = 39;
  static constexpr std::string_view kName = "MISSION_ITEM";
  static constexpr std::uint8_t kCrcExtra = 254;
  static constexpr std::size_t kBaseLength = 37;
  static constexpr std::size_t kLength = 38;
  float param1 = 0;
  float param2 = 0;
  float param3 = 0;
  float param4 = 0;
  float x = 0;
  float y = 0;
  float z = 0;
  std::uint16_t seq = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t frame = 0;
  std::uint8_t current = 0;
  std::uint8_t autocontinue = 0;
  std::uint8_t mission_type = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("param1", m.param1);
    f("param2", m.param2);
    f("param3", m.param3);
    f("param4", m.param4);
    f("x", m.x);
    f("y", m.y);
    f("z", m.z);
    f("seq", m.seq);
    f("command", m.command);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("frame", m.frame);
    f("current", m.current);
    f("autocontinue", m.autocontinue);
    f("mission_type", m.mission_type);
  }
};

struct MissionRequest {
  static constexpr std::uint32_t kId = 40;
  static constexpr std::string_view kName = "MISSION_REQUEST";
  static constexpr std::uint8_t kCrcExtra = 230;
  static constexpr std::size_t kBaseLength = 4;
  static constexpr std::size_t kLength = 5;
  std::uint16_t seq = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("seq", m.seq);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("mission_type", m.mission_type);
  }
};

struct MissionCurrent {
  static constexpr std::uint32_t kId = 42;
  static constexpr std::string_view kName = "MISSION_CURRENT";
  static constexpr std::uint8_t kCrcExtra = 28;
  static constexpr std::size_t kBaseLength = 2;
  static constexpr std::size_t kLength = 18;
  std::uint16_t seq = 0;
  std::uint16_t total = 0;            // extension: items in the mission, 65535 none
  std::uint8_t mission_state = 0;     // extension: MISSION_STATE, 0 unknown
  std::uint8_t mission_mode = 0;      // extension: 1 in mission mode, 2 suspended, 0 unknown
  std::uint32_t mission_id = 0;       // extension
  std::uint32_t fence_id = 0;         // extension
  std::uint32_t rally_points_id = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("seq", m.seq);
    f("total", m.total);
    f("mission_state", m.mission_state);
    f("mission_mode", m.mission_mode);
    f("mission_id", m.mission_id);
    f("fence_id", m.fence_id);
    f("rally_points_id", m.rally_points_id);
  }
};

struct MissionCount {
  static constexpr std::uint32_t kId = 44;
  static constexpr std::string_view kName = "MISSION_COUNT";
  static constexpr std::uint8_t kCrcExtra = 221;
  static constexpr std::size_t kBaseLength = 4;
  static constexpr std::size_t kLength = 9;
  std::uint16_t count = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  // extension
  std::uint32_t opaque_id = 0;    // extension: 0 unknown
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("count", m.count);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("mission_type", m.mission_type);
    f("opaque_id", m.opaque_id);
  }
};

struct MissionClearAll {
  static constexpr std::uint32_t kId = 45;
  static constexpr std::string_view kName = "MISSION_CLEAR_ALL";
  static constexpr std::uint8_t kCrcExtra = 232;
  static constexpr std::size_t kBaseLength = 2;
  static constexpr std::size_t kLength = 3;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("mission_type", m.mission_type);
  }
};

struct MissionItemReached {
  static constexpr std::uint32_t kId = 46;
  static constexpr std::string_view kName = "MISSION_ITEM_REACHED";
  static constexpr std::uint8_t kCrcExtra = 11;
  static constexpr std::size_t kBaseLength = 2;
  static constexpr std::size_t kLength = 2;
  std::uint16_t seq = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("seq", m.seq);
  }
};

struct MissionAck {
  static constexpr std::uint32_t kId = 47;
  static constexpr std::string_view kName = "MISSION_ACK";
  static constexpr std::uint8_t kCrcExtra = 153;
  static constexpr std::size_t kBaseLength = 3;
  static constexpr std::size_t kLength = 8;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t type = 0;          // mav_mission_result
  std::uint8_t mission_type = 0;  // extension
  std::uint32_t opaque_id = 0;    // extension: 0 unknown
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("type", m.type);
    f("mission_type", m.mission_type);
    f("opaque_id", m.opaque_id);
  }
};

struct MissionRequestInt {
  static constexpr std::uint32_t kId = 51;
  static constexpr std::string_view kName = "MISSION_REQUEST_INT";
  static constexpr std::uint8_t kCrcExtra = 196;
  static constexpr std::size_t kBaseLength = 4;
  static constexpr std::size_t kLength = 5;
  std::uint16_t seq = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("seq", m.seq);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("mission_type", m.mission_type);
  }
};

struct MissionItemInt {
  static constexpr std::uint32_t kId = 73;
  static constexpr std::string_view kName = "MISSION_ITEM_INT";
  static constexpr std::uint8_t kCrcExtra = 38;
  static constexpr std::size_t kBaseLength = 37;
  static constexpr std::size_t kLength = 38;
  float param1 = 0;
  float param2 = 0;
  float param3 = 0;
  float param4 = 0;
  std::int32_t x = 0;  // degE7 latitude in global frames
  std::int32_t y = 0;  // degE7 longitude in global frames
  float z = 0;         // m
  std::uint16_t seq = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t frame = 0;
  std::uint8_t current = 0;
  std::uint8_t autocontinue = 0;
  std::uint8_t mission_type = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("param1", m.param1);
    f("param2", m.param2);
    f("param3", m.param3);
    f("param4", m.param4);
    f("x", m.x);
    f("y", m.y);
    f("z", m.z);
    f("seq", m.seq);
    f("command", m.command);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("frame", m.frame);
    f("current", m.current);
    f("autocontinue", m.autocontinue);
    f("mission_type", m.mission_type);
  }
};

struct CommandInt {
  static constexpr std::uint32_t kId = 75;
  static constexpr std::string_view kName = "COMMAND_INT";
  static constexpr std::uint8_t kCrcExtra = 158;
  static constexpr std::size_t kBaseLength = 35;
  static constexpr std::size_t kLength = 35;
  float param1 = 0;
  float param2 = 0;
  float param3 = 0;
  float param4 = 0;
  std::int32_t x = 0;  // degE7 latitude in global frames
  std::int32_t y = 0;  // degE7 longitude in global frames
  float z = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t frame = 0;
  std::uint8_t current = 0;
  std::uint8_t autocontinue = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("param1", m.param1);
    f("param2", m.param2);
    f("param3", m.param3);
    f("param4", m.param4);
    f("x", m.x);
    f("y", m.y);
    f("z", m.z);
    f("command", m.command);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("frame", m.frame);
    f("current", m.current);
    f("autocontinue", m.autocontinue);
  }
};

struct CommandLong {
  static constexpr std::uint32_t kId = 76;
  static constexpr std::string_view kName = "COMMAND_LONG";
  static constexpr std::uint8_t kCrcExtra = 152;
  static constexpr std::size_t kBaseLength = 33;
  static constexpr std::size_t kLength = 33;
  float param1 = 0;
  float param2 = 0;
  float param3 = 0;
  float param4 = 0;
  float param5 = 0;
  float param6 = 0;
  float param7 = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("param1", m.param1);
    f("param2", m.param2);
    f("param3", m.param3);
    f("param4", m.param4);
    f("param5", m.param5);
    f("param6", m.param6);
    f("param7", m.param7);
    f("command", m.command);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("confirmation", m.confirmation);
  }
};

struct CommandAck {
  static constexpr std::uint32_t kId = 77;
  static constexpr std::string_view kName = "COMMAND_ACK";
  static constexpr std::uint8_t kCrcExtra = 143;
  static constexpr std::size_t kBaseLength = 3;
  static constexpr std::size_t kLength = 10;
  std::uint16_t command = 0;
  std::uint8_t result = 0;            // mav_result
  std::uint8_t progress = 0;          // extension
  std::int32_t result_param2 = 0;     // extension
  std::uint8_t target_system = 0;     // extension
  std::uint8_t target_component = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("command", m.command);
    f("result", m.result);
    f("progress", m.progress);
    f("result_param2", m.result_param2);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
  }
};

struct SetPositionTargetGlobalInt {
  static constexpr std::uint32_t kId = 86;
  static constexpr std::string_view kName = "SET_POSITION_TARGET_GLOBAL_INT";
  static constexpr std::uint8_t kCrcExtra = 5;
  static constexpr std::size_t kBaseLength = 53;
  static constexpr std::size_t kLength = 53;
  std::uint32_t time_boot_ms = 0;
  std::int32_t lat_int = 0;  // degE7
  std::int32_t lon_int = 0;  // degE7
  float alt = 0;             // m, in coordinate_frame
  float vx = 0;              // m/s north
  float vy = 0;
  float vz = 0;
  float afx = 0;  // m/s^2
  float afy = 0;
  float afz = 0;
  float yaw = 0;                // rad
  float yaw_rate = 0;           // rad/s
  std::uint16_t type_mask = 0;  // position_target_typemask
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t coordinate_frame = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_boot_ms", m.time_boot_ms);
    f("lat_int", m.lat_int);
    f("lon_int", m.lon_int);
    f("alt", m.alt);
    f("vx", m.vx);
    f("vy", m.vy);
    f("vz", m.vz);
    f("afx", m.afx);
    f("afy", m.afy);
    f("afz", m.afz);
    f("yaw", m.yaw);
    f("yaw_rate", m.yaw_rate);
    f("type_mask", m.type_mask);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
    f("coordinate_frame", m.coordinate_frame);
  }
};

struct HilControls {
  static constexpr std::uint32_t kId = 91;
  static constexpr std::string_view kName = "HIL_CONTROLS";
  static constexpr std::uint8_t kCrcExtra = 63;
  static constexpr std::size_t kBaseLength = 42;
  static constexpr std::size_t kLength = 42;
  std::uint64_t time_usec = 0;
  float roll_ailerons = 0;  // -1 .. 1
  float pitch_elevator = 0;
  float yaw_rudder = 0;
  float throttle = 0;  // 0 .. 1
  float aux1 = 0;
  float aux2 = 0;
  float aux3 = 0;
  float aux4 = 0;
  std::uint8_t mode = 0;
  std::uint8_t nav_mode = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_usec", m.time_usec);
    f("roll_ailerons", m.roll_ailerons);
    f("pitch_elevator", m.pitch_elevator);
    f("yaw_rudder", m.yaw_rudder);
    f("throttle", m.throttle);
    f("aux1", m.aux1);
    f("aux2", m.aux2);
    f("aux3", m.aux3);
    f("aux4", m.aux4);
    f("mode", m.mode);
    f("nav_mode", m.nav_mode);
  }
};

struct HilActuatorControls {
  static constexpr std::uint32_t kId = 93;
  static constexpr std::string_view kName = "HIL_ACTUATOR_CONTROLS";
  static constexpr std::uint8_t kCrcExtra = 47;
  static constexpr std::size_t kBaseLength = 81;
  static constexpr std::size_t kLength = 81;
  std::uint64_t time_usec = 0;
  std::uint64_t flags = 0;  // kHilActuatorFlagLockstep
  std::array<float, 16> controls{};
  std::uint8_t mode = 0;  // MAV_MODE flags: 1 custom mode, | 128 armed
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_usec", m.time_usec);
    f("flags", m.flags);
    f("controls", m.controls);
    f("mode", m.mode);
  }
};

struct HilSensor {
  static constexpr std::uint32_t kId = 107;
  static constexpr std::string_view kName = "HIL_SENSOR";
  static constexpr std::uint8_t kCrcExtra = 108;
  static constexpr std::size_t kBaseLength = 64;
  static constexpr std::size_t kLength = 65;
  std::uint64_t time_usec = 0;
  float xacc = 0;  // m/s^2, body axes
  float yacc = 0;
  float zacc = 0;
  float xgyro = 0;  // rad/s
  float ygyro = 0;
  float zgyro = 0;
  float xmag = 0;  // gauss
  float ymag = 0;
  float zmag = 0;
  float abs_pressure = 0;            // hPa
  float diff_pressure = 0;           // hPa
  float pressure_alt = 0;            // m
  float temperature = 0;             // degC
  std::uint32_t fields_updated = 0;  // hil_sensor_updated
  std::uint8_t id = 0;               // extension: sensor instance
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_usec", m.time_usec);
    f("xacc", m.xacc);
    f("yacc", m.yacc);
    f("zacc", m.zacc);
    f("xgyro", m.xgyro);
    f("ygyro", m.ygyro);
    f("zgyro", m.zgyro);
    f("xmag", m.xmag);
    f("ymag", m.ymag);
    f("zmag", m.zmag);
    f("abs_pressure", m.abs_pressure);
    f("diff_pressure", m.diff_pressure);
    f("pressure_alt", m.pressure_alt);
    f("temperature", m.temperature);
    f("fields_updated", m.fields_updated);
    f("id", m.id);
  }
};

struct Timesync {
  static constexpr std::uint32_t kId = 111;
  static constexpr std::string_view kName = "TIMESYNC";
  static constexpr std::uint8_t kCrcExtra = 34;
  static constexpr std::size_t kBaseLength = 16;
  static constexpr std::size_t kLength = 18;
  std::int64_t tc1 = 0;               // ns; 0 in a request
  std::int64_t ts1 = 0;               // ns
  std::uint8_t target_system = 0;     // extension: 0 broadcast
  std::uint8_t target_component = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("tc1", m.tc1);
    f("ts1", m.ts1);
    f("target_system", m.target_system);
    f("target_component", m.target_component);
  }
};

struct HilGps {
  static constexpr std::uint32_t kId = 113;
  static constexpr std::string_view kName = "HIL_GPS";
  static constexpr std::uint8_t kCrcExtra = 124;
  static constexpr std::size_t kBaseLength = 36;
  static constexpr std::size_t kLength = 39;
  std::uint64_t time_usec = 0;
  std::int32_t lat = 0;       // degE7
  std::int32_t lon = 0;       // degE7
  std::int32_t alt = 0;       // mm above MSL
  std::uint16_t eph = 65535;  // cm (HDOP * 100), 65535 unknown
  std::uint16_t epv = 65535;
  std::uint16_t vel = 65535;  // cm/s ground speed, 65535 unknown
  std::int16_t vn = 0;        // cm/s
  std::int16_t ve = 0;
  std::int16_t vd = 0;
  std::uint16_t cog = 65535;  // cdeg, 65535 unknown
  std::uint8_t fix_type = 0;  // 0-1 no fix, 2 2D, 3 3D
  std::uint8_t satellites_visible = 255;
  std::uint8_t id = 0;    // extension: GPS instance
  std::uint16_t yaw = 0;  // extension: cdeg, 0 unknown, 36000 north
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_usec", m.time_usec);
    f("lat", m.lat);
    f("lon", m.lon);
    f("alt", m.alt);
    f("eph", m.eph);
    f("epv", m.epv);
    f("vel", m.vel);
    f("vn", m.vn);
    f("ve", m.ve);
    f("vd", m.vd);
    f("cog", m.cog);
    f("fix_type", m.fix_type);
    f("satellites_visible", m.satellites_visible);
    f("id", m.id);
    f("yaw", m.yaw);
  }
};

struct HilStateQuaternion {
  static constexpr std::uint32_t kId = 115;
  static constexpr std::string_view kName = "HIL_STATE_QUATERNION";
  static constexpr std::uint8_t kCrcExtra = 4;
  static constexpr std::size_t kBaseLength = 64;
  static constexpr std::size_t kLength = 64;
  std::uint64_t time_usec = 0;
  std::array<float, 4> attitude_quaternion{1, 0, 0, 0};  // w, x, y, z (body to NED)
  float rollspeed = 0;                                   // rad/s
  float pitchspeed = 0;
  float yawspeed = 0;
  std::int32_t lat = 0;  // degE7
  std::int32_t lon = 0;
  std::int32_t alt = 0;  // mm
  std::int16_t vx = 0;   // cm/s
  std::int16_t vy = 0;
  std::int16_t vz = 0;
  std::uint16_t ind_airspeed = 0;   // cm/s
  std::uint16_t true_airspeed = 0;  // cm/s
  std::int16_t xacc = 0;            // mG
  std::int16_t yacc = 0;
  std::int16_t zacc = 0;
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("time_usec", m.time_usec);
    f("attitude_quaternion", m.attitude_quaternion);
    f("rollspeed", m.rollspeed);
    f("pitchspeed", m.pitchspeed);
    f("yawspeed", m.yawspeed);
    f("lat", m.lat);
    f("lon", m.lon);
    f("alt", m.alt);
    f("vx", m.vx);
    f("vy", m.vy);
    f("vz", m.vz);
    f("ind_airspeed", m.ind_airspeed);
    f("true_airspeed", m.true_airspeed);
    f("xacc", m.xacc);
    f("yacc", m.yacc);
    f("zacc", m.zacc);
  }
};

struct Statustext {
  static constexpr std::uint32_t kId = 253;
  static constexpr std::string_view kName = "STATUSTEXT";
  static constexpr std::uint8_t kCrcExtra = 83;
  static constexpr std::size_t kBaseLength = 51;
  static constexpr std::size_t kLength = 54;
  std::uint8_t severity = 0;  // mav_severity
  std::array<char, 50> text{};
  std::uint16_t id = 0;        // extension: 0 for a single-chunk text
  std::uint8_t chunk_seq = 0;  // extension
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    f("severity", m.severity);
    f("text", m.text);
    f("id", m.id);
    f("chunk_seq", m.chunk_seq);
  }
};

// Every message above, in id order.
template <class... M>
struct MessageList {};
using AllMessages =
    MessageList<Heartbeat, SysStatus, SystemTime, SetMode, ParamRequestRead, ParamValue, ParamSet,
                Attitude, GlobalPositionInt, MissionItem, MissionRequest, MissionCurrent,
                MissionCount, MissionClearAll, MissionItemReached, MissionAck, MissionRequestInt,
                MissionItemInt, CommandInt, CommandLong, CommandAck, SetPositionTargetGlobalInt,
                HilControls, HilActuatorControls, HilSensor, Timesync, HilGps, HilStateQuaternion,
                Statustext>;

}  // namespace aerie::mavlink
