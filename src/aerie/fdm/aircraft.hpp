#pragma once
// A JSBSim-format aircraft compiled for stepping many copies of it.
//
// AircraftModel is loaded once from the XML (aircraft, engine and thruster files, systems) and is
// immutable afterwards: every property name is a slot, every function a compiled program, and
// the mass properties are precomputed. It is shared (std::shared_ptr<const AircraftModel>) by any
// number of aircraft. AircraftState is the per-aircraft part: the property array (one contiguous
// vector of doubles) and the equations-of-motion state. step() advances one aircraft exactly
// as one FGFDMExec::Run() does (Propagate, then gravity, atmosphere, FCS, mass balance,
// auxiliary, propulsion, aerodynamics, ground reactions, accelerations), without allocating.
//
// Units inside are JSBSim's: ft, s, slug, lbf, rad, Rankine, psf.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/base/vec3.hpp"
#include "aerie/fdm/atmosphere.hpp"
#include "aerie/fdm/eom.hpp"
#include "aerie/fdm/fcs.hpp"
#include "aerie/fdm/function.hpp"
#include "aerie/fdm/ground.hpp"
#include "aerie/fdm/model_slots.hpp"
#include "aerie/fdm/property.hpp"
#include "aerie/fdm/propulsion.hpp"
#include "aerie/fdm/xml.hpp"

namespace aerie::fdm {

// Pilot commands (normalised as JSBSim's fcs/*-cmd-norm; throttle 0..1 for every engine).
struct Controls {
  double aileron = 0.0;
  double elevator = 0.0;
  double rudder = 0.0;
  double throttle = 0.0;
};

// An initial condition in the reference's terms (JSBSim's IC): geodetic latitude, h-sl,
// Euler angles relative to the local NED frame, body velocities and rates relative to the Earth.
struct InitialState {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_msl_ft = 0.0;
  double phi_rad = 0.0, theta_rad = 0.0, psi_rad = 0.0;
  Vec3 uvw_fps;
  Vec3 pqr_rad_s;
  double prop_rpm = 0.0;  // every propeller
  Controls controls;
};

// Why an aircraft stopped: a state JSBSim's equations can no longer mean anything for. A step
// that ends in such a state marks the aircraft failed at once; it is not stepped again and
// keeps that state (at most one step past the limit), so nothing absurd is written after it.
enum class Failure : std::uint8_t {
  kNone,
  kNonFinite,     // a value of the state went NaN or infinite
  kBelowTerrain,  // crashed: the CG went below the terrain
  kHardImpact,    // crashed: a contact point struck the ground faster than kCrashSinkRate_fps
  kTooHigh,       // above kMaxAltitude_ft
  kTooFast,       // ground speed or airspeed above kMaxSpeed_fps
  kTumbling,      // a body rate above kMaxBodyRate_rad_s
};
// "crashed: the CG went below the terrain", ...
[[nodiscard]] std::string_view describe(Failure f);

// The physical envelope. The terrain is the ground contacts' (0 ft geodetic). As JSBSim's
// FGLGear::CrashDetect (which freezes the simulation), a crash ends the flight: an aircraft
// whose CG reaches the terrain has driven its structure into the ground whatever its attitude,
// and a contact point sinking into the ground faster than 30 mph (JSBSim's 1.4666 * 30 ft/s)
// has broken it. The other bounds lie beyond anything an aircraft of the format can do: the
// top of the 1976 standard atmosphere, Earth orbital speed (25,900 ft/s) with a margin, and 16
// turns a second.
inline constexpr double kCrashDepth_ft = 0.0;  // CG below the terrain by more than this
inline constexpr double kCrashSinkRate_fps = 1.4666 * 30.0;
inline constexpr double kMaxAltitude_ft = 300000.0;
inline constexpr double kMaxSpeed_fps = 30000.0;
inline constexpr double kMaxBodyRate_rad_s = 100.0;

struct AircraftState {
  EomState eom;
  // The aircraft's own property slots, [0, AircraftModel::per_aircraft_slots()): the ones a
  // step writes, inputs, component memory. The model's constants and the derived slots it does
  // not read are not here (AircraftModel::property()).
  std::vector<double> props;
  double lift_lbf = 0.0;  // wind-axis lift of the last step, for aero/cl-squared
  bool failed = false;    // the state left the envelope; the aircraft is no longer stepped
  Failure failure = Failure::kNone;  // why (set together with `failed`)
};

// Values reported for logs (the reference CSV columns), in the reference's units.
struct FlightData {
  double time_s = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0, alt_msl_ft = 0.0, lat_gc_deg = 0.0, alt_geod_ft = 0.0;
  double phi_deg = 0.0, theta_deg = 0.0, psi_deg = 0.0;
  Vec3 uvw_fps, pqr_rad_s, vned_fps, ecef_ft;
  double vtrue_kts = 0.0, alpha_deg = 0.0, beta_deg = 0.0, qbar_psf = 0.0;
  double prop_rpm = 0.0, thrust_lbs = 0.0, engine_power_hp = 0.0;
  Vec3 force_body_lbf;  // total of aerodynamic, propulsive and ground forces (no gravity)
};

// What a vehicle interface publishes after each step (flight's FlightModel): the fields of
// FlightData it reads, the same bits as data() gives, for three fifths of its cost. It reads
// what the last step stored (h-sl and the atmosphere there, alpha, beta, the airspeed, qbar,
// the forces) instead of working it out again, and leaves out what only logs want (the
// geocentric latitude, ECEF, body velocities, the engine's figures).
struct VehicleData {
  double time_s = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0, alt_msl_ft = 0.0, alt_geod_ft = 0.0;
  double phi_deg = 0.0, theta_deg = 0.0, psi_deg = 0.0;
  Vec3 pqr_rad_s, vned_fps;
  double vtrue_kts = 0.0, alpha_deg = 0.0, beta_deg = 0.0, qbar_psf = 0.0;
  Vec3 force_body_lbf;
  AtmosphereSample air;  // at h-sl: atmosphere().at(data().alt_msl_ft)
};

class AircraftModel final {
 public:
  // Loads X.xml, or folder X/ holding X.xml (a case-insensitive name match is accepted).
  // Returns null with errors in `report` when the model cannot be used.
  static std::shared_ptr<const AircraftModel> load(const std::filesystem::path& path,
                                                   LoadReport& report);
  // Loads from XML text; engine/system files are looked up relative to `aircraft_dir`.
  static std::shared_ptr<const AircraftModel> load_string(std::string_view xml,
                                                          const std::filesystem::path& aircraft_dir,
                                                          LoadReport& report);

  AircraftModel(const AircraftModel&) = delete;
  AircraftModel& operator=(const AircraftModel&) = delete;
  AircraftModel(AircraftModel&&) = delete;
  AircraftModel& operator=(AircraftModel&&) = delete;
  ~AircraftModel();

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const PropertyCatalog& catalog() const { return catalog_; }
  [[nodiscard]] std::size_t engine_count() const { return engines_.size(); }
  [[nodiscard]] double mass_slug() const { return mass_slug_; }
  [[nodiscard]] double weight_lbf() const { return weight_lbf_; }
  [[nodiscard]] const Vec3& cg_in() const { return cg_in_; }
  [[nodiscard]] const Mat3& inertia() const { return j_; }
  [[nodiscard]] double wing_area_ft2() const { return wing_area_; }
  [[nodiscard]] const StandardAtmosphere& atmosphere() const { return atmosphere_; }

  // A new aircraft with the model's initial property values, not yet initialised.
  [[nodiscard]] AircraftState make_state() const;
  // Places the aircraft at `ic`, sets the commands and the propeller RPM, evaluates the forces
  // and derivatives (as JSBSim's RunIC with integration suspended, repeated until the one-step
  // lags - lift for cl-squared, udot/wdot for alphadot - have settled) and fills the integrator
  // history (FGPropagate::InitializeDerivatives).
  void initialize(AircraftState& s, const InitialState& ic) const;
  // Re-evaluates forces and derivatives at the current state without integrating (dt = 0).
  void evaluate(AircraftState& s) const;
  void set_controls(AircraftState& s, const Controls& c) const;
  // One step of dt seconds. A failed aircraft is left as it is; a step that ends with the state
  // non-finite or outside the envelope (kMaxAltitude_ft, ...) sets failed and failure.
  void step(AircraftState& s, double dt) const;
  // Steps every aircraft of the span (all of this model).
  void step_all(std::span<AircraftState> aircraft, double dt) const;

  [[nodiscard]] FlightData data(const AircraftState& s) const;
  // data()'s fields for a vehicle interface, and the atmosphere at h-sl, the same bits. From
  // the slots the last step() (or initialize(), evaluate()) stored: valid until the state is
  // changed otherwise (set_property of a slot a step writes, a new EOM state).
  [[nodiscard]] VehicleData vehicle_data(const AircraftState& s) const;
  // Slot of a property, or nullopt.
  [[nodiscard]] std::optional<PropertyId> find_property(std::string_view name) const {
    return catalog_.find(name);
  }
  // The value of any property of an aircraft: its own slot, or the model's shared constant.
  [[nodiscard]] double property(const AircraftState& s, PropertyId id) const {
    return id < initial_props_.size() ? s.props[id] : shared_value(s, id - initial_props_.size());
  }
  // Sets a property of one aircraft. A slot of the model's part cannot be set (no step reads
  // it, so setting it could change nothing): a constant (metrics, inertia, an angle nothing
  // computes), shared by every aircraft, or a derived slot nothing in the model reads, computed
  // from the state when read. std::invalid_argument naming the property and the model.
  void set_property(AircraftState& s, PropertyId id, double value) const;
  // Slots in each aircraft's array, and in the model's shared part (both parts make the
  // catalog).
  [[nodiscard]] std::size_t per_aircraft_slots() const { return initial_props_.size(); }
  [[nodiscard]] std::size_t shared_slots() const { return shared_props_.size(); }
  // Accelerations at the current state (body, relative to ECEF): udot..., pdot...
  [[nodiscard]] static Vec3 uvw_dot(const AircraftState& s) { return s.eom.uvw_dot; }
  [[nodiscard]] static Vec3 pqr_dot(const AircraftState& s) { return s.eom.pqr_dot; }
  // RPM derivative of engine i at the current state (rpm/s), from the power balance.
  // Shaft power minus the power the propeller absorbs (ft*lbf/s) at the last evaluation: zero
  // when the RPM is steady.
  [[nodiscard]] double excess_power(const AircraftState& s, std::size_t engine) const;
  void set_prop_rpm(AircraftState& s, double rpm) const;
  // Bytes of per-aircraft state (struct plus its property array).
  [[nodiscard]] std::size_t state_bytes() const;
  // Bytes of the shared constants, once per model.
  [[nodiscard]] std::size_t shared_bytes() const { return shared_props_.size() * sizeof(double); }

  // Aerodynamic force axes as JSBSim names them.
  enum class ForceAxes { kWind, kBody, kBodyAxialNormal, kStability };
  enum class MomentAxes { kBody, kWind, kStability };

 private:
  AircraftModel() = default;
  friend class AircraftLoader;
  static std::shared_ptr<const AircraftModel> load_document(
      const XmlDocument& doc, const std::filesystem::path& aircraft_dir, LoadReport& report);
  // Splits the catalog's initial values into the per-aircraft and the shared part.
  void finish_layout();
  // Shared slot i (slot per_aircraft_slots() + i): a constant, or a derived slot computed from
  // the aircraft's state as a step would have stored it.
  [[nodiscard]] double shared_value(const AircraftState& s, std::size_t i) const;
  // The kPosition slots as JSBSim's FGAuxiliary has them: the geocentric latitude and the
  // longitude of the CG, its height above the terrain over the wingspan, and the same for the
  // aerodynamic reference point (h_agl minus its down offset from the CG). k with its local frame.
  struct PositionValues {
    double lat_gc_rad, lon_rad, h_b_cg, h_b_mac;
  };
  [[nodiscard]] PositionValues position_values(const Kinematics& k, double h_agl_ft) const;
  // What the envelope check needs from the forces pass.
  struct GroundCheck {
    double cg_agl_ft = 0.0;  // CG height above the terrain (h-sl when far above any terrain)
    double sink_fps = 0.0;   // fastest sink of a contact point touching the ground
  };
  // k from compute_inertial_kinematics(): the pass adds the local frame if it needs it.
  GroundCheck run_forces(AircraftState& s, Kinematics& k, double dt) const;
  // step() with the caller's scratch kinematics (compute_inertial_kinematics).
  void step(AircraftState& s, double dt, Kinematics& k) const;

  std::string name_;
  PropertyCatalog catalog_;
  std::vector<double> initial_props_;  // a new aircraft's own slots
  std::vector<double> shared_props_;   // the constants: slot per_aircraft_slots() + i
  // Per shared slot: the derived slot it is (model_slots.hpp), or null for a constant.
  std::vector<PropertyId ModelSlots::*> derived_;
  // Per DerivedGroup: the model reads one of its slots, so a step stores the group.
  std::array<bool, kDerivedGroups> derived_stored_{};
  StandardAtmosphere atmosphere_;
  FlightControlSystem fcs_;

  // metrics
  double wing_area_ = 0.0, wing_span_ = 0.0, chord_ = 0.0, wing_incidence_ = 0.0;
  Vec3 aero_rp_in_, eyepoint_in_, vrp_in_;
  // mass balance (constant: electric engines burn no fuel)
  double weight_lbf_ = 0.0, mass_slug_ = 0.0;
  double inverse_mass_ = 0.0;  // 1 / mass_slug_: a step multiplies the force by it
  Vec3 cg_in_;
  Vec3 aero_rp_body_;  // structural_to_body(aero_rp_in_, cg_in_), set at the end of the load
  Mat3 j_, jinv_;
  // aerodynamics
  ForceAxes force_axes_ = ForceAxes::kWind;
  MomentAxes moment_axes_ = MomentAxes::kBody;
  std::vector<Function> aero_pre_;
  std::vector<Function> aero_[6];
  std::vector<Function> aero_at_cg_[3];
  // The same lists concatenated into one program each (Function::concatenate): what a step runs.
  Function aero_pre_list_;
  Function aero_list_[6];
  Function aero_at_cg_list_[3];
  // The nine lists above (forces, forces at the CG, moments) in one pass, when they are all
  // coefficient products (CoefficientSums::build); otherwise a step runs the lists.
  std::optional<CoefficientSums> aero_sums_;
  // propulsion
  std::vector<Engine> engines_;
  // ground reactions
  std::vector<GearContact> gear_;

  // Slots the engine writes each step (pre-interned before any function is compiled).
  ModelSlots slots_;
  bool euler_read_ = false;  // a model function or FCS component reads attitude/*
  bool gamma_read_ = false;  // ... or flight-path/gamma-rad
};

}  // namespace aerie::fdm
