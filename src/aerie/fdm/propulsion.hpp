#pragma once
// Propulsion as JSBSim's FGPropulsion/FGElectric/FGPropeller/FGThruster compute it: each engine
// produces shaft power, its thruster turns it into a force at the thruster location (with the
// P-factor shift of the acting point), a reaction torque and the gyroscopic moment of the
// spinning propeller; the propeller RPM is integrated by explicit Euler inside the step.
// Supported: electric engines; fixed-pitch, constant-speed and manual variable-pitch
// propellers (C_THRUST/C_POWER tables, optional CT_MACH/CP_MACH, ct/cp factors); direct
// thrusters. Piston, turbine, turboprop and rocket engines are not supported yet.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "aerie/base/vec3.hpp"
#include "aerie/fdm/jsbsim_units.hpp"
#include "aerie/fdm/property.hpp"

namespace aerie::fdm {

// A JSBSim FGTable with one or two lookups (rows, optionally columns), compiled for lookups by
// value: linear interpolation, clamped at the ends.
struct LookupTable {
  std::vector<double> row_bp;
  std::vector<double> col_bp;  // empty for a 1-D table
  std::vector<double> values;  // rows x max(1, cols), row-major

  [[nodiscard]] bool empty() const { return row_bp.empty(); }
  [[nodiscard]] double operator()(double row) const;
  [[nodiscard]] double operator()(double row, double col) const;
  // operator()(row), the row search starting at `hint` (the row of the last lookup, which this
  // one updates; any value is valid): a step's advance ratio barely moves, so one or two
  // comparisons replace the search. The same value, bit for bit.
  [[nodiscard]] double lookup_near(double row, double& hint) const;

  // Where lookup_near() interpolates: row r (bp[r-1] <= row < bp[r], clamped) and the factor f.
  // For a table of two rows or more; any hint is valid, and the hint becomes r.
  struct RowPosition {
    std::uint32_t r = 1;
    double f = 0.0;
  };
  [[nodiscard]] RowPosition row_near(double row, double& hint) const;
  // The value at a row position of a table with the same row breakpoints: lookup_near()'s value.
  [[nodiscard]] double at(RowPosition at) const { return interpolate_rows(at.r, at.f); }

 private:
  [[nodiscard]] double interpolate_rows(std::size_t r, double f) const {
    const std::size_t cols = col_bp.size() > 1 ? col_bp.size() : 1;
    const double a = values[(r - 1) * cols];
    const double b = values[r * cols];
    return a + f * (b - a);
  }
};

struct Propeller {
  double ixx_slug_ft2 = 0.0;
  double diameter_ft = 0.0;
  // Of the diameter, with the operations run_engine() used each step (set with it at load).
  double d4 = 0.0, d5 = 0.0, disk_area_ft2 = 0.0;
  int blades = 2;
  double gear_ratio = 1.0;
  double min_pitch_deg = 0.0, max_pitch_deg = 0.0;
  double min_rpm = 0.0, max_rpm = 0.0;
  bool constant_speed = false;
  double ct_factor = 1.0, cp_factor = 1.0;
  double sense = 1.0;
  double p_factor = 0.0;
  LookupTable c_thrust, c_power, ct_mach, cp_mach;
  // C_THRUST(J) and C_POWER(J) of a fixed-pitch propeller with the same J breakpoints (most
  // propeller files): a step finds the row once for both (set at load).
  bool thrust_power_share_rows = false;
  [[nodiscard]] bool variable_pitch() const { return max_pitch_deg != min_pitch_deg; }
};

enum class ThrusterKind : std::uint8_t { kPropeller, kDirect };
enum class EngineKind : std::uint8_t { kElectric };

// One engine with its thruster; immutable. Per-aircraft values live in property slots.
struct Engine {
  EngineKind kind = EngineKind::kElectric;
  double power_watts = jsbsim::kHpToWatts;  // 1 hp, FGElectric's default
  ThrusterKind thruster = ThrusterKind::kPropeller;
  Propeller prop;
  Vec3 thruster_location_in;  // structural frame
  // structural_to_body(thruster_location_in, the CG): set at the end of the load, the CG fixed.
  Vec3 thruster_location_body;
  Mat3 thruster_transform = Mat3::identity();

  // Slots (per-aircraft values).
  PropertyId throttle_cmd = 0;                   // fcs/throttle-cmd-norm[i] (input)
  PropertyId throttle_pos = 0;                   // fcs/throttle-pos-norm[i]
  PropertyId advance_pos = 0;                    // fcs/advance-pos-norm[i] (constant-speed props)
  PropertyId rpm = 0;                            // propulsion/engine[i]/propeller-rpm (state)
  PropertyId engine_rpm = 0;                     // propulsion/engine[i]/engine-rpm
  PropertyId pitch = 0;                          // propulsion/engine[i]/blade-angle (state/input)
  PropertyId thrust = 0;                         // propulsion/engine[i]/thrust-lbs
  PropertyId power_hp = 0;                       // propulsion/engine[i]/power-hp
  PropertyId advance_ratio = 0;                  // propulsion/engine[i]/advance-ratio
  PropertyId torque = 0;                         // propulsion/engine[i]/propeller-torque-ftlb
  PropertyId power_required = 0;                 // propulsion/engine[i]/propeller-power-ftlbps
  PropertyId induced_velocity = 0;               // propulsion/engine[i]/prop-induced-velocity_fps
  PropertyId acting_y = 0, acting_z = 0;         // hidden: P-factor acting point (in)
  PropertyId c_thrust_row = 0, c_power_row = 0;  // hidden: last row of C_THRUST / C_POWER(J)
};

// What the propulsion step needs from the rest of the aircraft.
struct PropulsionInputs {
  Vec3 aero_uvw_fps;
  Vec3 aero_pqr_rad_s;
  Vec3 pqr_eci_rad_s;
  double density = 0.0;
  double sound_speed = 0.0;
  double dt = 0.0;
  Vec3 cg_in;
};

// Runs one engine: writes its slots, updates its RPM and returns body force and moment
// (about the CG, lbf and lbf*ft).
void run_engine(const Engine& e, const PropulsionInputs& in, double* props, Vec3& force,
                Vec3& moment);

// FGMassBalance::StructuralToBody: structural inches to body-axis feet from the CG.
inline Vec3 structural_to_body(const Vec3& r_in, const Vec3& cg_in) {
  using jsbsim::kInchToFt;
  return {kInchToFt * (cg_in.x - r_in.x), kInchToFt * (r_in.y - cg_in.y),
          kInchToFt * (cg_in.z - r_in.z)};
}

// FGForce::UpdateCustomTransformMatrix for roll/pitch/yaw (rad).
Mat3 force_transform(double roll, double pitch, double yaw);

}  // namespace aerie::fdm
