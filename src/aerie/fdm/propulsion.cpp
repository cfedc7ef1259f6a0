#include "aerie/fdm/propulsion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "aerie/fdm/eom.hpp"
#include "aerie/fdm/jsbsim_units.hpp"

namespace aerie::fdm {
namespace {

using jsbsim::kHpToFtLbfPerSec;
using jsbsim::kHpToWatts;

// Index r with bp[r-1] <= x < bp[r] for a clamped lookup, and the interpolation factor.
inline void locate(const std::vector<double>& bp, double x, std::size_t& r, double& f) {
  const std::size_t n = bp.size();
  if (n == 1 || x <= bp.front()) {
    r = 1;
    f = 0.0;
    return;
  }
  if (x >= bp.back()) {
    r = n - 1;
    f = 1.0;
    return;
  }
  // Binary search for the first breakpoint above x (bp[0] < x < bp[n-1] here).
  std::size_t lo = 1, hi = n - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (bp[mid] <= x)
      lo = mid + 1;
    else
      hi = mid;
  }
  r = lo;
  f = (x - bp[r - 1]) / (bp[r] - bp[r - 1]);
}

}  // namespace

double LookupTable::operator()(double row) const {
  if (row_bp.size() == 1) return values[0];
  std::size_t r = 1;
  double f = 0.0;
  locate(row_bp, row, r, f);
  return interpolate_rows(r, f);
}

LookupTable::RowPosition LookupTable::row_near(double row, double& hint) const {
  const std::size_t n = row_bp.size();
  const double* const bp = row_bp.data();
  RowPosition at;
  if (row <= bp[0]) {
    at.r = 1;  // f = 0: as locate()
  } else if (row >= bp[n - 1]) {
    at.r = static_cast<std::uint32_t>(n - 1);
    at.f = 1.0;
  } else {
    // The same r as locate() (the only one with bp[r-1] <= row < bp[r]), walking from the hint;
    // any hint is safe (one outside [1, n-1], or NaN, starts at row 1) and both walks stop
    // inside [1, n-1] since bp[0] < row < bp[n-1].
    std::uint32_t r = 1;
    if (hint >= 1.0 && hint <= static_cast<double>(n - 1)) r = static_cast<std::uint32_t>(hint);
    while (bp[r - 1] > row) --r;
    while (bp[r] <= row) ++r;
    at.r = r;
    at.f = (row - bp[r - 1]) / (bp[r] - bp[r - 1]);
  }
  hint = static_cast<double>(at.r);
  return at;
}

double LookupTable::lookup_near(double row, double& hint) const {
  if (row_bp.size() == 1) return values[0];
  return at(row_near(row, hint));
}

double LookupTable::operator()(double row, double col) const {
  if (col_bp.empty()) return (*this)(row);
  const std::size_t cols = col_bp.size();
  std::size_t r = 1, c = 1;
  double fr = 0.0, fc = 0.0;
  if (row_bp.size() == 1) {
    r = 0;
  } else {
    locate(row_bp, row, r, fr);
  }
  if (cols == 1) {
    c = 0;
  } else {
    locate(col_bp, col, c, fc);
  }
  auto at = [&](std::size_t i, std::size_t j) { return values[i * cols + j]; };
  const std::size_t r0 = r == 0 ? 0 : r - 1;
  const std::size_t c0 = c == 0 ? 0 : c - 1;
  const double col1 = at(r0, c0) + fc * (at(r0, c) - at(r0, c0));
  const double col2 = at(r, c0) + fc * (at(r, c) - at(r, c0));
  return col1 + fr * (col2 - col1);
}

Mat3 force_transform(double roll, double pitch, double yaw) {
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double srsp = sr * sp, crcy = cr * cy, crsy = cr * sy;
  Mat3 t;
  t.m[0][0] = cp * cy;
  t.m[1][0] = cp * sy;
  t.m[2][0] = -sp;
  t.m[0][1] = srsp * cy - crsy;
  t.m[1][1] = srsp * sy + crcy;
  t.m[2][1] = sr * cp;
  t.m[0][2] = crcy * sp + sr * sy;
  t.m[1][2] = crsy * sp - sr * cy;
  t.m[2][2] = cr * cp;
  return t;
}

void run_engine(const Engine& e, const PropulsionInputs& in, double* props, Vec3& force,
                Vec3& moment) {
  const double throttle = props[e.throttle_pos];
  // FGElectric::Calculate: shaft power proportional to the throttle.
  const double hp = e.power_watts * throttle / kHpToWatts;
  props[e.power_hp] = hp;
  const double engine_power = hp * kHpToFtLbfPerSec;
  const Mat3& mt = e.thruster_transform;
  const Vec3& loc_body = e.thruster_location_body;

  Vec3 fn;  // native force
  Vec3 mn;  // native moment (already in body axes)
  Vec3 acting = e.thruster_location_in;

  if (e.thruster == ThrusterKind::kDirect) {
    // FGThruster::Calculate: the thrust is the value handed over by the engine.
    fn.x = engine_power;
    props[e.thrust] = engine_power;
  } else {
    const Propeller& p = e.prop;
    // Local air velocity at the propeller (Stevens & Lewis eqn 8.2-1).
    const Vec3 local_aero =
        transposed_times(mt, in.aero_uvw_fps + cross(in.aero_pqr_rad_s, loc_body));
    const double vel = local_aero.x;
    const double rho = in.density;
    double rpm = props[e.rpm];
    const double rps = rpm / 60.0;
    const double d = p.diameter_ft;
    const double d4 = p.d4;
    const double d5 = p.d5;
    const double area = p.disk_area_ft2;
    const double vtip = rps * d * std::numbers::pi;
    // Only the Mach tables read it (a square root and a division a step without them).
    auto tip_mach = [&] { return std::sqrt(vtip * vtip + vel * vel) / in.sound_speed; };
    const double j = rps > 0.01 ? vel / (d * rps) : vel / d;
    props[e.advance_ratio] = j;

    // FGPropeller::GetPowerRequired (pitch governor for constant-speed propellers).
    double pitch = props[e.pitch];
    double cp_req = 0.0;
    // C_THRUST's row when it shares C_POWER's breakpoints (the same r and f, so the same bits).
    LookupTable::RowPosition shared_row;
    if (p.thrust_power_share_rows) {
      shared_row = p.c_power.row_near(j, props[e.c_power_row]);
      props[e.c_thrust_row] = props[e.c_power_row];
      cp_req = p.c_power.at(shared_row);
    } else if (!p.variable_pitch()) {
      cp_req = p.c_power.lookup_near(j, props[e.c_power_row]);
    } else {
      if (p.constant_speed) {
        const double rpm_req = p.min_rpm + (p.max_rpm - p.min_rpm) * props[e.advance_pos];
        const double d_rpm = rpm_req - rpm;
        if (rpm > 200.0) pitch -= d_rpm * in.dt;
        pitch = std::clamp(pitch, p.min_pitch_deg, p.max_pitch_deg);
        props[e.pitch] = pitch;
      }
      cp_req = p.c_power(j, pitch);
    }
    cp_req *= p.cp_factor;
    if (!p.cp_mach.empty()) cp_req *= p.cp_mach(tip_mach());
    const double local_rps = rps < 0.01 ? 0.01 : rps;
    const double power_required = cp_req * local_rps * local_rps * local_rps * d5 * rho;
    props[e.power_required] = power_required;
    const double power_available = engine_power - power_required;

    double ct = p.thrust_power_share_rows ? p.c_thrust.at(shared_row)
                : p.variable_pitch()      ? p.c_thrust(j, pitch)
                                          : p.c_thrust.lookup_near(j, props[e.c_thrust_row]);
    ct *= p.ct_factor;
    if (!p.ct_mach.empty()) ct *= p.ct_mach(tip_mach());
    const double thrust = ct * rps * rps * d4 * rho;
    props[e.thrust] = thrust;

    // Induced velocity from momentum theory (McCormick eqn 6.15), sign handled separately.
    const double vel2sum = vel * std::fabs(vel) + 2.0 * thrust / (rho * area);
    const double vinduced =
        vel2sum > 0.0 ? 0.5 * (-vel + std::sqrt(vel2sum)) : 0.5 * (-vel - std::sqrt(-vel2sum));
    props[e.induced_velocity] = vinduced;

    // P-factor: the acting point moves sideways with the angle of the flow to the shaft.
    double acting_y = props[e.acting_y];
    double acting_z = props[e.acting_z];
    if (p.p_factor > 0.0001) {
      const double tangential =
          std::sqrt(local_aero.y * local_aero.y + local_aero.z * local_aero.z);
      if (tangential > 0.0001) {
        const double angle = std::atan2(tangential, vel + vinduced);
        const double factor = p.sense * p.p_factor * angle / tangential;
        acting_y = e.thruster_location_in.y + factor * local_aero.z;
        acting_z = e.thruster_location_in.z + factor * local_aero.y;
        props[e.acting_y] = acting_y;
        props[e.acting_z] = acting_z;
      }
    }
    acting.y = acting_y;
    acting.z = acting_z;

    const double omega = rps * 2.0 * std::numbers::pi;
    fn.x = thrust;
    const Vec3 torque{-p.sense * engine_power / std::max(0.01, omega), 0.0, 0.0};
    props[e.torque] = torque.x;
    const Vec3 h{p.ixx_slug_ft2 * omega * p.sense, 0.0, 0.0};
    const double excess_torque = omega > 0.01 ? power_available / omega : power_available / 1.0;
    rpm = (rps + ((excess_torque / p.ixx_slug_ft2) / (2.0 * std::numbers::pi)) * in.dt) * 60.0;
    if (rpm < 0.0) rpm = 0.0;
    props[e.rpm] = rpm;
    props[e.engine_rpm] = rpm * p.gear_ratio;
    mn = cross(in.pqr_eci_rad_s, mt * h) + mt * torque;
  }

  // FGForce::GetBodyForces: moment of the force at its acting point about the CG.
  const Vec3 fb = mt * fn;
  const Vec3 arm = structural_to_body(acting, in.cg_in);
  force += fb;
  moment += mn + cross(arm, fb);
}

}  // namespace aerie::fdm
