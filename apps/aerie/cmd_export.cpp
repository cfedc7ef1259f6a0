// `aerie export FILE.mcap --csv OUT.csv`: a recording's trajectories as CSV.
#include <iostream>
#include <memory>
#include <string>

#include "aerie/core/errors.hpp"
#include "aerie/record/export_csv.hpp"
#include "aerie/record/frame_message.hpp"
#include "command.hpp"

namespace aerie::app {
namespace {

struct ExportArgs {
  std::string file;
  std::string csv;
};

CommandRun add_export(CLI::App& sub) {
  auto a = std::make_shared<ExportArgs>();
  sub.add_option("file", a->file, "The recording (aerie run --record)")
      ->required()
      ->type_name("FILE.mcap");
  sub.add_option("--csv", a->csv, "Write one row per player per recorded frame to OUT.csv")
      ->required()
      ->type_name("OUT.csv");
  sub.footer(
      "Columns: time_s, frame, id, callsign, alive, lat_deg, lon_deg, alt_m, north_m, east_m, "
      "down_m, vn_mps, ve_mps, vd_mps, roll_deg, pitch_deg, yaw_deg, airspeed_mps, mode, the "
      "dynamic waypoint (NED) and, for swarming UAVs, the neighbour count and the Reynolds "
      "vectors S, A, C and their weighted sum (empty where not valid). A recording cut short "
      "(a killed run) is exported up to its last complete chunk.");
  return [a]() -> int {
    try {
      const record::ExportResult r = record::export_csv(a->file, a->csv);
      std::cout << "wrote " << r.rows << " rows (" << r.frames << " frames) to " << a->csv << '\n';
      if (r.truncated) {
        std::cout << "note: " << a->file
                  << " is cut short (no footer): exported every complete chunk\n";
      }
      return kExitOk;
    } catch (const record::FormatError& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      return kExitBadInput;
    } catch (const core::BadInput& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      return kExitBadInput;
    }
  };
}

const CommandRegistration kExport{"export", "Write a recording's trajectories as CSV", add_export};

}  // namespace
}  // namespace aerie::app
