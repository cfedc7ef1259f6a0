#pragma once
// The property catalog: JSBSim's property tree flattened at load time. Every property name used by
// a model (aero/qbar-psf, fcs/elevator-pos-rad, ...) is given a slot index; each aircraft then
// keeps ONE contiguous array of doubles indexed by those slots, and stepping reads and writes
// that array with no string work. The catalog is load-time only: it lives with the compiled,
// immutable model, and is never touched while stepping.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace aerie::fdm {

class LoadReport;

using PropertyId = std::uint32_t;

class PropertyCatalog final {
 public:
  // JSBSim's spelling of a property path made canonical: surrounding blanks trimmed, a leading
  // '/' and a leading "fdm/jsbsim/" dropped, and "[0]" indices removed ("engine[0]/thrust-lbs"
  // is "engine/thrust-lbs", as in JSBSim's property tree). Case is kept (JSBSim is case
  // sensitive); component names are lower-cased by fcs, as JSBSim does, before they get here.
  [[nodiscard]] static std::string normalize(std::string_view name);

  // JSBSim's FGPropertyManager::mkPropertyName: white space becomes '-', and with `lowercase`
  // upper-case letters become lower case ("Pitch Trim Sum" -> "pitch-trim-sum").
  [[nodiscard]] static std::string make_property_name(std::string_view name, bool lowercase);

  // Finds or creates the slot for a property. A new slot starts at 0.
  PropertyId intern(std::string_view name);
  [[nodiscard]] std::optional<PropertyId> find(std::string_view name) const;
  // The canonical name; hidden slots are named "<owner>#hidden<n>".
  [[nodiscard]] const std::string& name(PropertyId id) const;
  // Number of slots, hidden ones included: the length of the per-aircraft array.
  [[nodiscard]] std::size_t size() const { return names_.size(); }

  // Starting value of a slot in every new aircraft.
  void set_initial(PropertyId id, double value);
  [[nodiscard]] double initial(PropertyId id) const;
  [[nodiscard]] bool has_initial(PropertyId id) const;
  // The per-aircraft array's starting contents (size() values).
  [[nodiscard]] std::vector<double> initial_values() const;

  // An anonymous slot for component memory (a filter's previous input, an integrator's sum...).
  // It has no findable name, so no model file can read or write it by accident.
  PropertyId add_hidden(std::string_view owner);
  [[nodiscard]] bool is_hidden(PropertyId id) const;

  // Bookkeeping for the "read but never written" check. `where` is a location ("file:line:
  // <element>") or a short source such as "engine" or "input" for values set from outside.
  void note_read(PropertyId id, std::string_view where);
  void note_written(PropertyId id, std::string_view where);
  [[nodiscard]] bool is_written(PropertyId id) const;
  // A warning for every named property that is read somewhere but is never written and has no
  // declared initial value ("property X is read at file:line but never written").
  void report_unwritten(LoadReport& report) const;

 private:
  struct Slot {
    double initial = 0.0;
    bool has_initial = false;
    bool hidden = false;
    std::string first_read;  // where it was first read, empty if never
    std::string first_write;
  };
  std::vector<std::string> names_;
  std::vector<Slot> slots_;
  std::unordered_map<std::string, PropertyId> index_;
};

// A property reference as JSBSim writes it in <property>, <input>, <independentVar>...: a
// leading '-' negates, and '#' stands for `prefix` when prefix is a number (the engine index in
// engine files). The reference is interned and noted as read at `where`. An empty name, or a
// '#' without a numeric prefix, is an error (the result then reads a slot that stays 0).
struct PropertyRef {
  PropertyId id = 0;
  double sign = 1.0;
};
PropertyRef parse_property_ref(std::string_view text, std::string_view prefix,
                               PropertyCatalog& catalog, const std::string& where,
                               LoadReport& report);
// True if `text` is a non-empty string of decimal digits (JSBSim's test for a numeric prefix).
[[nodiscard]] bool is_index_prefix(std::string_view text);

}  // namespace aerie::fdm
