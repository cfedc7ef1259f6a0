#include "aerie/experiment/experiment.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "aerie/experiment/aggregate.hpp"

namespace aerie::experiment {

namespace fs = std::filesystem;
using nlohmann::json;

json Spec::to_json() const {
  json vary = json::array();
  for (const Factor& f : factors) vary.push_back({{"name", f.name}, {"values", f.values}});
  json j = {{"scenario", scenario}, {"defines", defines},      {"includes", includes},
            {"plugins", plugins},   {"metrics", metric_types}, {"vary", vary},
            {"seeds", seeds},       {"duration_s", duration_s}};
  // Only when set: an experiment.json written before the field existed still matches.
  if (summaries) j["summaries"] = true;
  return j;
}

Spec Spec::from_json(const json& j) {
  auto need = [&j](const char* key) -> const json& {
    if (!j.is_object() || !j.contains(key)) {
      throw std::invalid_argument(std::string("no '") + key + "'");
    }
    return j.at(key);
  };
  Spec s;
  try {
    s.scenario = need("scenario").get<std::string>();
    s.defines = need("defines").get<std::vector<std::string>>();
    s.includes = need("includes").get<std::vector<std::string>>();
    s.plugins = need("plugins").get<std::vector<std::string>>();
    s.metric_types = need("metrics").get<std::vector<std::string>>();
    for (const json& f : need("vary")) {
      s.factors.push_back(
          {f.at("name").get<std::string>(), f.at("values").get<std::vector<std::string>>()});
    }
    s.seeds = need("seeds").get<std::vector<std::uint64_t>>();
    s.duration_s = need("duration_s").get<double>();
    s.summaries = j.value("summaries", false);
  } catch (const json::exception& e) {
    throw std::invalid_argument(e.what());
  }
  return s;
}

fs::path metrics_path(const fs::path& dir, const PlannedRun& run) {
  return dir / run.folder / "metrics.json";
}

fs::path summary_path(const fs::path& dir, const PlannedRun& run) {
  return dir / run.folder / "summary.json";
}

bool run_done(const fs::path& dir, const PlannedRun& run) {
  std::error_code ec;
  return fs::is_regular_file(metrics_path(dir, run), ec);
}

std::vector<std::string> run_argv(const Spec& spec, const PlannedRun& run, const std::string& aerie,
                                  const fs::path& dir) {
  std::vector<std::string> a{aerie, "run", spec.scenario};
  for (const std::string& i : spec.includes) a.insert(a.end(), {"-I", i});
  for (const std::string& p : spec.plugins) a.insert(a.end(), {"--plugin", p});
  for (const std::string& d : spec.defines) a.insert(a.end(), {"-D", d});
  for (const auto& [name, value] : run.point) {
    std::string define = name;
    define += '=';
    define += value;
    a.insert(a.end(), {"-D", define});
  }
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.17g", spec.duration_s);
  a.insert(a.end(), {"--seed", std::to_string(run.seed), "--duration", duration, "--fast",
                     "--quiet", "--metrics", metrics_path(dir, run).string()});
  for (const std::string& m : spec.metric_types) a.insert(a.end(), {"--metric", m});
  if (spec.summaries) a.insert(a.end(), {"--summary", summary_path(dir, run).string()});
  return a;
}

std::string shell_quote(std::string_view word) {
  std::string q = "'";
  for (char c : word) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string plan_line(const std::vector<std::string>& argv, const fs::path& run_dir) {
  std::string line = "mkdir -p " + shell_quote(run_dir.string()) + " &&";
  for (const std::string& a : argv) line += " " + shell_quote(a);
  return line + " > " + shell_quote((run_dir / "log.txt").string()) + " 2>&1";
}

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return {};
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

namespace {

std::map<std::string, double> read_metrics(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("metrics") || !j["metrics"].is_object()) {
    throw std::runtime_error(file.string() + ": no \"metrics\" object");
  }
  std::map<std::string, double> m;
  for (const auto& [name, v] : j["metrics"].items()) {
    if (v.is_number()) {
      m[name] = v.get<double>();
    } else if (v.is_null()) {
      m[name] = std::numeric_limits<double>::quiet_NaN();
    } else {
      throw std::runtime_error(file.string() + ": metric '" + name + "' is not a number");
    }
  }
  return m;
}

void write_file(const fs::path& path, const std::string& text) {
  // Written aside and renamed: a reader never sees half a CSV.
  fs::path part = path;
  part += ".part";
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(part.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": " + ec.message());
}

}  // namespace

Collected collect(const Spec& spec, const fs::path& dir) {
  const std::vector<PlannedRun> runs = expand(spec.factors, spec.seeds);
  Collected c;
  std::vector<std::pair<const PlannedRun*, std::map<std::string, double>>> done;
  std::set<std::string> names;
  for (const PlannedRun& r : runs) {
    if (!run_done(dir, r)) {
      ++c.missing;
      continue;
    }
    done.emplace_back(&r, read_metrics(metrics_path(dir, r)));
    for (const auto& [name, v] : done.back().second) names.insert(name);
  }
  c.done = done.size();
  c.metrics.assign(names.begin(), names.end());
  const double none = std::numeric_limits<double>::quiet_NaN();

  std::ostringstream rows;
  for (const Factor& f : spec.factors) rows << csv_field(f.name) << ',';
  rows << "seed";
  for (const std::string& m : c.metrics) rows << ',' << csv_field(m);
  rows << '\n';
  for (const auto& [run, values] : done) {
    for (const auto& [name, value] : run->point) rows << csv_field(value) << ',';
    rows << run->seed;
    for (const std::string& m : c.metrics) {
      const auto it = values.find(m);
      rows << ',' << csv_number(it == values.end() ? none : it->second);
    }
    rows << '\n';
  }
  write_file(dir / "runs.csv", rows.str());

  std::ostringstream sum;
  for (const Factor& f : spec.factors) sum << csv_field(f.name) << ',';
  sum << "metric,n,mean,sd,min,max,ci95_low,ci95_high\n";
  std::size_t k = 0;
  while (k < done.size()) {
    // The finished runs of one grid point are adjacent: expand() orders points, then seeds.
    std::size_t end = k;
    while (end < done.size() && done[end].first->point_index == done[k].first->point_index) ++end;
    for (const std::string& m : c.metrics) {
      std::vector<double> values;
      for (std::size_t i = k; i < end; ++i) {
        const auto it = done[i].second.find(m);
        values.push_back(it == done[i].second.end() ? none : it->second);
      }
      const Aggregate a = aggregate(values);
      for (const auto& [name, value] : done[k].first->point) sum << csv_field(value) << ',';
      sum << csv_field(m) << ',' << a.n;
      if (a.n == 0) {
        sum << ",,,,,,\n";
        continue;
      }
      sum << ',' << csv_number(a.mean) << ',' << csv_number(a.sd) << ',' << csv_number(a.min) << ','
          << csv_number(a.max) << ',' << csv_number(a.ci95_low) << ',' << csv_number(a.ci95_high)
          << '\n';
    }
    k = end;
  }
  write_file(dir / "summary.csv", sum.str());
  return c;
}

}  // namespace aerie::experiment
