#include "aerie/core/describe.hpp"

#include <cmath>
#include <sstream>

namespace aerie::core {

namespace {

void dump(const Component& c, const Factory& factory, int depth, std::ostringstream& out) {
  const std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
  out << pad;
  if (!c.slot_name().empty() && c.label().empty()) out << c.slot_name() << ": ";
  if (!c.label().empty()) out << c.label() << ": ";
  out << c.type_name() << "  [" << (c.origin().empty() ? "(built in code)" : c.origin()) << "]\n";
  if (c.type() == nullptr) return;
  for (const SlotSpec* s : factory.all_slots(*c.type())) {
    if (s->show) {
      out << pad << "  " << s->name << " = " << s->show(c);
      if (!c.slot_given(s->name)) out << "  (default)";
      out << '\n';
      continue;
    }
    bool any = false;
    for (const auto& child : c.children()) {
      if (child->slot_name() != s->name) continue;
      if (!any && s->kind == SlotKind::List) out << pad << "  " << s->name << ":\n";
      any = true;
      dump(*child, factory, depth + (s->kind == SlotKind::List ? 2 : 1), out);
    }
    if (!any) out << pad << "  " << s->name << ": (none)\n";
  }
}

std::string range_text(const SlotSpec& s) {
  const bool lo = std::isfinite(s.min);
  const bool hi = std::isfinite(s.max);
  if (s.kind == SlotKind::Integer && s.min <= -9.2e18 && s.max >= 9.2e18) return "";
  std::string out;
  if (lo && hi) {
    out.append("[").append(format_si(s.min, "")).append(", ").append(format_si(s.max, ""));
    out.append("]");
  } else if (lo) {
    out.append(">= ").append(format_si(s.min, ""));
  } else if (hi) {
    out.append("<= ").append(format_si(s.max, ""));
  }
  return out;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|')
      out += "\\|";
    else
      out += ch;
  }
  return out;
}

}  // namespace

std::string dump_tree(const Component& root, const Factory& factory) {
  std::ostringstream out;
  dump(root, factory, 0, out);
  return out.str();
}

std::string types_markdown(const Factory& factory) {
  std::ostringstream out;
  out << "# Component types\n\n"
      << "Generated from the factory by `aerie doc types`; do not edit by hand. Regenerate with\n"
      << "`build/bin/aerie doc types -o docs/reference/types.md` after changing a type.\n\n"
      << "Values are SI inside. A slot of a physical kind takes a bare number in its SI unit\n"
      << "(unless the table says otherwise) or a unit form such as `( Feet 14000 )`:\n\n"
      << "| Kind | SI unit | Unit forms |\n|---|---|---|\n";
  for (SlotKind k : {SlotKind::Distance, SlotKind::Angle, SlotKind::Time, SlotKind::Speed,
                     SlotKind::Frequency}) {
    std::string forms;
    for (const auto& f : unit_forms(k)) {
      if (!forms.empty()) forms += ", ";
      forms.append("`").append(f).append("`");
    }
    out << "| " << kind_name(k) << " | " << si_unit(k) << " | " << forms << " |\n";
  }
  out << "\nOther kinds: number, integer, bool (`true`/`false`), string (`\"text\"`), "
      << "identifier (a bare name from a fixed set), vector (`[ 1 2 3 ]`), component (one "
      << "nested `( Type ... )` form) and list (`{ label: ( Type ... ) ... }`).\n";

  for (const TypeInfo* t : factory.types()) {
    out << "\n## " << t->name << "\n\n";
    const TypeInfo* base = factory.base_of(*t);
    out << "Derives from " << (base != nullptr ? "`" + base->name + "`" : "`Component`")
        << (t->create ? "" : " (abstract)") << ". " << t->doc << "\n\n";
    std::unique_ptr<Component> sample = t->create ? t->create() : nullptr;
    if (!t->slots.empty()) {
      out << "| Slot | Kind | Unit | Default | Range | Description |\n"
          << "|---|---|---|---|---|---|\n";
      for (const SlotSpec& s : t->slots) {
        std::string unit(si_unit(s.kind));
        if (!s.bare_unit.empty()) unit += " (bare number: " + s.bare_unit + ")";
        std::string kind(kind_name(s.kind));
        if (s.kind == SlotKind::Component || s.kind == SlotKind::List) {
          const TypeInfo* b = s.base ? factory.find(*s.base) : nullptr;
          kind += " of " + (b != nullptr ? b->name : std::string("Component"));
        }
        if (s.kind == SlotKind::Identifier) {
          std::string choices;
          for (const auto& c : s.choices) {
            if (!choices.empty()) choices += ", ";
            choices += c;
          }
          kind.append(" (").append(choices).append(")");
        }
        std::string def = (sample && s.show) ? s.show(*sample) : "";
        if (s.kind == SlotKind::Component || s.kind == SlotKind::List) def = "none";
        if (s.is_required) def = "required";
        std::string range = range_text(s);
        out << "| `" << s.name << "` | " << escape(kind) << " | " << escape(unit) << " | "
            << escape(def) << " | " << escape(range) << " | " << escape(s.doc) << " |\n";
      }
    } else {
      out << "No slots of its own.\n";
    }
    if (base != nullptr) {
      out << "\nInherited slots:";
      for (const TypeInfo* b = base; b != nullptr; b = factory.base_of(*b)) {
        for (const SlotSpec& s : b->slots) out << " `" << s.name << "`";
        out << " (from " << b->name << ")";
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace aerie::core
