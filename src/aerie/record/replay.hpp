#pragma once
// Replaying a recording through the core: `aerie replay` rebuilds a simulation whose players
// are ReplayPlayers, one per recorded player (id, side, callsign as its label, type, role,
// UAV tag), and steps it once per recorded frame; each step sets every player's state and
// detail record (flight::UavDetail) to the recorded ones, so the published snapshots, and
// everything the I/O handlers make of them (DIS, the viewer, even another recording), are
// those of the original run at the recorded frames.
//
//   Replay replay(path);                       // reads up to the first frame
//   auto scenario = replay.build();            // a Simulation of ReplayPlayers, initialised
//   ... add I/O handlers to scenario->station, start them, attach
//   while (replay.next()) { pace to replay.time_s(); sim.step(clock); }
//
// The replayed simulation runs at the recorded rate (the run's frame rate / its `every`), so
// snapshot k holds the k-th recorded frame at its recorded time.

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "aerie/core/player.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/record/frame_message.hpp"
#include "aerie/record/mcap.hpp"

namespace aerie::record {

// A player whose state is set from a recording before each frame.
class ReplayPlayer final : public core::Player {
 public:
  static void declare_slots(core::SlotTable<ReplayPlayer>& t);

  std::uint8_t tags() const override;
  std::string role() const override { return role_; }
  void reset(core::Simulation& sim, std::size_t index, std::uint16_t type_index) override;
  void write_detail(std::span<std::byte> detail) const override;

  // Main thread, between frames: the state the next frame publishes.
  void set_recorded(const PlayerFrame& frame) { recorded_ = frame; }

 protected:
  void update_tc(const core::FrameContext& ctx) override;

 private:
  void apply_recorded();
  std::string role_;
  bool uav_ = false;
  PlayerFrame recorded_;
};

class Replay final {
 public:
  // Opens the recording and reads its players, run metadata and first frame; throws
  // FormatError (or BadInput when the file cannot be read) naming the file.
  explicit Replay(const std::string& path);

  // The scenario of ReplayPlayers, initialised with the first frame published as snapshot 0.
  // Throws BadInput when it cannot be built.
  std::unique_ptr<core::LoadedScenario> build();

  // Reads the next recorded frame and hands it to the players; false at the end of the
  // recording (complete or cut short: see truncated()).
  bool next();
  // The frame last read (the first one after construction).
  const FrameMessage& frame() const { return frame_; }
  double time_s() const { return frame_.time_s; }
  const PlayersMessage& players() const { return players_; }
  double recorded_rate_hz() const { return recorded_rate_hz_; }
  double reference_lat_rad() const { return ref_lat_rad_; }
  double reference_lon_rad() const { return ref_lon_rad_; }
  bool truncated() const { return reader_.truncated(); }
  std::uint64_t frames_read() const { return frames_read_; }

 private:
  bool read_frame();
  void hand_to_players();

  std::string path_;
  std::ifstream in_;
  McapReader reader_;
  PlayersMessage players_;
  FrameMessage frame_;
  McapMessage message_;
  double recorded_rate_hz_ = 50.0;
  double ref_lat_rad_ = 0.0;
  double ref_lon_rad_ = 0.0;
  std::uint64_t frames_read_ = 0;
  std::vector<ReplayPlayer*> by_index_;  // the frame's players, in order
  core::LoadedScenario* scenario_ = nullptr;
};

}  // namespace aerie::record
