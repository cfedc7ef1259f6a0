#include "aerie/core/factory.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <set>

#include "aerie/base/spelling.hpp"
#include "aerie/base/units.hpp"

namespace aerie::core {

// ---------------------------------------------------------------------------------------------
// Messages about values

namespace {

std::string join(const std::vector<std::string>& names, std::string_view sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += sep;
    out += names[i];
  }
  return out;
}

std::string describe_node(const edl::Node& n) {
  switch (n.kind) {
    case edl::NodeKind::Number:
      return (n.is_integer ? "the integer " : "the number ") + edl::clip(n.text);
    case edl::NodeKind::String:
      return "the string \"" + edl::clip(n.text) + "\"";
    case edl::NodeKind::Identifier:
      return "the name '" + edl::clip(n.text) + "'";
    case edl::NodeKind::Form: {
      if (const UnitForm* u = find_unit_form(n.text)) {
        return "a " + std::string(kind_name(u->kind)) + " ( " + n.text + " ... )";
      }
      return "a ( " + edl::clip(n.text) + " ... ) form";
    }
    case edl::NodeKind::List:
      return "a { ... } list";
    case edl::NodeKind::Vector:
      return "a [ ... ] vector";
  }
  return "a value";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Registry

Factory& Factory::instance() {
  static Factory factory;
  return factory;
}

bool Factory::add(TypeInfo info) {
  if (staging_) {
    info.library = staging_library_;
    staged_.push_back(std::move(info));
    return true;
  }
  if (by_name_.count(info.name) != 0) return false;
  by_type_.emplace(info.type, info.name);
  std::string name = info.name;
  by_name_.emplace(std::move(name), std::move(info));
  return true;
}

void Factory::begin_plugin(std::string library) {
  staging_ = true;
  staging_library_ = std::move(library);
  staged_.clear();
}

void Factory::discard_plugin() {
  staging_ = false;
  staged_.clear();
}

std::string Factory::commit_plugin() {
  staging_ = false;
  auto where = [](const std::string& library) {
    return library.empty() ? std::string("aerie itself") : library;
  };
  std::string refused;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const TypeInfo& t = staged_[i];
    const TypeInfo* existing = find(t.name);
    const TypeInfo* earlier = nullptr;
    for (std::size_t j = 0; j < i; ++j) {
      if (staged_[j].name == t.name) earlier = &staged_[j];
    }
    if (existing != nullptr || earlier != nullptr) {
      const TypeInfo& other = existing != nullptr ? *existing : *earlier;
      if (!refused.empty()) refused += "; ";
      refused += "type '" + t.name + "' of " + where(t.library) + " is already registered by " +
                 where(other.library);
    }
  }
  if (refused.empty()) {
    for (TypeInfo& t : staged_) add(std::move(t));
  }
  staged_.clear();
  return refused;
}

const TypeInfo* Factory::find(std::string_view name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &it->second;
}

const TypeInfo* Factory::find(std::type_index type) const {
  const auto it = by_type_.find(type);
  return it == by_type_.end() ? nullptr : find(it->second);
}

const TypeInfo* Factory::base_of(const TypeInfo& t) const {
  return t.base ? find(*t.base) : nullptr;
}

bool Factory::is_a(const TypeInfo& t, const TypeInfo* base) const {
  if (base == nullptr) return true;
  for (const TypeInfo* p = &t; p != nullptr; p = base_of(*p)) {
    if (p == base) return true;
  }
  return false;
}

const SlotSpec* Factory::find_slot(const TypeInfo& t, std::string_view slot) const {
  for (const TypeInfo* p = &t; p != nullptr; p = base_of(*p)) {
    for (const auto& s : p->slots) {
      if (s.name == slot) return &s;
    }
  }
  return nullptr;
}

std::vector<const SlotSpec*> Factory::all_slots(const TypeInfo& t) const {
  std::vector<const TypeInfo*> chain;
  for (const TypeInfo* p = &t; p != nullptr; p = base_of(*p)) chain.push_back(p);
  std::vector<const SlotSpec*> out;
  std::set<std::string_view> seen;  // a derived type may redeclare (override) a base's slot
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    for (const auto& s : (*it)->slots) {
      const SlotSpec* nearest = find_slot(t, s.name);
      if (seen.insert(s.name).second) out.push_back(nearest);
    }
  }
  return out;
}

std::vector<const TypeInfo*> Factory::types() const {
  std::vector<const TypeInfo*> out;
  out.reserve(by_name_.size());
  for (const auto& [name, info] : by_name_) out.push_back(&info);
  return out;
}

std::vector<std::string> Factory::type_names() const {
  std::vector<std::string> out;
  out.reserve(by_name_.size());
  for (const auto& [name, info] : by_name_) out.push_back(name);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Builder

std::filesystem::path Builder::source_dir(const edl::Location& loc) const {
  if (loc.line == 0 || loc.file_id >= sources_.files().size()) return {};
  const std::string& name = sources_.file(loc.file_id).name;
  if (name.empty() || name.front() == '<') return {};  // "<string>", "<command line>"
  return std::filesystem::path(name).parent_path();
}

std::string Builder::describe(const edl::Location& loc) const {
  if (loc.line == 0 || loc.file_id >= sources_.files().size()) return "(built in code)";
  std::string out = sources_.format_location(loc);
  const edl::Location* from = &sources_.file(loc.file_id).included_from;
  while (from->line != 0 && from->file_id < sources_.files().size()) {
    out += " (included from " + sources_.file(from->file_id).name + ":" +
           std::to_string(from->line) + ")";
    from = &sources_.file(from->file_id).included_from;
  }
  return out;
}

std::string Builder::base_name(const SlotSpec& spec) const {
  if (!spec.base) return "component";
  const TypeInfo* b = factory_.find(*spec.base);
  return b != nullptr ? b->name : "component";
}

std::unique_ptr<Component> Builder::build_document(const edl::Document& doc, const TypeInfo* base) {
  if (doc.items.empty()) {
    diags_.error({}, "the scenario is empty: expected one ( " +
                         (base != nullptr ? base->name : std::string("Type")) + " ... ) form");
    return nullptr;
  }
  const auto& first = doc.items.front();
  if (doc.items.size() > 1) {
    diags_.error(doc.items[1].value->location,
                 "a scenario holds one top-level form; this is a second one");
  }
  if (!first.value || first.value->kind != edl::NodeKind::Form) {
    diags_.error(first.value ? first.value->location : first.label_location,
                 "expected a ( " + (base != nullptr ? base->name : std::string("Type")) +
                     " ... ) form at the top of the scenario");
    return nullptr;
  }
  return build(*first.value, base);
}

bool Builder::stop_at_error_limit(const edl::Location& where) {
  if (!diags_.at_error_limit()) return false;
  if (!stopped_) {
    stopped_ = true;
    diags_.note(where, "too many errors; stopping here");
  }
  return true;
}

std::unique_ptr<Component> Builder::build(const edl::Node& node, const TypeInfo* base) {
  // Past the error limit the load has failed: building on would only take time (and find
  // errors nobody is shown).
  if (stop_at_error_limit(node.location)) return nullptr;
  const std::string wanted = base != nullptr ? base->name : "component";
  if (node.kind != edl::NodeKind::Form) {
    diags_.error(node.location, "expected a " + wanted + " form, got " + describe_node(node));
    return nullptr;
  }
  const TypeInfo* type = factory_.find(node.text);
  if (type == nullptr) {
    std::string msg = "unknown type '" + edl::clip(node.text) + "'";
    if (find_unit_form(node.text) != nullptr) {
      msg += " (a unit, not a " + wanted + ")";
    } else {
      msg += edl::did_you_mean(node.text, factory_.type_names());
    }
    diags_.error(node.location, msg);
    return nullptr;
  }
  if (!factory_.is_a(*type, base)) {
    diags_.error(node.location, "type '" + type->name + "' is not a " + wanted);
    return nullptr;
  }
  if (!type->create) {
    diags_.error(node.location, "type '" + type->name + "' is abstract; use one derived from it");
    return nullptr;
  }
  std::unique_ptr<Component> c = type->create();
  c->set_origin(type, node.location, describe(node.location), source_dir(node.location));

  if (!node.args.empty()) {
    diags_.error(node.args.front()->location,
                 "unexpected value in ( " + type->name + " ... ): slots are written 'name: value'");
  }
  std::vector<std::string> known;
  for (const SlotSpec* s : factory_.all_slots(*type)) known.push_back(s->name);
  // Plain values first, nested components after, each group in source order: a nested
  // component (or a build_slot hook) then sees its parent's values whatever their order.
  std::vector<const edl::Slot*> order;
  order.reserve(node.slots.size());
  auto nested = [&](const edl::Slot& slot) {
    const SlotSpec* spec = factory_.find_slot(*type, slot.name);
    return spec != nullptr && (spec->kind == SlotKind::Component || spec->kind == SlotKind::List);
  };
  for (const auto& slot : node.slots) {
    if (!nested(slot)) order.push_back(&slot);
  }
  for (const auto& slot : node.slots) {
    if (nested(slot)) order.push_back(&slot);
  }
  std::vector<const edl::Slot*> given;
  for (const edl::Slot* slot_ptr : order) {
    if (stop_at_error_limit(slot_ptr->name_location)) return nullptr;
    const edl::Slot& slot = *slot_ptr;
    if (slot.value && c->build_slot(node, slot, *this)) {
      c->note_slot_given(slot.name);
      continue;
    }
    const SlotSpec* spec = factory_.find_slot(*type, slot.name);
    if (spec == nullptr) {
      diags_.error(slot.name_location, "unknown slot '" + edl::clip(slot.name) + "' in " +
                                           type->name + edl::did_you_mean(slot.name, known));
      continue;
    }
    const auto dup = std::find_if(given.begin(), given.end(),
                                  [&](const edl::Slot* g) { return g->name == slot.name; });
    if (dup != given.end()) {
      diags_.error(slot.name_location, "slot '" + slot.name + "' given twice in " + type->name);
      diags_.note((*dup)->name_location, "first given here");
      continue;
    }
    given.push_back(&slot);
    if (!slot.value) continue;  // the reader reported it
    SlotValue value;
    if (!convert(*spec, *slot.value, type->name, value)) continue;
    spec->set(*c, std::move(value));
    c->note_slot_given(slot.name);
  }
  if (stop_at_error_limit(node.location)) return nullptr;
  auto written = [&](const std::string& name) {
    return std::any_of(given.begin(), given.end(),
                       [&](const edl::Slot* g) { return g->name == name; });
  };
  for (const SlotSpec* s : factory_.all_slots(*type)) {
    // A slot written with a bad value was reported as such; it is not missing too.
    if (s->is_required && !c->slot_given(s->name) && !written(s->name)) {
      diags_.error(node.location, "missing required slot '" + s->name + "' in " + type->name +
                                      " (" + s->doc + ")");
    }
  }
  c->validate(diags_);
  return c;
}

bool Builder::check_range(const SlotSpec& spec, const edl::Node& value, double si) {
  if (std::isfinite(si) && si >= spec.min && si <= spec.max) return true;
  const std::string_view unit = si_unit(spec.kind);
  std::string range;
  if (std::isfinite(spec.min) && std::isfinite(spec.max)) {
    range = "[" + format_si(spec.min, "") + ", " + format_si(spec.max, "") + "]";
  } else if (std::isfinite(spec.min)) {
    range = ">= " + format_si(spec.min, "");
  } else if (std::isfinite(spec.max)) {
    range = "<= " + format_si(spec.max, "");
  } else {
    range = "finite";
  }
  if (!unit.empty()) range += " " + std::string(unit);
  diags_.error(value.location, "value out of range for slot '" + spec.name +
                                   "': " + format_si(si, unit) + " is not " + range);
  return false;
}

bool Builder::convert_real(const SlotSpec& spec, const edl::Node& value, double& out) {
  const SlotKind kind = spec.kind;
  if (value.kind == edl::NodeKind::Number) {
    out = value.number * spec.bare_scale;
    return check_range(spec, value, out);
  }
  const auto units = unit_forms(kind);
  const std::string expected =
      std::string(kind_name(kind)) + (units.empty() ? "" : " (a number or " + join(units) + ")");
  if (value.kind == edl::NodeKind::Form && kind != SlotKind::Number) {
    const UnitForm* unit = find_unit_form(value.text);
    if (unit != nullptr && unit->kind == kind) {
      if (value.args.size() != 1 || value.args[0]->kind != edl::NodeKind::Number ||
          !value.slots.empty()) {
        diags_.error(value.location, "( " + value.text + " ... ) takes exactly one number");
        return false;
      }
      out = value.args[0]->number * unit->to_si;
      return check_range(spec, value, out);
    }
    if (unit == nullptr && factory_.find(value.text) == nullptr) {
      diags_.error(value.location, "wrong value type for slot '" + spec.name + "': expected a " +
                                       expected + ", got unknown unit '" + edl::clip(value.text) +
                                       "'" + edl::did_you_mean(value.text, units));
      return false;
    }
  }
  diags_.error(value.location, "wrong value type for slot '" + spec.name + "': expected a " +
                                   expected + ", got " + describe_node(value));
  return false;
}

bool Builder::convert(const SlotSpec& spec, const edl::Node& value, std::string_view owner,
                      SlotValue& out) {
  auto wrong = [&](std::string_view expected) {
    diags_.error(value.location, "wrong value type for slot '" + spec.name + "' of " +
                                     std::string(owner) + ": expected " + std::string(expected) +
                                     ", got " + describe_node(value));
    return false;
  };
  switch (spec.kind) {
    case SlotKind::Distance:
    case SlotKind::Angle:
    case SlotKind::Time:
    case SlotKind::Speed:
    case SlotKind::Frequency:
    case SlotKind::Number: {
      double v = 0.0;
      if (!convert_real(spec, value, v)) return false;
      out = v;
      return true;
    }
    case SlotKind::Integer: {
      if (value.kind != edl::NodeKind::Number || !value.is_integer) return wrong("an integer");
      if (!check_range(spec, value, value.number)) return false;
      // Numbers arrive as doubles, exact for whole numbers up to 2^53; past that a 64-bit
      // slot would get a rounded value (or, at 2^63, one std::int64_t cannot hold).
      constexpr double kExact = 9007199254740992.0;  // 2^53
      if (std::fabs(value.number) > kExact) {
        diags_.error(value.location, "value out of range for slot '" + spec.name +
                                         "': " + edl::clip(value.text) +
                                         " is beyond 2^53 (9007199254740992), the largest "
                                         "whole number a slot reads exactly");
        return false;
      }
      out = static_cast<std::int64_t>(value.number);
      return true;
    }
    case SlotKind::Bool: {
      if (value.kind == edl::NodeKind::Identifier &&
          (value.text == "true" || value.text == "false")) {
        out = value.text == "true";
        return true;
      }
      return wrong("true or false");
    }
    case SlotKind::String: {
      if (value.kind != edl::NodeKind::String) return wrong("a string");
      out = value.text;
      return true;
    }
    case SlotKind::Identifier: {
      if (value.kind != edl::NodeKind::Identifier) return wrong("one of " + join(spec.choices));
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), value.text) == spec.choices.end()) {
        diags_.error(value.location, "'" + edl::clip(value.text) +
                                         "' is not a valid value for slot '" + spec.name +
                                         "' (one of " + join(spec.choices) + ")" +
                                         edl::did_you_mean(value.text, spec.choices));
        return false;
      }
      out = value.text;
      return true;
    }
    case SlotKind::Vector: {
      if (value.kind != edl::NodeKind::Vector) return wrong("a [ ... ] vector of numbers");
      std::vector<double> v;
      for (const auto& a : value.args) {
        if (a->kind != edl::NodeKind::Number) {
          diags_.error(a->location, "vector elements must be numbers, got " + describe_node(*a));
          return false;
        }
        v.push_back(a->number);
      }
      if (spec.vector_size != 0 && v.size() != spec.vector_size) {
        diags_.error(value.location, "slot '" + spec.name + "' needs " +
                                         std::to_string(spec.vector_size) + " numbers, got " +
                                         std::to_string(v.size()));
        return false;
      }
      out = std::move(v);
      return true;
    }
    case SlotKind::Component: {
      if (value.kind != edl::NodeKind::Form) return wrong("a " + base_name(spec) + " form");
      auto c = build(value, spec.base ? factory_.find(*spec.base) : nullptr);
      if (!c) return false;
      out = std::move(c);
      return true;
    }
    case SlotKind::List: {
      const TypeInfo* base = spec.base ? factory_.find(*spec.base) : nullptr;
      // Items that fail are reported and left out; the rest still get checked (e.g. for
      // duplicate ids), so one run shows every problem.
      ComponentList list;
      auto add = [&](const std::string& label, const edl::Node& item) {
        if (auto c = build(item, base)) list.push_back({label, std::move(c)});
      };
      if (value.kind == edl::NodeKind::Form) {
        add({}, value);  // a single item may be written without braces
      } else if (value.kind == edl::NodeKind::List) {
        for (const auto& item : value.items) {
          if (stop_at_error_limit(item.value ? item.value->location : item.label_location)) {
            break;
          }
          if (item.value) add(item.label, *item.value);
        }
      } else {
        return wrong("a { ... } list of " + base_name(spec) + " forms");
      }
      out = std::move(list);
      return true;
    }
  }
  return false;
}

}  // namespace aerie::core
