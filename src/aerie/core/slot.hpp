#pragma once
// Slots: the typed, documented settings of a component type, and the table that declares them.
//
// A type declares its slots once, in a static function of its own file:
//
//   static void declare_slots(SlotTable<Player>& t) {
//     t.integer("id", &Player::id_, "Unique player id (as in DIS)").range(1, 65535).required();
//     t.distance("initAlt", &Player::init_alt_m_, "Initial altitude above the ellipsoid");
//   }
//
// Each slot binds a member, so setting a slot is a direct store through a member pointer:
// no name comparisons and no dynamic_cast. Values arrive in SI: the Factory converts unit
// forms (`( Feet 14000 )`) of the slot's kind and rejects the others. A bare number is SI
// unless the slot declares another bare unit (latitude in degrees, as OpenEaagles has it).

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>
#include <variant>
#include <vector>

#include "aerie/core/component.hpp"

namespace aerie::core {

enum class SlotKind : std::uint8_t {
  Distance,    // metres
  Angle,       // radians
  Time,        // seconds
  Speed,       // metres per second
  Frequency,   // hertz
  Number,      // a plain number
  Integer,     // a whole number
  Bool,        // true / false
  String,      // "text"
  Identifier,  // one of a fixed set of names (side: blue)
  Vector,      // [ 1 2 3 ]
  Component,   // one nested component of a base type
  List,        // { a: ( T ... ) b: ( T ... ) } of a base type
};

// Human name of a kind ("distance") and the SI unit its values carry ("m"; empty if none).
std::string_view kind_name(SlotKind kind);
std::string_view si_unit(SlotKind kind);
// The unit forms a value of this kind may be written in ("Meters", "Feet", ...).
std::vector<std::string> unit_forms(SlotKind kind);

// A unit form a scenario may write: `( Feet 14000 )` is a distance of 14000 * 0.3048 m.
struct UnitForm {
  std::string_view name;
  SlotKind kind;
  double to_si;
};
// The unit form of that name, or null.
const UnitForm* find_unit_form(std::string_view name);

struct LabeledComponent {
  std::string label;
  std::unique_ptr<Component> component;
};
using ComponentList = std::vector<LabeledComponent>;

// A converted slot value, as the setter receives it (the alternative matches the kind).
using SlotValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>,
                               std::unique_ptr<Component>, ComponentList>;

struct SlotSpec {
  std::string name;
  SlotKind kind = SlotKind::Number;
  std::string doc;
  double min = -std::numeric_limits<double>::infinity();  // SI, inclusive
  double max = std::numeric_limits<double>::infinity();
  bool is_required = false;
  // A bare number means this unit (e.g. "Degrees", scale kDegToRad); empty: SI.
  std::string bare_unit;
  double bare_scale = 1.0;
  // Component / List: the C++ base type the values must derive from (nullopt: any component).
  std::optional<std::type_index> base;
  std::vector<std::string> choices;  // Identifier: the accepted names
  std::size_t vector_size = 0;       // Vector: required length, 0 for any

  std::function<void(Component&, SlotValue&&)> set;
  // The current value as text in SI with its unit (for dump and the default in the docs);
  // empty for Component and List slots, whose values are the component's children.
  std::function<std::string(const Component&)> show;

  SlotSpec& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  SlotSpec& at_least(double lo) {
    min = lo;
    return *this;
  }
  SlotSpec& required() {
    is_required = true;
    return *this;
  }
  SlotSpec& bare(std::string unit, double scale) {
    bare_unit = std::move(unit);
    bare_scale = scale;
    return *this;
  }
  SlotSpec& size(std::size_t n) {
    vector_size = n;
    return *this;
  }
};

// Formats a number as `aerie dump` shows it: shortest round-trip form, then the unit.
std::string format_si(double value, std::string_view unit);

// Declares the slots of type T (see the file comment). T's base's slots are inherited: the
// Factory looks a slot up in T's table, then in its base's, and so on.
template <class T>
class SlotTable final {
 public:
  explicit SlotTable(std::vector<SlotSpec>& out) : out_(out) {}

  SlotSpec& distance(std::string name, double T::*m, std::string doc) {
    return real(std::move(name), SlotKind::Distance, m, std::move(doc));
  }
  SlotSpec& angle(std::string name, double T::*m, std::string doc) {
    return real(std::move(name), SlotKind::Angle, m, std::move(doc));
  }
  SlotSpec& time(std::string name, double T::*m, std::string doc) {
    return real(std::move(name), SlotKind::Time, m, std::move(doc));
  }
  SlotSpec& speed(std::string name, double T::*m, std::string doc) {
    return real(std::move(name), SlotKind::Speed, m, std::move(doc));
  }
  SlotSpec& frequency(std::string name, double T::*m, std::string doc) {
    return real(std::move(name), SlotKind::Frequency, m, std::move(doc));
  }
  SlotSpec& number(std::string name, double T::*m, std::string doc) {
    return real(std::move(name), SlotKind::Number, m, std::move(doc));
  }

  template <class I>
  SlotSpec& integer(std::string name, I T::*m, std::string doc) {
    static_assert(std::is_integral_v<I> && !std::is_same_v<I, bool>);
    SlotSpec& s = add(std::move(name), SlotKind::Integer, std::move(doc));
    s.min = static_cast<double>(std::numeric_limits<I>::min());
    s.max = static_cast<double>(std::numeric_limits<I>::max());
    s.set = [m](Component& c, SlotValue&& v) {
      self(c).*m = static_cast<I>(std::get<std::int64_t>(v));
    };
    s.show = [m](const Component& c) { return std::to_string(self(c).*m); };
    return s;
  }

  SlotSpec& boolean(std::string name, bool T::*m, std::string doc) {
    SlotSpec& s = add(std::move(name), SlotKind::Bool, std::move(doc));
    s.set = [m](Component& c, SlotValue&& v) { self(c).*m = std::get<bool>(v); };
    s.show = [m](const Component& c) { return std::string(self(c).*m ? "true" : "false"); };
    return s;
  }

  SlotSpec& string(std::string name, std::string T::*m, std::string doc) {
    SlotSpec& s = add(std::move(name), SlotKind::String, std::move(doc));
    s.set = [m](Component& c, SlotValue&& v) { self(c).*m = std::move(std::get<std::string>(v)); };
    s.show = [m](const Component& c) {
      std::string out = "\"";
      return out.append(self(c).*m).append("\"");
    };
    return s;
  }

  // An enumeration written as a bare name; `choices` maps each accepted name to its value.
  template <class E>
  SlotSpec& identifier(std::string name, E T::*m, std::vector<std::pair<std::string, E>> choices,
                       std::string doc) {
    SlotSpec& s = add(std::move(name), SlotKind::Identifier, std::move(doc));
    for (const auto& [n, e] : choices) s.choices.push_back(n);
    s.set = [m, choices](Component& c, SlotValue&& v) {
      const auto& text = std::get<std::string>(v);
      for (const auto& [n, e] : choices) {
        if (n == text) self(c).*m = e;
      }
    };
    s.show = [m, choices](const Component& c) {
      for (const auto& [n, e] : choices) {
        if (self(c).*m == e) return n;
      }
      return std::string("?");
    };
    return s;
  }

  SlotSpec& vector(std::string name, std::vector<double> T::*m, std::string doc) {
    SlotSpec& s = add(std::move(name), SlotKind::Vector, std::move(doc));
    s.set = [m](Component& c, SlotValue&& v) {
      self(c).*m = std::move(std::get<std::vector<double>>(v));
    };
    s.show = [m](const Component& c) {
      std::string out = "[";
      for (double x : self(c).*m) out.append(" ").append(format_si(x, ""));
      return out.append(" ]");
    };
    return s;
  }

  // One nested component deriving from B; T adopts it as a child and `m` points to it.
  template <class B>
  SlotSpec& component(std::string name, B* T::*m, std::string doc) {
    static_assert(std::is_base_of_v<Component, B>);
    SlotSpec& s = add(std::move(name), SlotKind::Component, std::move(doc));
    if constexpr (!std::is_same_v<B, Component>) s.base = std::type_index(typeid(B));
    s.set = [m, slot = s.name](Component& c, SlotValue&& v) {
      Component* child = c.adopt(std::move(std::get<std::unique_ptr<Component>>(v)), slot);
      self(c).*m = static_cast<B*>(child);  // the Factory checked that child derives from B
    };
    return s;
  }

  // A list of components deriving from B, in source order, each adopted with its label.
  template <class B>
  SlotSpec& list(std::string name, std::vector<B*> T::*m, std::string doc) {
    static_assert(std::is_base_of_v<Component, B>);
    SlotSpec& s = add(std::move(name), SlotKind::List, std::move(doc));
    if constexpr (!std::is_same_v<B, Component>) s.base = std::type_index(typeid(B));
    s.set = [m, slot = s.name](Component& c, SlotValue&& v) {
      for (auto& item : std::get<ComponentList>(v)) {
        Component* child = c.adopt(std::move(item.component), slot, std::move(item.label));
        (self(c).*m).push_back(static_cast<B*>(child));
      }
    };
    return s;
  }

 private:
  static T& self(Component& c) { return static_cast<T&>(c); }
  static const T& self(const Component& c) { return static_cast<const T&>(c); }

  SlotSpec& add(std::string name, SlotKind kind, std::string doc) {
    SlotSpec s;
    s.name = std::move(name);
    s.kind = kind;
    s.doc = std::move(doc);
    out_.push_back(std::move(s));
    return out_.back();
  }
  SlotSpec& real(std::string name, SlotKind kind, double T::*m, std::string doc) {
    SlotSpec& s = add(std::move(name), kind, std::move(doc));
    s.set = [m](Component& c, SlotValue&& v) { self(c).*m = std::get<double>(v); };
    s.show = [m, kind](const Component& c) { return format_si(self(c).*m, si_unit(kind)); };
    return s;
  }

  std::vector<SlotSpec>& out_;
};

}  // namespace aerie::core
