#include "aerie/fdm/trim.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "aerie/base/units.hpp"
#include "aerie/fdm/jsbsim_units.hpp"

namespace aerie::fdm {
namespace {

constexpr int kN = 7;
using Vec = std::array<double, kN>;
using Mat = std::array<Vec, kN>;
using jsbsim::kKtsToFps;
using units::kDegToRad;
// Residual weights: accelerations (ft/s^2, rad/s^2) and excess power (ft*lbf/s).
constexpr Vec kWeight{1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.01};

struct Unknowns {
  double alpha, phi, throttle, elevator, aileron, rudder, rpm;
};

Unknowns from_vec(const Vec& x) {
  return {x[0], x[1], x[2], x[3], x[4], x[5], x[6]};
}

InitialState make_state(const TrimRequest& r, const Unknowns& u) {
  InitialState s;
  s.lat_deg = r.lat_deg;
  s.lon_deg = r.lon_deg;
  s.alt_msl_ft = r.alt_msl_ft;
  const double v = r.vtrue_kts * kKtsToFps;
  s.phi_rad = u.phi;
  s.theta_rad = std::atan(std::tan(u.alpha) * std::cos(u.phi));
  s.psi_rad = r.psi_deg * kDegToRad;
  s.uvw_fps = {v * std::cos(u.alpha), 0.0, v * std::sin(u.alpha)};
  const double psidot = r.turn_rate_deg_s * kDegToRad;
  s.pqr_rad_s = {-psidot * std::sin(s.theta_rad), psidot * std::sin(u.phi) * std::cos(s.theta_rad),
                 psidot * std::cos(u.phi) * std::cos(s.theta_rad)};
  s.prop_rpm = u.rpm;
  s.controls = {u.aileron, u.elevator, u.rudder, u.throttle};
  return s;
}

Vec residual(const AircraftModel& m, AircraftState& st, const TrimRequest& r, const Vec& x) {
  m.initialize(st, make_state(r, from_vec(x)));
  const Vec3 a = AircraftModel::uvw_dot(st);
  const Vec3 b = AircraftModel::pqr_dot(st);
  const double power = m.engine_count() > 0 ? m.excess_power(st, 0) : 0.0;
  return {a.x, a.y, a.z, b.x, b.y, b.z, power};
}

double cost(const Vec& f) {
  double c = 0.0;
  for (int i = 0; i < kN; ++i) c += (kWeight[i] * f[i]) * (kWeight[i] * f[i]);
  return c;
}

// Solves a x = b by Gaussian elimination with partial pivoting; false if singular.
bool solve(Mat a, Vec b, Vec& x) {
  for (int c = 0; c < kN; ++c) {
    int piv = c;
    for (int r = c + 1; r < kN; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
    if (std::fabs(a[piv][c]) < 1e-300) return false;
    std::swap(a[c], a[piv]);
    std::swap(b[c], b[piv]);
    for (int r = c + 1; r < kN; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < kN; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = kN - 1; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < kN; ++k) s -= a[r][k] * x[k];
    x[r] = s / a[r][r];
  }
  return true;
}

void clamp_unknowns(Vec& x) {
  x[0] = std::clamp(x[0], -0.5, 0.5);
  x[1] = std::clamp(x[1], -1.4, 1.4);
  x[2] = std::clamp(x[2], 0.0, 1.0);
  for (int i = 3; i < 6; ++i) x[i] = std::clamp(x[i], -1.0, 1.0);
  x[6] = std::max(x[6], 1.0);
}

// Damped Newton iteration from x; returns the final cost and leaves the solution in x.
double newton(const AircraftModel& model, AircraftState& st, const TrimRequest& request, Vec& x,
              int& iterations, bool& singular) {
  Vec f = residual(model, st, request, x);
  double c = cost(f);
  const Vec steps{1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-3};
  singular = false;
  int it = 0;
  for (; it < 60 && c > 1e-22; ++it) {
    Mat jac{};
    for (int j = 0; j < kN; ++j) {
      Vec xp = x;
      xp[j] += steps[j];
      const Vec fp = residual(model, st, request, xp);
      for (int i = 0; i < kN; ++i) jac[i][j] = (fp[i] - f[i]) / steps[j];
    }
    Vec rhs;
    for (int i = 0; i < kN; ++i) rhs[i] = -f[i];
    Vec dx{};
    if (!solve(jac, rhs, dx)) {
      singular = true;
      break;
    }
    double lambda = 1.0;
    bool improved = false;
    for (int ls = 0; ls < 20; ++ls) {
      Vec xn = x;
      for (int i = 0; i < kN; ++i) xn[i] += lambda * dx[i];
      clamp_unknowns(xn);
      const Vec fn = residual(model, st, request, xn);
      const double cn = cost(fn);
      if (cn < c) {
        x = xn;
        f = fn;
        c = cn;
        improved = true;
        break;
      }
      lambda *= 0.5;
    }
    if (!improved) break;
  }
  iterations += it;
  return c;
}

}  // namespace

TrimResult trim(const AircraftModel& model, const TrimRequest& request) {
  TrimResult result;
  if (!(request.vtrue_kts > 0.0)) {
    result.message = "the true airspeed must be positive";
    return result;
  }
  AircraftState st = model.make_state();
  if (model.engine_count() == 0) {
    result.message = "the aircraft has no engine: level flight cannot be trimmed";
    return result;
  }
  constexpr double kConverged = 1e-16;
  Vec x{0.05, 0.0, 0.3, 0.0, 0.0, 0.0, 3000.0};
  int iterations = 0;
  bool singular = false;
  double c = newton(model, st, request, x, iterations, singular);
  if (c > kConverged) {
    // Continuation: trim at an easy speed first and walk to the requested one in small steps,
    // each Newton iteration starting from the previous solution.
    constexpr double kEasyKts = 40.0, kStepKts = 4.0;
    Vec y{0.05, 0.0, 0.3, 0.0, 0.0, 0.0, 3000.0};
    TrimRequest r = request;
    r.vtrue_kts = kEasyKts;
    double cy = newton(model, st, r, y, iterations, singular);
    const int n = static_cast<int>(std::ceil(std::fabs(request.vtrue_kts - kEasyKts) / kStepKts));
    for (int i = 1; i <= n && cy <= 1e-8; ++i) {
      r.vtrue_kts = kEasyKts + (request.vtrue_kts - kEasyKts) * i / n;
      cy = newton(model, st, r, y, iterations, singular);
    }
    if (cy < c && r.vtrue_kts == request.vtrue_kts) {
      x = y;
      c = cy;
    } else if (y[2] >= 0.999) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "not enough power: level flight tops out near %.0f kt",
                    r.vtrue_kts);
      result.message = buf;
    }
  }
  result.iterations = iterations;
  if (singular && c > kConverged)
    result.message = "trim Jacobian is singular (a control has no effect)";
  result.state = make_state(request, from_vec(x));
  model.initialize(st, result.state);
  result.uvw_dot = AircraftModel::uvw_dot(st);
  result.pqr_dot = AircraftModel::pqr_dot(st);
  result.excess_power = model.excess_power(st, 0);
  const double acc = std::max(
      {std::fabs(result.uvw_dot.x), std::fabs(result.uvw_dot.y), std::fabs(result.uvw_dot.z)});
  const double rot = std::max(
      {std::fabs(result.pqr_dot.x), std::fabs(result.pqr_dot.y), std::fabs(result.pqr_dot.z)});
  result.converged = acc < 1e-6 && rot < 1e-6 && std::fabs(result.excess_power) < 1e-4;
  if (!result.converged && result.message.empty()) {
    if (x[2] >= 0.999)
      result.message = "not enough power: the throttle is at its limit";
    else if (x[2] <= 0.001)
      result.message = "too fast to hold level even at idle power";
    else if (std::fabs(x[3]) >= 0.999)
      result.message = "the elevator is at its limit";
    else if (std::fabs(x[4]) >= 0.999 || std::fabs(x[5]) >= 0.999)
      result.message = "a lateral control is at its limit";
    else if (x[0] >= 0.499)
      result.message = "too slow: no lift enough below the stall";
    else
      result.message = "no trim found (the accelerations could not be driven to zero)";
  }
  return result;
}

}  // namespace aerie::fdm
