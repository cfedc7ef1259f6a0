#pragma once
// A recording as CSV for pandas or a spreadsheet (`aerie export FILE.mcap --csv OUT.csv`):
// one row per player per recorded frame, in frame order then player order, with a header.
// Angles in degrees, SI otherwise; the waypoint and vector columns are empty where the
// recording says they are not valid (a navigator has no Reynolds vectors).

#include <cstdint>
#include <string>

namespace aerie::record {

struct ExportResult {
  std::uint64_t frames = 0;
  std::uint64_t rows = 0;
  bool truncated = false;  // the recording was cut short (every complete chunk was exported)
};

// The CSV header line (with its newline).
std::string export_csv_header();

// Reads `mcap` and writes `csv`. Throws FormatError (a broken recording) or BadInput (a file
// that cannot be read or written), each naming the file.
ExportResult export_csv(const std::string& mcap, const std::string& csv);

}  // namespace aerie::record
