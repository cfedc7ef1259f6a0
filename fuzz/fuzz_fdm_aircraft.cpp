// libFuzzer target: an arbitrary JSBSim aircraft document through the aircraft loader and, when
// it loads, a few steps of flight. Loading must report problems, never crash; stepping a model
// that loaded must not crash either (a non-finite state only marks the aircraft failed).
// Engines are looked up in aircraft/rascal110/Engines. Seeds: fuzz/corpus/fdm_aircraft/.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "aerie/fdm/aircraft.hpp"

#ifndef AERIE_SOURCE_DIR
#define AERIE_SOURCE_DIR "."
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  aerie::fdm::LoadReport report;
  auto model = aerie::fdm::AircraftModel::load_string(
      text, std::string(AERIE_SOURCE_DIR) + "/aircraft/rascal110", report);
  if (!model) return 0;
  aerie::fdm::AircraftState s = model->make_state();
  aerie::fdm::InitialState ic;
  ic.lat_deg = 39.0;
  ic.lon_deg = -105.0;
  ic.alt_msl_ft = 3000.0;
  ic.uvw_fps = {70.0, 0.0, 2.0};
  ic.prop_rpm = 4000.0;
  ic.controls.throttle = 0.5;
  model->initialize(s, ic);
  for (int i = 0; i < 20; ++i) model->step(s, 1.0 / 120.0);
  (void)model->data(s);
  return 0;
}
