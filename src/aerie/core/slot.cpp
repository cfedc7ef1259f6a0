#include "aerie/core/slot.hpp"

#include <array>
#include <charconv>

#include "aerie/base/units.hpp"

namespace aerie::core {

namespace {
// The unit forms a scenario may write, by kind. Facts from base/units.hpp.
constexpr std::array kUnits{
    UnitForm{"Meters", SlotKind::Distance, 1.0},
    UnitForm{"Feet", SlotKind::Distance, units::kFootToMeter},
    UnitForm{"NauticalMiles", SlotKind::Distance, units::kNauticalMileToMeter},
    UnitForm{"Kilometers", SlotKind::Distance, units::kKilometerToMeter},
    UnitForm{"Degrees", SlotKind::Angle, units::kDegToRad},
    UnitForm{"Radians", SlotKind::Angle, 1.0},
    UnitForm{"Seconds", SlotKind::Time, 1.0},
    UnitForm{"MilliSeconds", SlotKind::Time, 1e-3},
    UnitForm{"Minutes", SlotKind::Time, units::kMinuteToSecond},
    UnitForm{"Hours", SlotKind::Time, units::kHourToSecond},
    UnitForm{"MetersPerSecond", SlotKind::Speed, 1.0},
    UnitForm{"Knots", SlotKind::Speed, units::kKnotToMps},
    UnitForm{"FeetPerSecond", SlotKind::Speed, units::kFpsToMps},
    UnitForm{"Hertz", SlotKind::Frequency, 1.0},
};
}  // namespace

const UnitForm* find_unit_form(std::string_view name) {
  for (const auto& u : kUnits) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

std::vector<std::string> unit_forms(SlotKind kind) {
  std::vector<std::string> out;
  for (const auto& u : kUnits) {
    if (u.kind == kind) out.emplace_back(u.name);
  }
  return out;
}

std::string_view kind_name(SlotKind kind) {
  switch (kind) {
    case SlotKind::Distance:
      return "distance";
    case SlotKind::Angle:
      return "angle";
    case SlotKind::Time:
      return "time";
    case SlotKind::Speed:
      return "speed";
    case SlotKind::Frequency:
      return "frequency";
    case SlotKind::Number:
      return "number";
    case SlotKind::Integer:
      return "integer";
    case SlotKind::Bool:
      return "bool";
    case SlotKind::String:
      return "string";
    case SlotKind::Identifier:
      return "identifier";
    case SlotKind::Vector:
      return "vector";
    case SlotKind::Component:
      return "component";
    case SlotKind::List:
      return "list";
  }
  return "?";
}

std::string_view si_unit(SlotKind kind) {
  switch (kind) {
    case SlotKind::Distance:
      return "m";
    case SlotKind::Angle:
      return "rad";
    case SlotKind::Time:
      return "s";
    case SlotKind::Speed:
      return "m/s";
    case SlotKind::Frequency:
      return "Hz";
    default:
      return "";
  }
}

std::string format_si(double value, std::string_view unit) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  std::string out(buf.data(), res.ptr);
  if (!unit.empty()) {
    out += ' ';
    out += unit;
  }
  return out;
}

}  // namespace aerie::core
