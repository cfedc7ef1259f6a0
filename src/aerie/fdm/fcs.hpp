#pragma once
// The flight control system: JSBSim's <flight_control>, <autopilot> and <system> elements
// compiled into an ordered list of components over the per-aircraft property array.
//
// Components (JSBSim FGFCS semantics): summer, pure_gain, scheduled_gain, aerosurface_scale,
// lag_filter, lead_lag_filter, washout, second_order_filter, integrator, deadband, switch,
// kinematic, actuator, pid, fcs_function; plus <property value=...> declarations, input signs
// ('-'), <clipto> (numbers or properties), <output> properties, <bias>, <gain>, and the automatic
// output property "fcs/<name>" of each component (name lower-cased, blanks to '-').
// `<system file="X">` is found as JSBSim finds it: X.xml (or X) in the aircraft folder, then in
// its Systems/ subfolder.
//
// The loaded object is immutable and shared by every aircraft of the type; component memory
// (filter history, integrator sums, actuator state) lives in hidden slots of each aircraft's
// property array, so run() is const, does no allocation and no string work.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "aerie/fdm/function.hpp"
#include "aerie/fdm/property.hpp"
#include "aerie/fdm/xml.hpp"

namespace aerie::fdm {

namespace fcs {
struct Step;  // fcs_components.hpp
}  // namespace fcs

// One compiled component. The concrete kinds are declared in fcs_components.hpp (internal to
// the library); their passes are in fcs.cpp and their loading in fcs_load.cpp.
class FcsComponent {
 public:
  // The concrete family: run() calls its pass directly (one switch the branch predictor learns,
  // with the pass inlined into FlightControlSystem::run) rather than through a vtable.
  enum class Family : std::uint8_t {
    kSummer,
    kGain,
    kFilter,
    kPid,
    kDeadBand,
    kSwitch,
    kKinematic,
    kActuator,
    kFunction,
  };

  virtual ~FcsComponent() = default;
  explicit FcsComponent(Family f) : family(f) {}
  FcsComponent(const FcsComponent&) = delete;
  FcsComponent& operator=(const FcsComponent&) = delete;
  FcsComponent(FcsComponent&&) = delete;
  FcsComponent& operator=(FcsComponent&&) = delete;

  // One pass with time step dt (s) as JSBSim's FGFCSComponent::Run. `trimming` is JSBSim's
  // FGFCS::GetTrimStatus(): actuators then pass their input through and kinematics reach their
  // target at once.
  void run(double* props, double dt, bool trimming) const;
  // Forget the history (JSBSim's ResetPastStates): filters then start from their input again.
  virtual void reset(double* props) const = 0;

  Family family;
  std::string type;       // XML element name, e.g. "lag_filter"
  std::string name;       // name= attribute
  PropertyId output = 0;  // the automatic output property fcs/<name> (or the given one)
};

// The most components one channel may have. A channel's steps are threaded (each pass ends in
// the next one's as a tail call): an optimised build jumps, but a debug or sanitizer build may
// nest a stack frame per step, so the chain is bounded. JSBSim's largest models have a few
// hundred components in all.
inline constexpr std::size_t kMaxChannelComponents = 10000;

class FlightControlSystem final {
 public:
  FlightControlSystem();
  ~FlightControlSystem();
  FlightControlSystem(FlightControlSystem&&) noexcept;
  FlightControlSystem& operator=(FlightControlSystem&&) noexcept;
  FlightControlSystem(const FlightControlSystem&) = delete;
  FlightControlSystem& operator=(const FlightControlSystem&) = delete;

  // Loads the given elements (each a <flight_control>, <autopilot> or <system>, in the order
  // JSBSim runs them) from `doc`; <system file=...> references are read from aircraft_dir.
  // Problems go to `report` with file:line: <element>; a bad component is left out.
  static FlightControlSystem load(const std::vector<pugi::xml_node>& elements,
                                  const XmlDocument& doc, const std::filesystem::path& aircraft_dir,
                                  PropertyCatalog& catalog, LoadReport& report);

  // Before the channels, copy `from` into `to` each pass, as FGFCS::Run copies the default
  // engine commands (fcs/throttle-cmd-norm[i] -> fcs/throttle-pos-norm[i], mixture, ...).
  // Load-time only.
  void add_passthrough(PropertyId from, PropertyId to);

  // One FCS pass with step dt (s), as FGFCS::Run: "pre" functions of the systems, the
  // pass-throughs, every channel and component in order, then "post" functions. A channel with
  // execrate="n" runs every n-th pass with n * dt (after initialize() the first run comes on
  // the n-th pass); a channel with execute="prop" runs only while prop is non-zero. dt == 0 is
  // JSBSim's suspended integration (RunIC, trim): as in FGFCSChannel::Execute the channel
  // counters do not advance but the channels that are due still run, with the last non-zero
  // dt (1/120 s, JSBSim's default, before any), since JSBSim's components keep the step they
  // were built with. `trimming`: see FcsComponent; every channel runs while trimming.
  // No allocation, no exceptions.
  void run(double* props, double dt, bool trimming = false) const;

  // Clears every component's history (JSBSim's FGFCS::InitModel -> ResetPastStates) so the next
  // run() is a first pass: filters output their remembered input (0 after a reset, exactly as
  // FGFilter does) and start their history there; actuators pass their input through once
  // (lag, rate limit and hysteresis start from it); PID/integrator sums restart at 0; every
  // channel runs on the next pass.
  void initialize(double* props) const;

  [[nodiscard]] std::size_t component_count() const { return components_.size(); }
  [[nodiscard]] const FcsComponent& component(std::size_t i) const { return *components_[i]; }

 private:
  friend class FcsLoader;
  struct Channel {
    std::string name;
    std::size_t first = 0, count = 0;  // range in components_
    std::size_t first_step = 0;        // its steps in steps_, then an end-of-channel step
    int exec_rate = 1;                 // run every exec_rate-th pass, with dt * exec_rate
    PropertyId counter = 0;            // hidden slot: passes since the channel last ran
    bool has_switch = false;           // execute="property" given
    PropertyId on_off = 0;
  };
  std::vector<std::unique_ptr<const FcsComponent>> components_;
  // The channels' components flattened for run(), one step each in order and an end-of-channel
  // step after each channel's; built at the end of load().
  std::vector<fcs::Step> steps_;
  std::vector<Channel> channels_;
  std::vector<std::pair<PropertyId, PropertyId>> passthrough_;
  PropertyId dt_slot_ = 0;  // hidden: the step components use when run() gets dt == 0
  std::vector<Function> pre_functions_;
  std::vector<Function> post_functions_;
};

}  // namespace aerie::fdm
