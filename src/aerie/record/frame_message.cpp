#include "aerie/record/frame_message.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/tags.hpp"
#include "aerie/flight/uav_detail.hpp"

namespace aerie::record {

namespace {

static_assert(static_cast<int>(Mode::Loiter) == static_cast<int>(flight::PublishedMode::Loiter));

// The schema texts: ROS 2 .msg syntax; a dependency follows a line of 80 '=' and its
// "MSG: package/Type" line, as rosbag2 writes them into MCAP.
constexpr std::string_view kPlayersText =
    "# Who is in the run (docs/views.md). Written at the start and again whenever the list\n"
    "# changes.\n"
    "uint64 frame  # the first frame this list holds for\n"
    "aerie_msgs/PlayerInfo[] players\n"
    "================================================================================\n"
    "MSG: aerie_msgs/PlayerInfo\n"
    "uint8 SIDE_BLUE=0\n"
    "uint8 SIDE_RED=1\n"
    "uint8 SIDE_YELLOW=2\n"
    "uint8 SIDE_CYAN=3\n"
    "uint8 SIDE_GRAY=4\n"
    "uint8 SIDE_WHITE=5\n"
    "uint32 id\n"
    "uint8 side\n"
    "bool uav\n"
    "string callsign\n"
    "string type\n"
    "string role\n";

constexpr std::string_view kFrameText =
    "# The published state of every player at one frame (docs/views.md). SI units; NED is\n"
    "# north-east-down from the scenario's reference point.\n"
    "uint64 frame\n"
    "float64 time_s\n"
    "aerie_msgs/PlayerFrame[] players\n"
    "================================================================================\n"
    "MSG: aerie_msgs/PlayerFrame\n"
    "uint8 FLAG_ALIVE=1\n"
    "uint8 FLAG_UAV=2\n"
    "uint8 MODE_NONE=0\n"
    "uint8 MODE_WAYPOINT=1\n"
    "uint8 MODE_ROUTE=2\n"
    "uint8 MODE_LOITER=3\n"
    "uint32 id\n"
    "uint32 neighbours\n"
    "uint32 separation_neighbours\n"
    "uint8 flags\n"
    "uint8 mode\n"
    "bool waypoint_valid\n"
    "bool vectors_valid\n"
    "float64 lat_rad\n"
    "float64 lon_rad\n"
    "float64 alt_m\n"
    "float64 north_m\n"
    "float64 east_m\n"
    "float64 down_m\n"
    "float32 vn_mps\n"
    "float32 ve_mps\n"
    "float32 vd_mps\n"
    "float32 roll_rad\n"
    "float32 pitch_rad\n"
    "float32 yaw_rad\n"
    "float32 airspeed_mps\n"
    "float32 waypoint_north_m\n"
    "float32 waypoint_east_m\n"
    "float32 waypoint_down_m\n"
    "float32[3] separation_m\n"
    "float32[3] alignment_mps\n"
    "float32[3] cohesion_m\n"
    "float32[3] result_m\n";

constexpr std::string_view kStatsText =
    "# The timing of one frame (thesis eq. 1) and P_rt over the run so far.\n"
    "uint64 frame\n"
    "float64 time_s\n"
    "float64 update_ms\n"
    "float64 lag_ms\n"
    "bool late\n"
    "uint64 frames_on_time\n"
    "float64 p_rt_percent\n"
    "float64 frame_period_ms\n";

// CDR, little-endian, alignment counted from the end of the encapsulation header.
constexpr std::uint8_t kHeader[4] = {0x00, 0x01, 0x00, 0x00};

class CdrWriter {
 public:
  // Writes into `out` from its start; the destructor trims it to what was written. Space is
  // taken from the vector's capacity (kept from the last message), so a message of the same
  // size allocates nothing.
  explicit CdrWriter(std::vector<std::uint8_t>& out) : out_(out) {
    out_.resize(std::max<std::size_t>(out_.capacity(), 64));
    std::memcpy(out_.data(), kHeader, sizeof kHeader);
    size_ = sizeof kHeader;
  }
  CdrWriter(const CdrWriter&) = delete;
  CdrWriter& operator=(const CdrWriter&) = delete;
  ~CdrWriter() { out_.resize(size_); }

  void u8(std::uint8_t v) {
    room(1);
    out_[size_++] = v;
  }
  void u32(std::uint32_t v) { uint(v, 4); }
  void u64(std::uint64_t v) { uint(v, 8); }
  void f32(double v) { u32(std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    room(s.size() + 1);
    std::memcpy(out_.data() + size_, s.data(), s.size());
    size_ += s.size();
    out_[size_++] = 0;
  }

 private:
  void room(std::size_t n) {
    if (size_ + n > out_.size()) out_.resize(std::max(2 * out_.size(), size_ + n));
  }
  // Padding to the field's alignment, then its bytes, least significant first (the frame
  // encoder's hot path: 1,000 players x 35 fields).
  void uint(std::uint64_t v, std::size_t size) {
    const std::size_t pad = (size - (size_ - sizeof kHeader) % size) % size;
    room(pad + size);
    std::uint8_t* p = out_.data() + size_;
    for (std::size_t i = 0; i < pad; ++i) p[i] = 0;
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(p + pad, &v, size);  // the low `size` bytes of v
    } else {
      for (std::size_t i = 0; i < size; ++i) p[pad + i] = static_cast<std::uint8_t>(v >> (8 * i));
    }
    size_ += pad + size;
  }
  std::vector<std::uint8_t>& out_;
  std::size_t size_ = 0;
};

class CdrReader {
 public:
  CdrReader(std::span<const std::uint8_t> bytes, std::string_view message)
      : bytes_(bytes), message_(message) {
    if (bytes_.size() < sizeof kHeader) fail("header", "shorter than the 4-byte CDR header");
    if (bytes_[0] != 0x00 || bytes_[1] != 0x01) {
      fail("header", "not little-endian plain CDR (encapsulation 00 01 expected)");
    }
    pos_ = sizeof kHeader;
  }
  std::uint8_t u8(const char* field) {
    need(1, field);
    return bytes_[pos_++];
  }
  bool boolean(const char* field) { return u8(field) != 0; }
  std::uint32_t u32(const char* field) { return static_cast<std::uint32_t>(uint(4, field)); }
  std::uint64_t u64(const char* field) { return uint(8, field); }
  double f32(const char* field) { return std::bit_cast<float>(u32(field)); }
  double f64(const char* field) { return std::bit_cast<double>(u64(field)); }
  std::string str(const char* field) {
    const std::uint32_t n = u32(field);
    if (n == 0) fail(field, "string length 0 (a CDR string holds at least its NUL)");
    need(n, field);
    if (bytes_[pos_ + n - 1] != 0) fail(field, "string not NUL-terminated");
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n - 1);
    pos_ += n;
    return s;
  }
  // A sequence count, refused when even `min_element` bytes each would not fit.
  std::uint32_t count(const char* field, std::size_t min_element) {
    const std::uint32_t n = u32(field);
    if (static_cast<std::uint64_t>(n) * min_element > bytes_.size() - pos_) {
      fail(field, "sequence of " + std::to_string(n) + " elements does not fit in the " +
                      std::to_string(bytes_.size() - pos_) + " bytes left");
    }
    return n;
  }
  [[noreturn]] void fail(const char* field, const std::string& why) const {
    throw FormatError(std::string(message_) + " message: " + field + " at byte " +
                      std::to_string(pos_) + ": " + why);
  }

 private:
  void need(std::size_t n, const char* field) const {
    if (n > bytes_.size() - pos_) {
      fail(field, "truncated (" + std::to_string(n) + " bytes needed, " +
                      std::to_string(bytes_.size() - pos_) + " left)");
    }
  }
  std::uint64_t uint(std::size_t size, const char* field) {
    while ((pos_ - sizeof kHeader) % size != 0) {
      need(1, field);
      ++pos_;
    }
    need(size, field);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) v |= std::uint64_t{bytes_[pos_ + i]} << (8 * i);
    pos_ += size;
    return v;
  }
  std::span<const std::uint8_t> bytes_;
  std::string_view message_;
  std::size_t pos_ = 0;
};

void put_vec32(CdrWriter& w, const Vec3& v) {
  w.f32(v.x);
  w.f32(v.y);
  w.f32(v.z);
}
Vec3 get_vec32(CdrReader& r, const char* field) {
  Vec3 v;
  v.x = r.f32(field);
  v.y = r.f32(field);
  v.z = r.f32(field);
  return v;
}

void put_player(CdrWriter& w, const PlayerFrame& p) {
  w.u32(p.id);
  w.u32(p.neighbours);
  w.u32(p.separation_neighbours);
  w.u8(p.flags);
  w.u8(static_cast<std::uint8_t>(p.mode));
  w.u8(p.waypoint_valid ? 1 : 0);
  w.u8(p.vectors_valid ? 1 : 0);
  w.f64(p.lat_rad);
  w.f64(p.lon_rad);
  w.f64(p.alt_m);
  w.f64(p.pos_ned_m.x);
  w.f64(p.pos_ned_m.y);
  w.f64(p.pos_ned_m.z);
  put_vec32(w, p.vel_ned_mps);
  w.f32(p.roll_rad);
  w.f32(p.pitch_rad);
  w.f32(p.yaw_rad);
  w.f32(p.airspeed_mps);
  put_vec32(w, p.waypoint_ned_m);
  put_vec32(w, p.separation_m);
  put_vec32(w, p.alignment_mps);
  put_vec32(w, p.cohesion_m);
  put_vec32(w, p.result_m);
}

// Bytes of one PlayerFrame on the wire after its first element's alignment.
constexpr std::size_t kPlayerFrameBytes = 16 + 6 * 8 + 22 * 4;
static_assert(kPlayerFrameBytes % 8 == 0, "every element after the first starts 8-aligned");

void get_player(CdrReader& r, PlayerFrame& p) {
  p.id = r.u32("players[].id");
  p.neighbours = r.u32("players[].neighbours");
  p.separation_neighbours = r.u32("players[].separation_neighbours");
  p.flags = r.u8("players[].flags");
  const std::uint8_t mode = r.u8("players[].mode");
  if (mode > static_cast<std::uint8_t>(Mode::Loiter)) {
    r.fail("players[].mode", "unknown autopilot mode " + std::to_string(mode));
  }
  p.mode = static_cast<Mode>(mode);
  p.waypoint_valid = r.boolean("players[].waypoint_valid");
  p.vectors_valid = r.boolean("players[].vectors_valid");
  p.lat_rad = r.f64("players[].lat_rad");
  p.lon_rad = r.f64("players[].lon_rad");
  p.alt_m = r.f64("players[].alt_m");
  p.pos_ned_m.x = r.f64("players[].north_m");
  p.pos_ned_m.y = r.f64("players[].east_m");
  p.pos_ned_m.z = r.f64("players[].down_m");
  p.vel_ned_mps = get_vec32(r, "players[].v*_mps");
  p.roll_rad = r.f32("players[].roll_rad");
  p.pitch_rad = r.f32("players[].pitch_rad");
  p.yaw_rad = r.f32("players[].yaw_rad");
  p.airspeed_mps = r.f32("players[].airspeed_mps");
  p.waypoint_ned_m = get_vec32(r, "players[].waypoint_*_m");
  p.separation_m = get_vec32(r, "players[].separation_m");
  p.alignment_mps = get_vec32(r, "players[].alignment_mps");
  p.cohesion_m = get_vec32(r, "players[].cohesion_m");
  p.result_m = get_vec32(r, "players[].result_m");
}

}  // namespace

const MessageSchema& players_schema() {
  static const MessageSchema s{"aerie_msgs/msg/Players", kPlayersText};
  return s;
}
const MessageSchema& frame_schema() {
  static const MessageSchema s{"aerie_msgs/msg/Frame", kFrameText};
  return s;
}
const MessageSchema& stats_schema() {
  static const MessageSchema s{"aerie_msgs/msg/Stats", kStatsText};
  return s;
}

// ---- players ----------------------------------------------------------------------------------

PlayersMessage players_message(const core::Simulation& sim) {
  PlayersMessage m;
  m.frame = sim.frame();
  const core::Snapshot& snap = sim.snapshot();
  m.players.reserve(sim.players().size());
  for (std::size_t i = 0; i < sim.players().size(); ++i) {
    const core::Player& p = *sim.players()[i];
    PlayerInfo info;
    info.id = p.id();
    info.side = p.side();
    info.uav = flight::is_uav(snap[i]);
    info.callsign = p.callsign();
    info.type = p.player_type();
    info.role = p.role();
    m.players.push_back(std::move(info));
  }
  return m;
}

void encode_players(const PlayersMessage& m, std::vector<std::uint8_t>& out) {
  CdrWriter w(out);
  w.u64(m.frame);
  w.u32(static_cast<std::uint32_t>(m.players.size()));
  for (const PlayerInfo& p : m.players) {
    w.u32(p.id);
    w.u8(static_cast<std::uint8_t>(p.side));
    w.u8(p.uav ? 1 : 0);
    w.str(p.callsign);
    w.str(p.type);
    w.str(p.role);
  }
}

PlayersMessage decode_players(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes, "players");
  PlayersMessage m;
  m.frame = r.u64("frame");
  const std::uint32_t n = r.count("players", 4 + 1 + 1 + 3 * 5);
  m.players.resize(n);
  for (PlayerInfo& p : m.players) {
    p.id = r.u32("players[].id");
    const std::uint8_t side = r.u8("players[].side");
    if (side > static_cast<std::uint8_t>(core::Side::White)) {
      r.fail("players[].side", "unknown side " + std::to_string(side));
    }
    p.side = static_cast<core::Side>(side);
    p.uav = r.boolean("players[].uav");
    p.callsign = r.str("players[].callsign");
    p.type = r.str("players[].type");
    p.role = r.str("players[].role");
  }
  return m;
}

// ---- frame ------------------------------------------------------------------------------------

PlayerFrame player_frame(const core::PlayerState& s, std::span<const std::byte> detail) {
  const flight::UavDetail d = flight::read_uav_detail(detail);
  PlayerFrame p;
  p.id = s.id;
  p.flags = s.flags;
  p.lat_rad = s.lat_rad;
  p.lon_rad = s.lon_rad;
  p.alt_m = s.alt_m;
  p.pos_ned_m = s.pos_ned_m;
  p.vel_ned_mps = s.vel_ned_mps;
  p.roll_rad = s.phi_rad;
  p.pitch_rad = s.theta_rad;
  p.yaw_rad = s.psi_rad;
  p.airspeed_mps = s.tas_mps;
  p.mode = static_cast<Mode>(d.mode);
  p.waypoint_valid = d.waypoint_valid();
  p.waypoint_ned_m = d.waypoint_ned_m;
  p.vectors_valid = d.vectors_valid();
  p.neighbours = d.neighbours;
  p.separation_neighbours = d.separation_neighbours;
  p.separation_m = d.separation_m;
  p.alignment_mps = d.alignment_mps;
  p.cohesion_m = d.cohesion_m;
  p.result_m = d.result_m;
  return p;
}

void encode_frame(const core::Snapshot& s, std::vector<std::uint8_t>& out) {
  out.reserve(4 + 24 + 4 + s.size() * kPlayerFrameBytes);
  CdrWriter w(out);
  w.u64(s.frame());
  w.f64(s.time_s());
  w.u32(static_cast<std::uint32_t>(s.size()));
  for (std::size_t i = 0; i < s.size(); ++i) put_player(w, player_frame(s[i], s.detail(i)));
}

void encode_frame(const FrameMessage& m, std::vector<std::uint8_t>& out) {
  out.reserve(4 + 24 + 4 + m.players.size() * kPlayerFrameBytes);
  CdrWriter w(out);
  w.u64(m.frame);
  w.f64(m.time_s);
  w.u32(static_cast<std::uint32_t>(m.players.size()));
  for (const PlayerFrame& p : m.players) put_player(w, p);
}

void decode_frame(std::span<const std::uint8_t> bytes, FrameMessage& out) {
  CdrReader r(bytes, "frame");
  out.frame = r.u64("frame");
  out.time_s = r.f64("time_s");
  const std::uint32_t n = r.count("players", kPlayerFrameBytes);
  out.players.resize(n);
  for (PlayerFrame& p : out.players) get_player(r, p);
}

FrameMessage decode_frame(std::span<const std::uint8_t> bytes) {
  FrameMessage m;
  decode_frame(bytes, m);
  return m;
}

FrameMessage decode_frame_header(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes, "frame");
  FrameMessage m;
  m.frame = r.u64("frame");
  m.time_s = r.f64("time_s");
  return m;
}

// ---- stats ------------------------------------------------------------------------------------

StatsMessage stats_message(const core::FrameRecord& r, double frame_period_s) {
  StatsMessage m;
  m.frame = r.frame;
  m.time_s = r.sim_time_s;
  m.update_ms = static_cast<double>(r.update_ns) * 1e-6;
  m.lag_ms = static_cast<double>(r.lag_ns) * 1e-6;
  m.late = r.late;
  m.frames_on_time = r.frames_on_time;
  m.p_rt_percent =
      r.frame == 0 ? 0.0
                   : 100.0 * static_cast<double>(r.frames_on_time) / static_cast<double>(r.frame);
  m.frame_period_ms = frame_period_s * 1e3;
  return m;
}

void encode_stats(const StatsMessage& m, std::vector<std::uint8_t>& out) {
  CdrWriter w(out);
  w.u64(m.frame);
  w.f64(m.time_s);
  w.f64(m.update_ms);
  w.f64(m.lag_ms);
  w.u8(m.late ? 1 : 0);
  w.u64(m.frames_on_time);
  w.f64(m.p_rt_percent);
  w.f64(m.frame_period_ms);
}

StatsMessage decode_stats(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes, "stats");
  StatsMessage m;
  m.frame = r.u64("frame");
  m.time_s = r.f64("time_s");
  m.update_ms = r.f64("update_ms");
  m.lag_ms = r.f64("lag_ms");
  m.late = r.boolean("late");
  m.frames_on_time = r.u64("frames_on_time");
  m.p_rt_percent = r.f64("p_rt_percent");
  m.frame_period_ms = r.f64("frame_period_ms");
  return m;
}

}  // namespace aerie::record
