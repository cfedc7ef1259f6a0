#include "aerie/flight/swarm_outputs.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "aerie/base/json_text.hpp"
#include "aerie/base/units.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/navigation.hpp"
#include "aerie/flight/tags.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {

namespace {
const core::Registration<RunMetric, core::Component> kRunMetricType{
    "RunMetric",
    "A user's behaviour metric of a run (run_metric.hpp): fed every frame, its values join the "
    "run's metrics file and aerie experiment's CSVs."};
const core::Registration<SummaryWriter, core::IoHandler> kSummaryWriterType{
    "SummaryWriter",
    "The swarm summary (minimum separation, near misses, radius, groups, losses) from every "
    "frame: printed at the end and written as JSON to `file`."};
const core::Registration<TrajectoryWriter, core::FileHandler> kTrajectoryWriterType{
    "TrajectoryWriter",
    "Writes every UAV's position and attitude as CSV every 1/rate seconds of simulated time."};
}  // namespace

// ---- SummaryWriter -----------------------------------------------------------------------------

void SummaryWriter::declare_slots(core::SlotTable<SummaryWriter>& t) {
  t.string("file", &SummaryWriter::file_, "JSON file for the summary (none: printed only)");
  t.boolean("print", &SummaryWriter::print_, "Print the summary at the end of the run");
  t.string("metricsFile", &SummaryWriter::metrics_file_,
           "JSON file for the run's metrics, written only when the run ends (aerie experiment)");
  t.list("metrics", &SummaryWriter::metrics_,
         "User metrics (RunMetric types) fed every frame; their values join the metrics file");
  t.distance("nearMiss", &SummaryWriter::near_miss_m_,
             "Separation below which two UAVs count as a near miss")
      .range(0.1, 1e4);
}

std::vector<std::filesystem::path> SummaryWriter::output_paths() const {
  std::vector<std::filesystem::path> paths;
  if (!file_.empty()) paths.emplace_back(file_);
  if (!metrics_file_.empty()) paths.emplace_back(metrics_file_);
  return paths;
}

void SummaryWriter::add_metric(std::unique_ptr<RunMetric> metric) {
  const std::string label(metric->type_name());
  metrics_.push_back(static_cast<RunMetric*>(adopt(std::move(metric), "metrics", label)));
}

void SummaryWriter::open(const core::Simulation& sim) {
  settings_.near_miss_m = near_miss_m_;
  summary_ = SwarmSummary(settings_);
  swarming_.clear();
  routes_ = nlohmann::json::array();
  any_uav_ = false;
  for (const core::Player* p : sim.players()) {
    const auto* uav = dynamic_cast<const UAV*>(p);
    any_uav_ = any_uav_ || uav != nullptr;
    swarming_.push_back(uav != nullptr && uav->agent() != nullptr ? 1 : 0);
    if (uav == nullptr || uav->navigation() == nullptr) continue;
    // The routes, so that a plot can mark the waypoints the navigators fly to.
    nlohmann::json points = nlohmann::json::array();
    for (const DynamicWaypoint& w : uav->navigation()->route()) {
      points.push_back({w.ned_m.x, w.ned_m.y, w.geodetic.alt_m});
    }
    routes_.push_back({{"id", uav->id()}, {"north_east_alt_m", std::move(points)}});
  }
  for (RunMetric* m : metrics_) m->begin(sim);
  services_ = sim.services();
  if (!file_.empty()) out_.open(file_);
}

void SummaryWriter::on_snapshot(const core::Snapshot& snap, const core::FrameRecord& /*t*/) {
  for (RunMetric* m : metrics_) m->observe(snap);
  if (!any_uav_) return;
  frame_.time_s = snap.time_s();
  std::size_t n = 0;
  for (const core::PlayerState& p : snap.players()) n += is_uav(p) ? 1 : 0;
  frame_.resize(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const core::PlayerState& p = snap[i];
    if (!is_uav(p)) continue;
    frame_.ids[k] = p.id;
    frame_.positions_ned_m[k] = p.pos_ned_m;
    frame_.velocities_ned_mps[k] = p.vel_ned_mps;
    frame_.altitude_agl_m[k] = p.alt_m;  // terrain at 0 m MSL, as the flight model has it
    frame_.swarming[k] = i < swarming_.size() ? swarming_[i] : 0;
    frame_.failed[k] = p.alive() ? 0 : 1;
    ++k;
  }
  summary_.observe(frame_);
}

void SummaryWriter::on_finish(const core::RunReport& report) {
  // An interrupted run has no metrics file: an experiment that resumes runs it again.
  if (!metrics_file_.empty() && !report.info.interrupted) {
    const std::string e = write_metrics();
    if (!e.empty()) fail(e);
  }
  if (!out_.is_open()) return;
  nlohmann::json j = summary_.to_json();
  j["routes"] = routes_;
  for (const core::Service* service : services_) {
    const std::string key = service->summary_key();
    if (!key.empty()) j[key] = nlohmann::json::parse(service->summary_json(), nullptr, false);
  }
  out_.write(json_text(j) + "\n");
  const std::string e = out_.close();
  if (!e.empty()) fail(e);
}

std::string SummaryWriter::write_metrics() const {
  nlohmann::json values = nlohmann::json::object();
  auto put = [&values](const std::string& name, double v) {
    values[name] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  for (const auto& [name, v] : summary_.metrics()) put(name, v);
  // A user's metrics and the services' (hardware in the loop): checked names, no clashes.
  auto put_checked = [&values, &put](const std::string& source,
                                     const std::vector<RunMetric::Value>& named) -> std::string {
    for (const auto& [name, v] : named) {
      const bool word = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
      });
      if (!word || values.contains(name)) {
        std::string why = "metric ";
        why.append(source).append(": '").append(name);
        return why.append(!word ? "' is not a metric name (letters, digits and '_' only)"
                                : "' is already a metric of this run");
      }
      put(name, v);
    }
    return {};
  };
  for (const RunMetric* m : metrics_) {
    std::string e = put_checked(std::string(m->type_name()), m->values());
    if (!e.empty()) return e;
  }
  for (const core::Service* service : services_) {
    std::string e =
        put_checked("of service '" + service->summary_key() + "'", service->run_metrics());
    if (!e.empty()) return e;
  }
  const std::filesystem::path final_path(metrics_file_);
  std::filesystem::path part = final_path;
  part += ".part";
  core::OutputFile out;
  out.open(part);
  out.write(json_text(nlohmann::json{{"metrics", values}}) + "\n");
  std::string e = out.close();
  if (!e.empty()) return e;
  std::error_code ec;
  std::filesystem::rename(part, final_path, ec);
  return ec ? metrics_file_ + ": " + ec.message() : std::string();
}

std::string SummaryWriter::console_report() const {
  return print_ && any_uav_ ? summary_.to_text() : std::string();
}

// ---- TrajectoryWriter --------------------------------------------------------------------------

void TrajectoryWriter::declare_slots(core::SlotTable<TrajectoryWriter>& t) {
  t.frequency("rate", &TrajectoryWriter::rate_hz_, "Rows per UAV per simulated second")
      .range(1e-3, 1e4);
}

void TrajectoryWriter::open(const core::Simulation& sim) {
  // Every stride-th frame: at 50 Hz and 1 Hz, frames 0, 50, 100... (t = 0, 1, 2 s).
  stride_ = static_cast<std::uint64_t>(
      std::max(1.0, std::round(sim.frame_rate_hz() / std::max(rate_hz_, 1e-9))));
  rows_ = 0;
  roles_.clear();
  for (const core::Player* p : sim.players()) {
    const auto* uav = dynamic_cast<const UAV*>(p);
    roles_.push_back(uav != nullptr ? uav->role() : std::string("player"));
  }
  out_.open(file_);
  out_.write(
      "time_s,id,role,lat_deg,lon_deg,alt_m,north_m,east_m,down_m,phi_deg,theta_deg,psi_deg,"
      "tas_mps\n");
}

namespace {
// A heading as printed with 4 decimals, in [0, 360): -0.00001 is 0.0000, not 360.0000.
double heading_deg_0_360(double psi_rad) {
  double h = std::fmod(units::rad_to_deg(psi_rad), 360.0);
  if (h < 0.0) h += 360.0;
  h = std::round(h * 1e4) / 1e4;
  return h >= 360.0 ? h - 360.0 : h;
}
}  // namespace

void TrajectoryWriter::on_snapshot(const core::Snapshot& snap, const core::FrameRecord& /*t*/) {
  using units::rad_to_deg;
  std::array<char, 320> line{};
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const core::PlayerState& p = snap[i];
    if (!is_uav(p)) continue;
    const char* role = i < roles_.size() ? roles_[i].c_str() : "uav";
    const int len = std::snprintf(
        line.data(), line.size(), "%.3f,%u,%s,%.9f,%.9f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.3f\n",
        snap.time_s(), p.id, role, rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), p.alt_m,
        p.pos_ned_m.x, p.pos_ned_m.y, p.pos_ned_m.z, rad_to_deg(p.phi_rad), rad_to_deg(p.theta_rad),
        heading_deg_0_360(p.psi_rad), p.tas_mps);
    if (len < 0 || static_cast<std::size_t>(len) >= line.size()) continue;  // a role too long
    out_.write(std::string_view(line.data(), static_cast<std::size_t>(len)));
    ++rows_;
  }
}

void TrajectoryWriter::on_finish(const core::RunReport& /*report*/) {
  const std::string e = out_.close();
  if (!e.empty()) fail(e);
}

}  // namespace aerie::flight
