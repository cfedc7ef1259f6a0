#include "aerie/record/replay.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "aerie/core/errors.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/tags.hpp"
#include "aerie/flight/uav_detail.hpp"

namespace aerie::record {

namespace {
const core::Registration<ReplayPlayer, core::Player> kReplayPlayerType{
    "ReplayPlayer",
    "A player whose state comes from a recording, frame by frame (aerie replay builds them)."};

bool is_identifier(const std::string& s) {
  if (s.empty() || (std::isalpha(static_cast<unsigned char>(s[0])) == 0 && s[0] != '_')) {
    return false;
  }
  for (const char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += (static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
  }
  return out + "\"";
}

double number(const std::map<std::string, std::string>& m, const char* key, double fallback) {
  const auto it = m.find(key);
  if (it == m.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  return (end != nullptr && *end == '\0' && std::isfinite(v)) ? v : fallback;
}
}  // namespace

// ---- ReplayPlayer -----------------------------------------------------------------------------

void ReplayPlayer::declare_slots(core::SlotTable<ReplayPlayer>& t) {
  t.string("role", &ReplayPlayer::role_, "The recorded role (navigator, the agent's type, ...)");
  t.boolean("uav", &ReplayPlayer::uav_, "Marked as a UAV in the snapshots, as it was recorded");
}

std::uint8_t ReplayPlayer::tags() const {
  return uav_ ? flight::kUavTag : 0;
}

void ReplayPlayer::reset(core::Simulation& sim, std::size_t index, std::uint16_t type_index) {
  sim.reserve_player_detail(sizeof(flight::UavDetail));
  core::Player::reset(sim, index, type_index);
  apply_recorded();  // snapshot 0 is the first recorded frame
}

void ReplayPlayer::update_tc(const core::FrameContext& /*ctx*/) {
  apply_recorded();
}

void ReplayPlayer::apply_recorded() {
  core::PlayerState& s = state();
  s.flags = recorded_.flags;
  s.lat_rad = recorded_.lat_rad;
  s.lon_rad = recorded_.lon_rad;
  s.alt_m = recorded_.alt_m;
  s.pos_ned_m = recorded_.pos_ned_m;
  s.vel_ned_mps = recorded_.vel_ned_mps;
  s.phi_rad = recorded_.roll_rad;
  s.theta_rad = recorded_.pitch_rad;
  s.psi_rad = recorded_.yaw_rad;
  s.tas_mps = recorded_.airspeed_mps;
}

void ReplayPlayer::write_detail(std::span<std::byte> detail) const {
  if (detail.size() < sizeof(flight::UavDetail)) return;
  flight::UavDetail d;
  d.mode = static_cast<flight::PublishedMode>(recorded_.mode);
  if (recorded_.waypoint_valid) d.flags |= flight::detail_flags::kWaypointValid;
  if (recorded_.vectors_valid) d.flags |= flight::detail_flags::kVectorsValid;
  d.neighbours = recorded_.neighbours;
  d.separation_neighbours = recorded_.separation_neighbours;
  d.waypoint_ned_m = recorded_.waypoint_ned_m;
  d.separation_m = recorded_.separation_m;
  d.alignment_mps = recorded_.alignment_mps;
  d.cohesion_m = recorded_.cohesion_m;
  d.result_m = recorded_.result_m;
  std::memcpy(detail.data(), &d, sizeof d);
}

// ---- Replay -----------------------------------------------------------------------------------

Replay::Replay(const std::string& path)
    : path_(path), in_(path, std::ios::binary), reader_(in_, path) {
  if (!in_) throw core::BadInput("cannot read " + path + ": " + std::strerror(errno));
  bool have_players = false;
  while (!have_players || frames_read_ == 0) {
    if (!reader_.next(message_)) {
      throw FormatError(path + ": " +
                        (have_players ? "no frame recorded" : "no /aerie/players message") +
                        (reader_.truncated() ? " (the file is cut short)" : ""));
    }
    const std::string& topic = reader_.channels().at(message_.channel_id).topic;
    if (topic == kPlayersTopic && !have_players) {
      players_ = decode_players(message_.data);
      have_players = true;
    } else if (topic == kFrameTopic && have_players) {
      decode_frame(message_.data, frame_);
      ++frames_read_;
    }
  }
  const auto run = reader_.metadata().find("aerie.run");
  if (run != reader_.metadata().end()) {
    const double rate = number(run->second, "frame_rate_hz", 50.0);
    const double every = number(run->second, "record_every", 1.0);
    if (rate > 0.0 && every >= 1.0) recorded_rate_hz_ = rate / every;
    ref_lat_rad_ = number(run->second, "reference_lat_rad", 0.0);
    ref_lon_rad_ = number(run->second, "reference_lon_rad", 0.0);
  }
}

std::unique_ptr<core::LoadedScenario> Replay::build() {
  std::ostringstream s;
  s.precision(17);
  s << "( Simulation latitude: ( Radians " << ref_lat_rad_ << " ) longitude: ( Radians "
    << ref_lon_rad_ << " )\n  players: {\n";
  for (const PlayerInfo& p : players_.players) {
    s << "    ";
    if (is_identifier(p.callsign)) s << p.callsign << ": ";
    s << "( ReplayPlayer id: " << p.id << " side: " << core::side_name(p.side)
      << " type: " << quoted(p.type) << " role: " << quoted(p.role)
      << " uav: " << (p.uav ? "true" : "false") << " )\n";
  }
  s << "  } )\n";
  auto l = core::load_scenario_text(s.str(), path_ + " (replay)");
  if (!l->ok()) throw core::BadInput(path_ + ": cannot rebuild its players: " + l->messages());
  core::Simulation& sim = l->sim();
  sim.set_frame_rate_hz(recorded_rate_hz_);
  by_index_.clear();
  for (core::Player* p : sim.players()) by_index_.push_back(dynamic_cast<ReplayPlayer*>(p));
  scenario_ = l.get();
  hand_to_players();
  sim.initialize(0);
  return l;
}

void Replay::hand_to_players() {
  if (frame_.players.size() != by_index_.size()) {
    throw FormatError(path_ + ": frame " + std::to_string(frame_.frame) + " has " +
                      std::to_string(frame_.players.size()) + " players, the players list " +
                      std::to_string(by_index_.size()));
  }
  for (std::size_t i = 0; i < by_index_.size(); ++i) {
    if (by_index_[i] == nullptr || by_index_[i]->id() != frame_.players[i].id) {
      throw FormatError(path_ + ": frame " + std::to_string(frame_.frame) + ": player " +
                        std::to_string(i) + " has id " + std::to_string(frame_.players[i].id) +
                        ", not that of the players list");
    }
    by_index_[i]->set_recorded(frame_.players[i]);
  }
}

bool Replay::read_frame() {
  while (reader_.next(message_)) {
    if (reader_.channels().at(message_.channel_id).topic != kFrameTopic) continue;
    decode_frame(message_.data, frame_);
    ++frames_read_;
    return true;
  }
  return false;
}

bool Replay::next() {
  if (!read_frame()) return false;
  if (scenario_ != nullptr) hand_to_players();
  return true;
}

}  // namespace aerie::record
