#include "aerie/core/frame_stats.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "aerie/base/json_text.hpp"
#include "aerie/core/phase_timer.hpp"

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

namespace {
nlohmann::ordered_json stats_object(const StatsSummary& s, const RunInfo& info) {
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
  return j;
}

nlohmann::ordered_json phase_object(const PhaseStat& p) {
  return {{"mean", p.mean_ms}, {"p50", p.p50_ms}, {"p99", p.p99_ms}};
}
}  // namespace

std::string stats_json(const StatsSummary& s, const RunInfo& info) {
  return json_text(stats_object(s, info)) + "\n";
}

std::string stats_json(const StatsSummary& s, const RunInfo& info, const PhaseSummary& phases) {
  nlohmann::ordered_json j = stats_object(s, info);
  nlohmann::ordered_json p;
  p["sample_every"] = phases.sample_every;
  p["frames"] = phases.frames;
  p["update"] = phase_object(phases.update);
  for (const PhaseStat& ph : phases.phases) p[ph.name] = phase_object(ph);
  j["phases_ms"] = p;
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

namespace aerie::core {

PhaseSummary PhaseRecorder::summarize(std::uint64_t sample_every) const {
  PhaseSummary out;
  out.sample_every = sample_every;
  out.frames = samples_.size();
  if (samples_.empty()) return out;
  const std::vector<std::string> names = phase_names();
  std::vector<std::int64_t> values(samples_.size());
  auto stat = [&](std::string name, bool in_update) {
    PhaseStat p;
    p.name = std::move(name);
    p.in_update = in_update;
    double sum = 0.0;
    for (const std::int64_t v : values) sum += ms(v);
    p.mean_ms = sum / static_cast<double>(values.size());
    std::sort(values.begin(), values.end());
    p.p50_ms = ms(percentile(values, 50.0));
    p.p99_ms = ms(percentile(values, 99.0));
    return p;
  };
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    std::int64_t update = 0;
    for (std::size_t id = 0; id < kMaxPhases; ++id) {
      if (!phase_after_update(static_cast<PhaseId>(id))) update += samples_[k][id];
    }
    values[k] = update;
  }
  out.update = stat("update", true);
  for (std::size_t id = 0; id < kMaxPhases && id < names.size(); ++id) {
    bool any = false;
    for (std::size_t k = 0; k < samples_.size(); ++k) {
      values[k] = samples_[k][id];
      any = any || values[k] != 0;
    }
    // The core's phases always appear (a zero says it did not happen); others when used.
    if (any || id <= phases::kPrefetch) {
      out.phases.push_back(stat(names[id], !phase_after_update(static_cast<PhaseId>(id))));
    }
  }
  return out;
}

std::string phases_report(const PhaseSummary& phases) {
  if (phases.frames == 0) return {};
  std::string line = "phases ms (mean of " + std::to_string(phases.frames) + " timed frames):";
  std::array<char, 64> item{};
  for (const PhaseStat& p : phases.phases) {
    std::snprintf(item.data(), item.size(), " %s %.3g", p.name.c_str(), p.mean_ms);
    line += item.data();
  }
  return line + "\n";
}

}  // namespace aerie::core
