// libFuzzer target for the JSBSim function/table/FCS compilers: any bytes must give a compiled
// program or LoadReport diagnostics, never a crash, a hang or undefined behaviour, and the
// compiled program must evaluate safely on any property values (0, +-1, NaN, infinities).
// An FCS document is loaded and run too, except when it names files (the input is untrusted
// and must not reach the file system).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "aerie/fdm/fcs.hpp"
#include "aerie/fdm/function.hpp"
#include "aerie/fdm/table.hpp"
#include "aerie/fdm/xml.hpp"

namespace {

constexpr double kValues[] = {0.0,
                              1.0,
                              -1.0,
                              0.5,
                              1e300,
                              -1e-300,
                              std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              2147483648.0};

void fill(std::vector<double>& props, std::size_t pattern) {
  for (std::size_t i = 0; i < props.size(); ++i) {
    props[i] = kValues[(i + pattern) % (sizeof(kValues) / sizeof(kValues[0]))];
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aerie::fdm;
  if (size > (1U << 16)) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  LoadReport report;
  XmlDocument doc = XmlDocument::load_string(text, "fuzz.xml", report);
  if (!doc.ok()) {
    if (!report.has_errors()) __builtin_trap();  // a failed parse must say why
    return 0;
  }
  PropertyCatalog catalog;
  const pugi::xml_node root = doc.root();
  const std::string_view name = root.name();
  Function f;
  if (name == "table") {
    f = Function::compile_table(root, doc, catalog, report);
    if (auto t = Table::compile(root, doc, catalog, report, "3")) {
      (void)t->lookup(0.5);
      (void)t->lookup(-1e300, 1e300);
      (void)t->lookup(std::nan(""), 0.0, 1.0);
      (void)t->min_value();
    }
  } else if (name == "function") {
    f = Function::compile(root, doc, catalog, report, "1");
  } else {
    f = Function::compile_expression(root, doc, catalog, report);
  }
  FlightControlSystem fcs;
  const bool fcs_doc = name == "flight_control" || name == "system" || name == "autopilot";
  if (fcs_doc && text.find("file") == std::string_view::npos) {
    fcs = FlightControlSystem::load({root}, doc, "/nonexistent-aerie-fuzz", catalog, report);
  }
  catalog.report_unwritten(report);
  (void)report.format();
  if (f.stack_depth() > Function::kMaxStack) __builtin_trap();

  std::vector<double> props = catalog.initial_values();
  for (std::size_t pattern = 0; pattern < 3; ++pattern) {
    fill(props, pattern);
    (void)f.eval(props.data());
    (void)f.eval_and_store(props.data());
    fcs.initialize(props.data());
    for (int step = 0; step < 4; ++step) fcs.run(props.data(), step == 3 ? 0.0 : 0.01, step == 2);
  }
  return 0;
}
