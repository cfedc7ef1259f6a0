#pragma once
// Ground reactions for BOGEY and STRUCTURE contacts (JSBSim's FGLGear geometry and strut law)
// with the terrain at 0 ft geodetic altitude. The vertical strut force is JSBSim's: spring times
// compression plus damping (separate rebound damping), never pulling. Friction differs from
// JSBSim on purpose: JSBSim solves the friction forces as Lagrange multipliers inside
// FGAccelerations; here each contact applies Coulomb friction regularised below 0.1 ft/s
// (rolling friction along the wheel, static/dynamic friction across it, brakes adding to the
// rolling coefficient), which holds an aircraft still on its gear and lets it roll and slide.
// Stiff contacts would make the explicit integrators ring at the frame rate (a light model
// with JSBSim's strut damping at 120 Hz does), so the damping and the friction slope are each
// capped at what a contact's share of the effective mass (translation and rotation) can
// absorb in one step.

#include <cstdint>
#include <span>
#include <string>

#include "aerie/base/vec3.hpp"
#include "aerie/fdm/property.hpp"

namespace aerie::fdm {

struct GearContact {
  enum class Type : std::uint8_t { kBogey, kStructure };
  std::string name;
  Type type = Type::kBogey;
  Vec3 location_in;  // structural frame
  double static_friction = 0.0, dynamic_friction = 0.0, rolling_friction = 0.0;
  double spring_lbf_ft = 0.0, damping_lbf_s_ft = 0.0, rebound_damping_lbf_s_ft = 0.0;
  double max_steer_rad = 0.0;
  bool retractable = false;
  PropertyId wow = 0;          // gear/unit[i]/WOW
  PropertyId compression = 0;  // gear/unit[i]/compression-ft
  PropertyId brake = 0;        // fcs/left-brake-cmd-norm ... of its brake group (or 0 slot)
  bool has_brake = false;
  PropertyId steer = 0;     // fcs/steer-cmd-norm
  PropertyId gear_pos = 0;  // gear/gear-pos-norm (retractable only)
};

struct GroundInputs {
  Vec3 uvw_fps;
  Vec3 pqr_rad_s;
  Mat3 tl2b, tb2l;
  double alt_geod_ft = 0.0;  // CG height above the terrain (0 ft)
  double dt = 0.0;
  double mass_slug = 0.0;
  Mat3 jinv;  // inverse inertia (for the effective mass at each contact)
  Vec3 cg_in;
};

// Adds the contact forces and their moments about the CG (body axes). Returns true if any
// contact touches the ground; `sink_fps` is raised to the speed at which the fastest touching
// contact point moves into the ground (for crash detection).
bool run_ground(std::span<const GearContact> gear, const GroundInputs& in, double* props,
                Vec3& force, Vec3& moment, double& sink_fps);

}  // namespace aerie::fdm
