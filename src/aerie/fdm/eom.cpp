#include "aerie/fdm/eom.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "aerie/fdm/earth.hpp"

namespace aerie::fdm {
namespace {

Mat3 earth_rotation(double epa) {
  const double c = std::cos(epa);
  const double s = std::sin(epa);
  Mat3 t;
  t.m[0][0] = c;
  t.m[0][1] = s;
  t.m[1][0] = -s;
  t.m[1][1] = c;
  t.m[2][2] = 1.0;
  return t;  // Ti2ec
}

Quat qdot_of(const Quat& q, const Vec3& w) {
  return {-0.5 * (q.x * w.x + q.y * w.y + q.z * w.z), 0.5 * (q.w * w.x - q.z * w.y + q.y * w.z),
          0.5 * (q.z * w.x + q.w * w.y - q.x * w.z), 0.5 * (-q.y * w.x + q.x * w.y + q.w * w.z)};
}

}  // namespace

Quat quaternion_from_matrix(const Mat3& t) {
  const double t11 = t.m[0][0], t22 = t.m[1][1], t33 = t.m[2][2];
  const double tq[4] = {1.0 + t11 + t22 + t33, 1.0 + t11 - t22 - t33, 1.0 - t11 + t22 - t33,
                        1.0 - t11 - t22 + t33};
  int idx = 0;
  for (int i = 1; i < 4; ++i)
    if (tq[i] > tq[idx]) idx = i;
  Quat q;
  switch (idx) {
    case 0:
      q.w = 0.5 * std::sqrt(tq[0]);
      q.x = 0.25 * (t.m[1][2] - t.m[2][1]) / q.w;
      q.y = 0.25 * (t.m[2][0] - t.m[0][2]) / q.w;
      q.z = 0.25 * (t.m[0][1] - t.m[1][0]) / q.w;
      break;
    case 1:
      q.x = 0.5 * std::sqrt(tq[1]);
      q.w = 0.25 * (t.m[1][2] - t.m[2][1]) / q.x;
      q.y = 0.25 * (t.m[1][0] + t.m[0][1]) / q.x;
      q.z = 0.25 * (t.m[2][0] + t.m[0][2]) / q.x;
      break;
    case 2:
      q.y = 0.5 * std::sqrt(tq[2]);
      q.w = 0.25 * (t.m[2][0] - t.m[0][2]) / q.y;
      q.x = 0.25 * (t.m[1][0] + t.m[0][1]) / q.y;
      q.z = 0.25 * (t.m[2][1] + t.m[1][2]) / q.y;
      break;
    default:
      q.z = 0.5 * std::sqrt(tq[3]);
      q.w = 0.25 * (t.m[0][1] - t.m[1][0]) / q.z;
      q.x = 0.25 * (t.m[2][0] + t.m[0][2]) / q.z;
      q.y = 0.25 * (t.m[2][1] + t.m[1][2]) / q.z;
      break;
  }
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  return q;
}

Vec3 euler_angles(const Mat3& t) {
  Vec3 e = euler_from_matrix(t);
  if (e.z < 0.0) e.z += 2.0 * std::numbers::pi;
  return e;
}

namespace {

// a * Tec2i, Tec2i being the rotation about z by the earth position angle (cos c, sin s): a
// third of the work of a general product.
Mat3 times_z_rotation(const Mat3& a, double c, double s) {
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    r.m[i][0] = a.m[i][0] * c + a.m[i][1] * s;
    r.m[i][1] = -a.m[i][0] * s + a.m[i][1] * c;
    r.m[i][2] = a.m[i][2];
  }
  return r;
}

}  // namespace

Kinematics compute_kinematics(const EomState& s) {
  Kinematics k;
  compute_inertial_kinematics(s, k);
  add_local_frame(k);
  return k;
}

void add_local_frame(Kinematics& k) {
  k.tl2ec = earth::local_to_ecef(k.ecef_ft, k.gravity_ecef);
  // Tl2b = Tec2b * Tl2ec (= Ti2b * Tl2i).
  k.tl2b = k.tec2b * k.tl2ec;
  k.vned_fps = transposed_times(k.tl2b, k.uvw_fps);
}

namespace {

struct CosSin {
  double c, s;
};

// cos and sin of the Earth position angle. The angle is the time's, so every aircraft stepped at
// one time has the same: the values for the last angle this thread saw are kept and libm is
// called for a new angle only (the same calls with the same argument: the same results; the
// angle compared bit for bit, so -0 is not +0). Per thread: no sharing, deterministic.
CosSin cos_sin_of_earth_angle(double epa) {
  struct Last {
    std::uint64_t epa_bits = 0;
    bool valid = false;
    CosSin cs{};
  };
  thread_local Last last;
  const auto bits = std::bit_cast<std::uint64_t>(epa);
  if (!last.valid || last.epa_bits != bits) {
    last.cs = {std::cos(epa), std::sin(epa)};
    last.epa_bits = bits;
    last.valid = true;
  }
  return last.cs;
}

}  // namespace

void compute_inertial_kinematics(const EomState& s, Kinematics& k) {
  const CosSin rotation = cos_sin_of_earth_angle(s.epa_rad);
  const double c = rotation.c;
  const double sn = rotation.s;
  k.ti2ec.m[0][0] = c;
  k.ti2ec.m[0][1] = sn;
  k.ti2ec.m[1][0] = -sn;
  k.ti2ec.m[1][1] = c;
  k.ti2ec.m[2][2] = 1.0;
  k.ecef_ft = {c * s.pos_eci_ft.x + sn * s.pos_eci_ft.y, -sn * s.pos_eci_ft.x + c * s.pos_eci_ft.y,
               s.pos_eci_ft.z};
  k.radius_ft = norm(k.ecef_ft);
  k.sin_lat_gc = k.ecef_ft.z / k.radius_ft;
  k.gravity_ecef = earth::gravity_j2(k.ecef_ft, k.radius_ft, k.sin_lat_gc);
  k.ti2b = s.q_eci_to_body.to_matrix();
  // Tec2b = Ti2b * Tec2i.
  k.tec2b = times_z_rotation(k.ti2b, c, sn);
  const double w = kEarthOmega.z;
  k.omega_body = {w * k.ti2b.m[0][2], w * k.ti2b.m[1][2], w * k.ti2b.m[2][2]};
  k.omega_cross_pos = cross(kEarthOmega, s.pos_eci_ft);
  k.uvw_fps = k.ti2b * (s.vel_eci_fps - k.omega_cross_pos);
  k.pqr_rad_s = s.pqr_eci_rad_s - k.omega_body;
}

void set_initial_state(EomState& s, const Vec3& ecef_ft, double phi, double theta, double psi,
                       const Vec3& uvw_fps, const Vec3& pqr_rad_s) {
  s = EomState{};
  s.epa_rad = 0.0;
  const Mat3 ti2ec = earth_rotation(0.0);
  s.pos_eci_ft = ti2ec.transposed() * ecef_ft;
  const Mat3 tec2l = earth::local_to_ecef(ecef_ft).transposed();
  const Mat3 ti2l = tec2l * ti2ec;
  const Mat3 tl2b = Quat::from_euler(phi, theta, psi).normalized().to_matrix();
  s.q_eci_to_body = quaternion_from_matrix(tl2b * ti2l).normalized();
  const Mat3 ti2b = s.q_eci_to_body.to_matrix();
  s.vel_eci_fps = ti2b.transposed() * uvw_fps + cross(kEarthOmega, s.pos_eci_ft);
  s.pqr_eci_rad_s = pqr_rad_s + ti2b * kEarthOmega;
  s.qdot = qdot_of(s.q_eci_to_body, s.pqr_eci_rad_s);
}

void propagate(EomState& s, double dt) {
  // Rectangular Euler for the attitude and the rates.
  s.q_eci_to_body = Quat{s.q_eci_to_body.w + dt * s.qdot.w, s.q_eci_to_body.x + dt * s.qdot.x,
                         s.q_eci_to_body.y + dt * s.qdot.y, s.q_eci_to_body.z + dt * s.qdot.z}
                        .normalized();
  s.pqr_eci_rad_s += dt * s.pqri_dot;
  // Adams-Bashforth 3 for the position, from the inertial velocity before its own update.
  const Vec3 v0 = s.vel_eci_fps;
  s.pos_eci_ft += (dt / 12.0) * (23.0 * v0 - 16.0 * s.vel_hist[0] + 5.0 * s.vel_hist[1]);
  s.vel_hist[1] = s.vel_hist[0];
  s.vel_hist[0] = v0;
  // Adams-Bashforth 2 for the velocity.
  s.vel_eci_fps += dt * (1.5 * s.uvwi_dot - 0.5 * s.acc_hist);
  s.acc_hist = s.uvwi_dot;
  s.epa_rad += kEarthOmega.z * dt;
  s.time_s += dt;
  s.qdot = qdot_of(s.q_eci_to_body, s.pqr_eci_rad_s);
}

void accelerations(EomState& s, const Kinematics& k, const Vec3& force_lbf,
                   const Vec3& moment_lbf_ft, double inverse_mass, const Mat3& j, const Mat3& jinv,
                   const Vec3& gravity_ecef) {
  const Vec3& w = s.pqr_eci_rad_s;
  s.pqri_dot = jinv * (moment_lbf_ft - cross(w, j * w));
  s.pqr_dot = s.pqri_dot + cross(w, k.omega_body);
  // force / mass, which Vec3 computes as force * (1 / mass): the same bits.
  const Vec3 body_accel = force_lbf * inverse_mass;
  Vec3 uvw_dot = body_accel - cross(k.pqr_rad_s + 2.0 * k.omega_body, k.uvw_fps);
  uvw_dot -= k.ti2b * cross(kEarthOmega, k.omega_cross_pos);
  uvw_dot += k.tec2b * gravity_ecef;
  s.uvw_dot = uvw_dot;
  s.uvwi_dot = transposed_times(k.ti2b, body_accel) + transposed_times(k.ti2ec, gravity_ecef);
}

void initialize_history(EomState& s) {
  s.vel_hist[0] = s.vel_hist[1] = s.vel_eci_fps;
  s.acc_hist = s.uvwi_dot;
}

}  // namespace aerie::fdm
