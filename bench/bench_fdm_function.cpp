// Cost of the compiled JSBSim building blocks: every aerodynamic <function> of our Rascal 110
// (aircraft/rascal110/rascal110.xml) evaluated once, as one aircraft-step needs them; the
// Rascal's flight control system pass; and single table lookups.
// Run: build/bin/bench_fdm_function
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "aerie/fdm/fcs.hpp"
#include "aerie/fdm/function.hpp"
#include "aerie/fdm/table.hpp"
#include "aerie/fdm/xml.hpp"

namespace {

using namespace aerie::fdm;

struct Loaded {
  LoadReport report;
  XmlDocument doc;
  PropertyCatalog catalog;
  std::vector<Function> aero;
  FlightControlSystem fcs;
  std::vector<double> props;
  bool ok = false;

  Loaded() {
    doc = XmlDocument::load_file(
        std::string(AERIE_SOURCE_DIR) + "/aircraft/rascal110/rascal110.xml", report);
    if (!doc.ok()) return;
    for (pugi::xpath_node x : doc.root().select_nodes("aerodynamics//function")) {
      aero.push_back(Function::compile(x.node(), doc, catalog, report));
    }
    fcs = FlightControlSystem::load({doc.root().child("flight_control")}, doc,
                                    doc.path().parent_path(), catalog, report);
    props = catalog.initial_values();
    // A cruise-like point: every property gets a small distinct value; the ones the tables
    // look up get values inside their ranges.
    for (std::size_t i = 0; i < props.size(); ++i) props[i] = 0.01 * static_cast<double>(i % 7);
    auto set = [&](const char* n, double v) {
      if (auto id = catalog.find(n)) props[*id] = v;
    };
    set("aero/qbar-psf", 5.3);
    set("aero/alpha-rad", 0.0136);
    set("aero/beta-rad", 0.001);
    set("velocities/mach", 0.07);
    fcs.initialize(props.data());
    ok = !report.has_errors() && !aero.empty();
  }
};

Loaded& rascal() {
  static Loaded l;
  return l;
}

void BM_RascalAeroFunctions(benchmark::State& state) {
  Loaded& l = rascal();
  if (!l.ok) {
    state.SkipWithError(("Rascal did not load: " + l.report.format()).c_str());
    return;
  }
  double* p = l.props.data();
  for (auto _ : state) {
    double total = 0.0;
    for (const Function& f : l.aero) total += f.eval_and_store(p);
    benchmark::DoNotOptimize(total);
    benchmark::ClobberMemory();
  }
  state.counters["functions"] = static_cast<double>(l.aero.size());
  state.counters["ns_per_function"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(l.aero.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RascalAeroFunctions);

void BM_RascalFlightControl(benchmark::State& state) {
  Loaded& l = rascal();
  if (!l.ok) {
    state.SkipWithError("Rascal did not load");
    return;
  }
  double* p = l.props.data();
  for (auto _ : state) {
    l.fcs.run(p, 1.0 / 120);
    benchmark::ClobberMemory();
  }
  state.counters["components"] = static_cast<double>(l.fcs.component_count());
}
BENCHMARK(BM_RascalFlightControl);

void BM_Table2D(benchmark::State& state) {
  LoadReport report;
  PropertyCatalog catalog;
  XmlDocument doc = XmlDocument::load_string(
      "<table><independentVar lookup=\"row\">r</independentVar>"
      "<independentVar lookup=\"column\">c</independentVar><tableData>\n"
      "      0   0.1 0.2 0.3 0.4 0.5\n"
      "-0.2  1   2   3   4   5   6\n"
      " 0.0  2   3   4   5   6   7\n"
      " 0.2  3   4   5   6   7   8\n"
      " 0.4  4   5   6   7   8   9\n"
      "</tableData></table>",
      "bench.xml", report);
  const std::optional<Table> t = Table::compile(doc.root(), doc, catalog, report);
  if (!t) {
    state.SkipWithError("table did not compile");
    return;
  }
  double row = -0.3;
  for (auto _ : state) {
    row += 0.001;
    if (row > 0.5) row = -0.3;
    benchmark::DoNotOptimize(t->lookup(row, 0.27));
  }
}
BENCHMARK(BM_Table2D);

}  // namespace

BENCHMARK_MAIN();
