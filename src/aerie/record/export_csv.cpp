#include "aerie/record/export_csv.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

#include "aerie/base/units.hpp"
#include "aerie/core/errors.hpp"
#include "aerie/core/output_file.hpp"
#include "aerie/record/frame_message.hpp"
#include "aerie/record/mcap.hpp"

namespace aerie::record {

namespace {
const char* mode_name(Mode m) {
  switch (m) {
    case Mode::None:
      return "none";
    case Mode::Waypoint:
      return "waypoint";
    case Mode::Route:
      return "route";
    case Mode::Loiter:
      return "loiter";
  }
  return "none";
}

// A text cell, quoted when it holds a comma, a quote or a line break.
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// "%.3f" of each component, or empty cells.
void vec(std::string& row, const Vec3& v, bool valid) {
  std::array<char, 96> b{};
  if (valid) {
    std::snprintf(b.data(), b.size(), ",%.3f,%.3f,%.3f", v.x, v.y, v.z);
    row += b.data();
  } else {
    row += ",,,";
  }
}
}  // namespace

std::string export_csv_header() {
  return "time_s,frame,id,callsign,alive,lat_deg,lon_deg,alt_m,north_m,east_m,down_m,vn_mps,"
         "ve_mps,vd_mps,roll_deg,pitch_deg,yaw_deg,airspeed_mps,mode,waypoint_north_m,"
         "waypoint_east_m,waypoint_down_m,neighbours,separation_north_m,separation_east_m,"
         "separation_down_m,alignment_north_mps,alignment_east_mps,alignment_down_mps,"
         "cohesion_north_m,cohesion_east_m,cohesion_down_m,result_north_m,result_east_m,"
         "result_down_m\n";
}

ExportResult export_csv(const std::string& mcap, const std::string& csv) {
  std::ifstream in(mcap, std::ios::binary);
  if (!in) throw core::BadInput("cannot read " + mcap + ": " + std::strerror(errno));
  McapReader reader(in, mcap);
  core::OutputFile out;
  out.open(csv);
  out.write(export_csv_header());
  ExportResult result;
  std::map<std::uint32_t, std::string> callsigns;
  McapMessage m;
  FrameMessage f;
  std::string row;
  std::array<char, 512> b{};
  using units::rad_to_deg;
  while (reader.next(m)) {
    const std::string& topic = reader.channels().at(m.channel_id).topic;
    if (topic == kPlayersTopic) {
      for (const PlayerInfo& p : decode_players(m.data).players) callsigns[p.id] = cell(p.callsign);
      continue;
    }
    if (topic != kFrameTopic) continue;
    decode_frame(m.data, f);
    ++result.frames;
    for (const PlayerFrame& p : f.players) {
      const auto c = callsigns.find(p.id);
      std::snprintf(b.data(), b.size(),
                    "%.3f,%llu,%u,%s,%d,%.9f,%.9f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,"
                    "%.4f,%.3f,%s",
                    f.time_s, static_cast<unsigned long long>(f.frame), p.id,
                    c == callsigns.end() ? "" : c->second.c_str(), p.alive() ? 1 : 0,
                    rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), p.alt_m, p.pos_ned_m.x,
                    p.pos_ned_m.y, p.pos_ned_m.z, p.vel_ned_mps.x, p.vel_ned_mps.y, p.vel_ned_mps.z,
                    rad_to_deg(p.roll_rad), rad_to_deg(p.pitch_rad), rad_to_deg(p.yaw_rad),
                    p.airspeed_mps, mode_name(p.mode));
      row = b.data();
      vec(row, p.waypoint_ned_m, p.waypoint_valid);
      row += p.vectors_valid ? "," + std::to_string(p.neighbours) : ",";
      vec(row, p.separation_m, p.vectors_valid);
      vec(row, p.alignment_mps, p.vectors_valid);
      vec(row, p.cohesion_m, p.vectors_valid);
      vec(row, p.result_m, p.vectors_valid);
      row += '\n';
      out.write(row);
      ++result.rows;
    }
  }
  result.truncated = reader.truncated();
  const std::string e = out.close();
  if (!e.empty()) throw core::BadInput(e);
  return result;
}

}  // namespace aerie::record
