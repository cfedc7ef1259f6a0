#pragma once
// Values worked out from the slots a step stored, for the two readers that do so:
// AircraftModel::shared_value (a derived slot nobody made the step store) and
// AircraftModel::vehicle_data (the vehicle interface). One expression each, so the two give the
// same bits; the step itself computes the same from its locals (aircraft_step.cpp, run_forces).

#include "aerie/base/units.hpp"
#include "aerie/base/vec3.hpp"
#include "aerie/fdm/jsbsim_units.hpp"
#include "aerie/fdm/model_slots.hpp"

namespace aerie::fdm::stored {

inline double alpha_deg(const double* p, const ModelSlots& sl) {
  return p[sl.alpha] * units::kRadToDeg;
}
inline double beta_deg(const double* p, const ModelSlots& sl) {
  return p[sl.beta] * units::kRadToDeg;
}
inline double vtrue_kts(const double* p, const ModelSlots& sl) {
  return p[sl.vt_fps] * jsbsim::kFpsToKts;
}
// Aerodynamic + propulsion + gear, in the step's order.
inline Vec3 total_force(const double* p, const ModelSlots& sl) {
  return Vec3{p[sl.fbx_aero], p[sl.fby_aero], p[sl.fbz_aero]} +
         Vec3{p[sl.fbx_prop], p[sl.fby_prop], p[sl.fbz_prop]} +
         Vec3{p[sl.fbx_gear], p[sl.fby_gear], p[sl.fbz_gear]};
}

}  // namespace aerie::fdm::stored
