#include "aerie/core/frame_stats.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "aerie/base/json_text.hpp"

namespace aerie::core {

namespace {
constexpr double kNsPerMs = 1e6;

double ms(std::int64_t ns) {
  return static_cast<double>(ns) / kNsPerMs;
}

// The nearest-rank percentile of sorted values.
std::int64_t percentile(const std::vector<std::int64_t>& sorted, double p) {
  if (sorted.empty()) return 0;
  const auto rank =
      static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}
}  // namespace

std::int64_t histogram_bin_ms(std::int64_t update_ns) {
  constexpr auto kNs = static_cast<std::int64_t>(kNsPerMs);
  if (update_ns <= 0) return 0;
  return (update_ns + kNs - 1) / kNs;
}

StatsSummary FrameStats::summarize() const {
  StatsSummary s;
  s.frames = records_.size();
  s.frame_period_ms = period_s_ * 1e3;
  if (records_.empty()) return s;
  const double period_ns = period_s_ * 1e9;
  std::vector<std::int64_t> durations;
  durations.reserve(records_.size());
  std::uint64_t n_rt = 0;
  double sum_ms = 0.0;
  std::int64_t max_lag = 0;
  for (const auto& r : records_) {
    durations.push_back(r.update_ns);
    if (static_cast<double>(r.update_ns) <= period_ns) ++n_rt;
    if (r.late) ++s.late_frames;
    max_lag = std::max(max_lag, r.lag_ns);
    sum_ms += ms(r.update_ns);
    ++s.histogram_ms[histogram_bin_ms(r.update_ns)];
  }
  std::sort(durations.begin(), durations.end());
  s.p_rt_percent = 100.0 * static_cast<double>(n_rt) / static_cast<double>(records_.size());
  s.max_lag_ms = ms(max_lag);
  s.mean_ms = sum_ms / static_cast<double>(records_.size());
  s.p50_ms = ms(percentile(durations, 50.0));
  s.p99_ms = ms(percentile(durations, 99.0));
  s.max_ms = ms(durations.back());
  return s;
}

std::string stats_json(const StatsSummary& s, const RunInfo& info) {
  nlohmann::ordered_json j;
  j["frames"] = s.frames;
  j["frame_period_ms"] = s.frame_period_ms;
  j["p_rt_percent"] = s.p_rt_percent;
  j["late_frames"] = s.late_frames;
  j["max_lag_ms"] = s.max_lag_ms;
  j["update_ms"] = {{"mean", s.mean_ms}, {"p50", s.p50_ms}, {"p99", s.p99_ms}, {"max", s.max_ms}};
  nlohmann::ordered_json hist = nlohmann::ordered_json::object();
  for (const auto& [bin, count] : s.histogram_ms) hist[std::to_string(bin)] = count;
  j["histogram_ms"] = hist;
  j["players"] = info.players;
  j["threads"] = {{"tc", info.tc_threads}, {"bg", info.bg_threads}};
  j["mode"] = info.realtime ? "realtime" : "fast";
  j["seed"] = info.seed;
  j["duration_s"] = info.sim_duration_s;
  j["wall_s"] = info.wall_duration_s;
  j["interrupted"] = info.interrupted;
  j["scenario"] = info.scenario;  // a file name: any bytes
  return json_text(j) + "\n";
}

std::string frames_csv_header() {
  return "frame,sim_time_s,update_ms,lag_ms,late\n";
}

std::string frames_csv_row(const FrameRecord& r) {
  std::array<char, 128> line{};
  std::snprintf(line.data(), line.size(), "%llu,%.6f,%.6f,%.6f,%d\n",
                static_cast<unsigned long long>(r.frame), r.sim_time_s, ms(r.update_ns),
                ms(r.lag_ns), r.late ? 1 : 0);
  return line.data();
}

void write_frames_csv(std::ostream& out, const std::vector<FrameRecord>& records) {
  out << frames_csv_header();
  for (const auto& r : records) out << frames_csv_row(r);
}

std::string stats_report(const StatsSummary& s) {
  std::array<char, 512> buf{};
  std::snprintf(buf.data(), buf.size(),
                "frames %llu (period %.3f ms)\n"
                "P_rt %.2f%%\n"
                "update ms: mean %.4g  p50 %.4g  p99 %.4g  max %.4g\n"
                "late frames %llu, max lag %.3f ms\n",
                static_cast<unsigned long long>(s.frames), s.frame_period_ms, s.p_rt_percent,
                s.mean_ms, s.p50_ms, s.p99_ms, s.max_ms,
                static_cast<unsigned long long>(s.late_frames), s.max_lag_ms);
  return buf.data();
}

}  // namespace aerie::core
