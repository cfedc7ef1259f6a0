#include "aerie/fdm/ground.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/fdm/propulsion.hpp"

namespace aerie::fdm {

bool run_ground(std::span<const GearContact> gear, const GroundInputs& in, double* props,
                Vec3& force, Vec3& moment, double& sink_fps) {
  bool any = false;
  const Vec3 up_body = in.tl2b * Vec3{0.0, 0.0, -1.0};
  int touching = 0;
  for (const GearContact& g : gear) {
    const Vec3 r = structural_to_body(g.location_in, in.cg_in);
    if (in.alt_geod_ft - (in.tb2l * r).z < 0.0) ++touching;
  }
  // The largest damping (lbf per ft/s) a contact may apply along direction d without ringing at
  // the step rate: a fraction of its share of the effective mass seen at that point.
  const double n = touching > 0 ? touching : 1.0;
  auto max_damping = [&](const Vec3& arm, const Vec3& d) {
    if (in.dt <= 0.0) return 1e30;
    const Vec3 rd = cross(arm, d);
    const double inv_mass = 1.0 / in.mass_slug + dot(rd, in.jinv * rd);
    return 0.3 / (inv_mass * n * in.dt);
  };
  for (const GearContact& g : gear) {
    const Vec3 r = structural_to_body(g.location_in, in.cg_in);
    const bool retracted = g.retractable && props[g.gear_pos] < 0.99;
    // Height of the uncompressed contact above the terrain, along the local vertical.
    const double height = in.alt_geod_ft - (in.tb2l * r).z;
    if (height >= 0.0 || retracted) {
      props[g.wow] = 0.0;
      props[g.compression] = 0.0;
      continue;
    }
    any = true;
    props[g.wow] = 1.0;
    Vec3 displacement;
    double compress = 0.0;
    double leg_projection = 1.0;
    if (g.type == GearContact::Type::kBogey) {
      // The wheel moves up its strut (body -z) until it touches the ground.
      leg_projection = -up_body.z;
      compress = leg_projection > 0.0 ? -height / leg_projection : 0.0;
      displacement = {0.0, 0.0, -compress};
    } else {
      compress = -height;
      displacement = compress * up_body;
    }
    props[g.compression] = compress;
    const Vec3 contact = r + displacement;
    const Vec3 v = in.uvw_fps + cross(in.pqr_rad_s, contact);
    const double vn = dot(v, up_body);  // > 0 moving away from the ground
    sink_fps = std::max(sink_fps, -vn);
    double compress_speed = -vn;
    if (g.type == GearContact::Type::kBogey && leg_projection > 0.0)
      compress_speed /= leg_projection;
    if (in.dt > 0.0) {
      const double max_speed = compress / in.dt;
      if (std::fabs(compress_speed) > max_speed)
        compress_speed = std::copysign(max_speed, compress_speed);
    } else {
      compress_speed = 0.0;  // steady state sought (trim, initialisation)
    }
    const double damping =
        std::min(compress_speed >= 0.0 ? g.damping_lbf_s_ft : g.rebound_damping_lbf_s_ft,
                 max_damping(contact, up_body));
    const double strut = std::min(-compress * g.spring_lbf_ft - compress_speed * damping, 0.0);
    const double normal_force = -strut;  // along the ground normal, upwards
    Vec3 f = normal_force * up_body;

    // Friction in the ground plane.
    const Vec3 vt = v - vn * up_body;
    Vec3 roll_dir = Vec3{1.0, 0.0, 0.0} - up_body.x * up_body;  // wheel heading in the plane
    roll_dir = normalized(roll_dir);
    const Vec3 side_dir = cross(up_body, roll_dir);
    const double v_roll = dot(vt, roll_dir);
    const double v_side = dot(vt, side_dir);
    auto coulomb = [&](double vel, double mu_static, double mu_dynamic, const Vec3& dir) {
      // Below the slip speed friction grows linearly with speed, its slope capped by
      // max_damping (never below 0.1 ft/s of slip).
      const double slip = std::max(0.1, mu_static * normal_force / max_damping(contact, dir));
      const double speed = std::fabs(vel);
      const double mu = speed > slip ? mu_dynamic : mu_static * speed / slip;
      return -std::copysign(mu * normal_force, vel);
    };
    double mu_roll = g.rolling_friction;
    if (g.type == GearContact::Type::kBogey) {
      if (g.has_brake) {
        const double b = std::clamp(props[g.brake], 0.0, 1.0);
        mu_roll = mu_roll * (1.0 - b) + g.static_friction * b;
      }
      f += coulomb(v_roll, mu_roll, mu_roll, roll_dir) * roll_dir;
      f += coulomb(v_side, g.static_friction, g.dynamic_friction, side_dir) * side_dir;
    } else {
      const double speed = std::hypot(v_roll, v_side);
      if (speed > 0.0) {
        const double mag =
            std::fabs(coulomb(speed, g.static_friction, g.dynamic_friction, (1.0 / speed) * vt));
        f -= (mag / speed) * vt;
      }
    }
    force += f;
    moment += cross(contact, f);
  }
  return any;
}

}  // namespace aerie::fdm
