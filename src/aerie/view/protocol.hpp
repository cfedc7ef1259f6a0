#pragma once
// The viewer's WebSocket protocol (docs/views.md, "Viewer protocol"): what the browser may send.
//
// Server to browser: binary messages are frame messages (the bytes the recorder writes into
// MCAP, record/frame_message.hpp); text messages are JSON objects with a "type" ("hello",
// "playback", "stats", "error"). Browser to server: text messages only, each one JSON object:
//
//   {"type":"play"}   {"type":"pause"}   {"type":"seek","time_s":12.5}
//   {"type":"speed","speed":4}   {"type":"step","frames":1}   (frames -1000..1000, not 0)
//
// Anything else (not JSON, not an object, an unknown type, a missing or wrong field, a speed
// outside 0.25..16, a binary message, more than kMaxControlBytes) is malformed: the server
// closes that connection, and only that one, with the reason.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace aerie::view {

inline constexpr std::size_t kMaxControlBytes = 4096;
inline constexpr double kMinSpeed = 0.25;
inline constexpr double kMaxSpeed = 16.0;
inline constexpr int kMaxStepFrames = 1000;
inline constexpr int kProtocolVersion = 1;

struct Control {
  enum class Kind : std::uint8_t { Play, Pause, Seek, Speed, Step };
  Kind kind = Kind::Play;
  double time_s = 0.0;  // Seek: simulation time to go to
  double speed = 1.0;   // Speed: replay seconds per wall second
  int frames = 1;       // Step: frames forward (negative: back); pauses
};

// Parses one browser message. On refusal returns false and sets `why` to one line that names
// the field (at most ~120 bytes, the limit of a WebSocket close reason).
bool parse_control(std::string_view text, Control& out, std::string& why);

// JSON text of an {"type":"error","message":...} reply.
std::string error_message(std::string_view message);

}  // namespace aerie::view
