// Loading JSBSim's <flight_control>, <autopilot> and <system> elements (and <system file=...>)
// into a FlightControlSystem: each component's XML read into its fcs_components.hpp class, with
// every problem reported at its file:line. The runtime is in fcs.cpp.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <list>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "aerie/fdm/fcs.hpp"
#include "aerie/fdm/fcs_components.hpp"

namespace aerie::fdm {

using fcs::Actuator;
using fcs::BasicComponent;
using fcs::Condition;
using fcs::DeadBand;
using fcs::FcsFunction;
using fcs::Filter;
using fcs::Gain;
using fcs::Kinematic;
using fcs::OutputSlot;
using fcs::Param;
using fcs::Pid;
using fcs::Summer;
using fcs::Switch;

class FcsLoader {
 public:
  FcsLoader(FlightControlSystem& fcs, const std::filesystem::path& dir, PropertyCatalog& catalog,
            LoadReport& report)
      : fcs_(fcs), dir_(dir), catalog_(catalog), report_(report) {}

  void load_element(pugi::xml_node el, const XmlDocument& doc) {
    const std::string kind = el.name();
    if (kind != "flight_control" && kind != "autopilot" && kind != "system") {
      report_.error(doc.where(el),
                    "expected <flight_control>, <autopilot> or <system>, found <" + kind + ">");
      return;
    }
    const XmlDocument* file_doc = nullptr;
    pugi::xml_node file_root;
    if (const std::string file = el.attribute("file").value(); !file.empty()) {
      file_doc = open_system_file(file, el, doc);
      if (file_doc == nullptr) return;
      file_root = file_doc->root();
      if (std::string_view(file_root.name()) != kind) {
        report_.error(file_doc->where(file_root),
                      str_cat({"read <", file_root.name(), "> while expecting <", kind, ">"}));
        return;
      }
    }
    // FGModel::Upload: the file's declarations, then the local ones override them.
    if (file_doc != nullptr) {
      declare_properties(file_root, *file_doc, false);
      declare_properties(el, doc, true);
      load_functions(file_root, *file_doc, "pre");
    } else {
      declare_properties(el, doc, false);
      load_functions(el, doc, "pre");
    }
    // The element's own channels come first, then those of the file (appended children).
    load_channels(el, doc);
    if (file_doc != nullptr) load_channels(file_root, *file_doc);
    load_functions(el, doc, "post");
    if (file_doc != nullptr) load_functions(file_root, *file_doc, "post");
    for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      const std::string_view n = c.name();
      if (n != "channel" && n != "property" && n != "function" && n != "documentation" &&
          n != "description" && n != "sensor") {
        report_.warning(doc.where(c),
                        str_cat({"<", n, "> in <", kind, "> is not supported and ignored"}));
      } else if (n == "sensor") {
        report_.error(doc.where(c), "<sensor> is not supported");
      }
    }
  }

 private:
  // FGFCS::FindFullPathName: the aircraft folder, its Systems/ folder, then a JSBSim root's
  // systems/ folder two levels up. "X" means "X.xml".
  const XmlDocument* open_system_file(const std::string& file, pugi::xml_node el,
                                      const XmlDocument& doc) {
    std::filesystem::path name(file);
    if (name.extension() != ".xml") name += ".xml";
    std::vector<std::filesystem::path> tried;
    if (name.is_absolute()) {
      tried.push_back(name);
    } else {
      tried = {dir_ / name, dir_ / "Systems" / name, dir_ / ".." / ".." / "systems" / name};
    }
    for (const std::filesystem::path& p : tried) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec)) continue;
      files_.push_back(XmlDocument::load_file(p, report_));
      return files_.back().ok() ? &files_.back() : nullptr;
    }
    std::string list;
    for (const std::filesystem::path& p : tried) list += " " + p.string();
    report_.error(doc.where(el), "system file \"" + file + "\" not found (tried" + list + ")");
    return nullptr;
  }

  // FGPropertyReader::Load: <property value="v">name</property> declares a property.
  void declare_properties(pugi::xml_node el, const XmlDocument& doc, bool override_existing) {
    for (pugi::xml_node pe = el.child("property"); pe; pe = pe.next_sibling("property")) {
      double value = 0.0;
      if (pugi::xml_attribute a = pe.attribute("value")) {
        const std::string_view text = trim_blanks(a.value());
        if (parse_number_text(text, value) != NumberText::kFinite) {
          report_.error(doc.where(pe),
                        str_cat({"property value \"", text, "\" is not a finite number"}));
          value = 0.0;
        }
      }
      const std::string name(trimmed_text(pe));
      if (PropertyCatalog::normalize(name).empty()) {
        report_.error(doc.where(pe), "empty property name");
        continue;
      }
      const std::optional<PropertyId> existing = catalog_.find(name);
      const bool defined =
          existing && (catalog_.has_initial(*existing) || catalog_.is_written(*existing));
      if (defined && !override_existing) {
        report_.warning(doc.where(pe), "property " + name + " is already defined");
        continue;
      }
      const PropertyId id = catalog_.intern(name);
      catalog_.set_initial(id, value);
      catalog_.mark_input(id);  // JSBSim's way to declare a property set from outside
    }
  }

  void load_functions(pugi::xml_node el, const XmlDocument& doc, const char* type) {
    for (pugi::xml_node f = el.child("function"); f; f = f.next_sibling("function")) {
      std::string t = f.attribute("type").value();
      if (t.empty()) t = "pre";
      if (t != type) {
        if (t != "pre" && t != "post" && std::string_view(type) == "pre") {
          report_.error(doc.where(f), "function type \"" + t + "\" is not supported");
        }
        continue;
      }
      Function fn = Function::compile(f, doc, catalog_, report_);
      if (!fn.output()) {
        report_.warning(doc.where(f), "a system function without name= has no effect");
      }
      (t == "pre" ? fcs_.pre_functions_ : fcs_.post_functions_).push_back(std::move(fn));
    }
  }

  void load_channels(pugi::xml_node el, const XmlDocument& doc) {
    for (pugi::xml_node ch = el.child("channel"); ch; ch = ch.next_sibling("channel")) {
      FlightControlSystem::Channel c;
      c.name = ch.attribute("name").value();
      if (pugi::xml_attribute r = ch.attribute("execrate")) {
        c.exec_rate = r.as_int(0);
        if (c.exec_rate < 1) {
          report_.error(doc.where(ch), str_cat({"execrate \"", r.value(),
                                                "\" must be a whole number of at least 1"}));
          c.exec_rate = 1;
        }
      }
      if (const std::string on = ch.attribute("execute").value(); !on.empty()) {
        c.has_switch = true;
        c.on_off = parse_property_ref(on, "", catalog_, doc.where(ch), report_).id;
      }
      c.counter = catalog_.add_hidden("channel " + c.name);
      catalog_.set_initial(c.counter, static_cast<double>(c.exec_rate));
      c.first = fcs_.components_.size();
      for (pugi::xml_node comp = ch.first_child(); comp; comp = comp.next_sibling()) {
        if (comp.type() != pugi::node_element) continue;
        if (std::string_view(comp.name()) == "description") continue;
        if (fcs_.components_.size() - c.first == kMaxChannelComponents) {
          report_.error(doc.where(comp),
                        str_cat({"channel '", c.name, "' has more than ",
                                 std::to_string(kMaxChannelComponents), " components"}));
          break;
        }
        if (auto made = component(comp, doc)) fcs_.components_.push_back(std::move(made));
      }
      c.count = fcs_.components_.size() - c.first;
      fcs_.channels_.push_back(std::move(c));
    }
  }

  // FGParameterValue from an element's text: a number, or a property with an optional '-'.
  Param param(pugi::xml_node e, const XmlDocument& doc) {
    return param_text(trimmed_text(e), doc.where(e));
  }

  Param param_text(std::string_view text, const std::string& where) {
    Param p;
    const std::string s(text);
    double v = 0.0;
    switch (parse_number_text(s, v)) {
      case NumberText::kFinite:
        p.value = v;
        return p;
      case NumberText::kNotFinite:  // nan, inf, 1e999: a number, but not one a model can use
        report_.error(where, "\"" + s + "\" is not a finite number");
        return p;
      case NumberText::kNotANumber:
        break;  // a property
    }
    if (s.empty()) {
      report_.error(where, "expected a number or a property, found nothing");
      return p;
    }
    const PropertyRef ref = parse_property_ref(s, "", catalog_, where, report_);
    p.is_property = true;
    p.id = ref.id;
    p.value = ref.sign;
    return p;
  }

  Param required_param(pugi::xml_node comp, const char* child, const XmlDocument& doc, bool& ok) {
    const pugi::xml_node e = comp.child(child);
    if (!e) {
      report_.error(doc.where(comp), str_cat({"<", comp.name(), "> needs <", child, ">"}));
      ok = false;
      return {};
    }
    return param(e, doc);
  }

  // Fills the FGFCSComponent parts; false (reported) on an error.
  bool common(BasicComponent& c, pugi::xml_node e, const XmlDocument& doc, int min_inputs,
              int max_inputs) {
    bool ok = true;
    c.type = e.name();
    c.name = e.attribute("name").value();
    const std::string where = doc.where(e);
    if (c.name.empty()) {
      report_.error(where, str_cat({"<", c.type, "> needs a name= attribute"}));
      ok = false;
    }
    // Inputs are properties (with an optional '-'); a number is taken as a constant input.
    for (pugi::xml_node in = e.child("input"); in; in = in.next_sibling("input")) {
      c.inputs.push_back(param(in, doc));
    }
    const int n = static_cast<int>(c.inputs.size());
    if (n < min_inputs || (max_inputs >= 0 && n > max_inputs)) {
      report_.error(where,
                    str_cat({"<", c.type, "> \"", c.name, "\" takes ",
                             max_inputs == min_inputs ? "exactly " : "at least ",
                             std::to_string(min_inputs), " <input>, found ", std::to_string(n)}));
      ok = false;
    }
    for (pugi::xml_node o = e.child("output"); o; o = o.next_sibling("output")) {
      const std::string name(trimmed_text(o));
      if (PropertyCatalog::normalize(name).empty()) {
        report_.error(doc.where(o), "empty output property name");
        ok = false;
        continue;
      }
      add_output(c, name, doc.where(o));
    }
    // The automatic output "fcs/<name>" (FGFCSComponent::bind), after the explicit outputs.
    const std::string automatic = c.name.find('/') == std::string::npos
                                      ? "fcs/" + PropertyCatalog::make_property_name(c.name, true)
                                      : c.name;
    if (!c.name.empty()) {
      add_output(c, automatic, where);
      c.output = c.outputs.back().slot;
    }
    if (const pugi::xml_node clip = e.child("clipto")) {
      const pugi::xml_node mn = clip.child("min");
      const pugi::xml_node mx = clip.child("max");
      if (!mn || !mx) {
        report_.error(doc.where(clip), "<clipto> needs both <min> and <max>");
        ok = false;
      } else {
        c.clip = true;
        c.clip_min = param(mn, doc);
        c.clip_max = param(mx, doc);
        c.cyclic = std::string_view(clip.attribute("type").value()) == "cyclic";
      }
    }
    if (e.child("delay")) {
      report_.error(doc.where(e.child("delay")), "<delay> is not supported");
      ok = false;
    }
    return ok;
  }

  void add_output(BasicComponent& c, const std::string& name, const std::string& where) {
    OutputSlot o;
    o.slot = catalog_.intern(name);
    catalog_.note_written(o.slot, where);
    // FGFCS's tied surface positions: <surface>-pos-rad / -deg update each other and mag-.
    const std::string n = catalog_.name(o.slot);
    static constexpr std::string_view kSurfaces[] = {
        "left-aileron", "right-aileron", "elevator", "rudder", "flap", "speedbrake", "spoiler"};
    for (const std::string_view s : kSurfaces) {
      const std::string base = str_cat({"fcs/", s, "-pos-"});
      const bool rad = n == base + "rad";
      const bool deg = n == base + "deg";
      if (!rad && !deg) continue;
      o.link = rad ? OutputSlot::Link::kRad : OutputSlot::Link::kDeg;
      o.other = catalog_.intern(base + (rad ? "deg" : "rad"));
      catalog_.note_written(o.other, where);
      if (s != "flap") {
        o.has_mag = true;
        o.mag = catalog_.intern(str_cat({"fcs/mag-", s, "-pos-rad"}));
        catalog_.note_written(o.mag, where);
      }
    }
    c.outputs.push_back(o);
  }

  PropertyId hidden(const BasicComponent& c) { return catalog_.add_hidden("fcs/" + c.name); }

  static double child_number(pugi::xml_node e, const char* name, double fallback,
                             const XmlDocument& doc, LoadReport& report) {
    return child_number_as(e, name, "", fallback, doc, report);
  }

  std::unique_ptr<const FcsComponent> component(pugi::xml_node e, const XmlDocument& doc) {
    const std::string type = e.name();
    const std::string where = doc.where(e);
    bool ok = true;
    if (type == "summer") {
      auto c = std::make_unique<Summer>();
      ok = common(*c, e, doc, 1, -1);
      c->bias = child_number(e, "bias", 0.0, doc, report_);
      return done(std::move(c), ok);
    }
    if (type == "pure_gain" || type == "scheduled_gain" || type == "aerosurface_scale") {
      auto c = std::make_unique<Gain>();
      ok = common(*c, e, doc, 1, 1);
      if (const pugi::xml_node g = e.child("gain")) {
        c->gain = param(g, doc);
      } else if (type == "pure_gain") {
        report_.warning(where, "no <gain> specified (default: 1.0)");
      }
      if (type == "scheduled_gain") {
        c->kind = Gain::Kind::kScheduled;
        const pugi::xml_node t = e.child("table");
        if (!t) {
          report_.error(where, "a <table> must be provided for the scheduled gain component");
          ok = false;
        } else {
          c->table = Table::compile(t, doc, catalog_, report_);
          if (!c->table || c->table->internal()) {
            if (c->table) report_.error(doc.where(t), "the table needs its independentVar");
            ok = false;
          }
        }
      } else if (type == "aerosurface_scale") {
        c->kind = Gain::Kind::kAeroScale;
        if (const pugi::xml_node d = e.child("domain"); d && d.child("min") && d.child("max")) {
          c->in_max = child_number(d, "max", 1.0, doc, report_);
          c->in_min = child_number(d, "min", -1.0, doc, report_);
        }
        const pugi::xml_node r = e.child("range");
        if (!r || !r.child("min") || !r.child("max")) {
          report_.error(where, "aerosurface_scale needs <range> with <min> and <max>");
          ok = false;
        } else {
          c->out_max = child_number(r, "max", 0.0, doc, report_);
          c->out_min = child_number(r, "min", 0.0, doc, report_);
        }
        if (const pugi::xml_node z = e.child("zero_centered")) {
          const std::string_view v = trimmed_text(z);
          if (v == "0" || v == "false") c->zero_centered = false;
        }
      }
      return done(std::move(c), ok);
    }
    if (type == "lag_filter" || type == "lead_lag_filter" || type == "washout_filter" ||
        type == "second_order_filter") {
      auto c = std::make_unique<Filter>();
      ok = common(*c, e, doc, 1, 1);
      int needed = 1;
      if (type == "lead_lag_filter") {
        c->kind = Filter::Kind::kLeadLag;
        needed = 4;
      } else if (type == "washout_filter") {
        c->kind = Filter::Kind::kWashout;
      } else if (type == "second_order_filter") {
        c->kind = Filter::Kind::kOrder2;
        needed = 6;
      }
      for (int i = 1; i <= 6; ++i) {
        const std::string name = "c" + std::to_string(i);
        if (const pugi::xml_node ce = e.child(name.c_str())) {
          c->c[i] = param(ce, doc);
        } else if (i <= needed) {
          report_.error(where, str_cat({"<", type, "> needs <", name, ">"}));
          ok = false;
        }
      }
      c->s_input = hidden(*c);
      c->s_init = hidden(*c);
      catalog_.set_initial(c->s_init, 1.0);
      c->s_in1 = hidden(*c);
      c->s_in2 = hidden(*c);
      c->s_out1 = hidden(*c);
      c->s_out2 = hidden(*c);
      return done(std::move(c), ok);
    }
    if (type == "pid" || type == "integrator") {
      auto c = std::make_unique<Pid>();
      ok = common(*c, e, doc, 1, 1);
      const bool integrator = type == "integrator";
      c->standard = std::string_view(e.attribute("type").value()) == "standard";
      if (const pugi::xml_node kp = e.child("kp"); kp && !integrator) c->kp = param(kp, doc);
      const pugi::xml_node ki = e.child(integrator ? "c1" : "ki");
      if (ki) {
        std::string t = ki.attribute("type").value();
        if (integrator && t.empty()) t = "trap";
        c->integ = t == "rect"   ? Pid::Integration::kRect
                   : t == "trap" ? Pid::Integration::kTrap
                   : t == "ab3"  ? Pid::Integration::kAb3
                                 : Pid::Integration::kAb2;
        c->ki = param(ki, doc);
      } else if (integrator) {
        report_.error(where, "INTEGRATOR component \"" + c->name + "\" does not provide <c1>");
        ok = false;
      }
      if (const pugi::xml_node kd = e.child("kd"); kd && !integrator) c->kd = param(kd, doc);
      if (const pugi::xml_node pv = e.child("pvdot")) {
        c->has_pvdot = true;
        c->pvdot = param_text(trimmed_text(pv), doc.where(pv));
      }
      if (const pugi::xml_node tr = e.child("trigger")) {
        c->has_trigger = true;
        c->trigger = param_text(trimmed_text(tr), doc.where(tr));
      }
      c->s_total = hidden(*c);
      c->s_prev = hidden(*c);
      c->s_prev2 = hidden(*c);
      return done(std::move(c), ok);
    }
    if (type == "deadband") {
      auto c = std::make_unique<DeadBand>();
      ok = common(*c, e, doc, 1, 1);
      if (const pugi::xml_node w = e.child("width")) c->width = param(w, doc);
      c->gain = child_number(e, "gain", 1.0, doc, report_);
      return done(std::move(c), ok);
    }
    if (type == "switch") {
      auto c = std::make_unique<Switch>();
      ok = common(*c, e, doc, 0, 0);
      for (pugi::xml_node t = e.first_child(); t; t = t.next_sibling()) {
        if (t.type() != pugi::node_element) continue;
        const std::string_view n = t.name();
        if (n == "output" || n == "description" || n == "clipto" || n == "input") continue;
        if (n != "default" && n != "test") {
          report_.error(doc.where(t), str_cat({"unexpected <", n, "> in <switch>"}));
          ok = false;
          continue;
        }
        Switch::Test test;
        test.is_default = n == "default";
        // FGSwitch takes the first <default> (evaluated before the tests) and ignores others.
        if (test.is_default && !c->tests.empty() && c->tests.front().is_default) {
          report_.warning(doc.where(t), "a second <default> in <switch> is ignored");
          continue;
        }
        if (!test.is_default) ok = condition_group(t, doc, test.condition) && ok;
        const pugi::xml_attribute v = t.attribute("value");
        if (!v) {
          report_.error(doc.where(t), "no value= supplied for the switch test");
          ok = false;
        } else {
          test.value = param_text(v.value(), doc.where(t));
        }
        if (test.is_default) {
          c->tests.insert(c->tests.begin(), std::move(test));
        } else {
          c->tests.push_back(std::move(test));
        }
      }
      return done(std::move(c), ok);
    }
    if (type == "kinematic") {
      auto c = std::make_unique<Kinematic>();
      ok = common(*c, e, doc, 1, 1);
      c->scale = !e.child("noscale");
      const pugi::xml_node trav = e.child("traverse");
      for (pugi::xml_node s = trav.child("setting"); s; s = s.next_sibling("setting")) {
        if (!s.child("position") || !s.child("time")) {
          report_.error(doc.where(s), "<setting> needs <position> and <time>");
          ok = false;
          continue;
        }
        const double pos = child_number(s, "position", 0.0, doc, report_);
        if (!c->detents.empty() && !(pos > c->detents.back())) {
          report_.error(doc.where(s), "kinematic positions must increase");
          ok = false;
        }
        c->detents.push_back(pos);
        c->times.push_back(child_number(s, "time", 0.0, doc, report_));
      }
      if (c->detents.size() <= 1) {
        report_.error(where, "kinematic component \"" + c->name +
                                 "\" must have more than 1 <setting> in <traverse>");
        ok = false;
      }
      return done(std::move(c), ok);
    }
    if (type == "actuator") {
      auto c = std::make_unique<Actuator>();
      ok = common(*c, e, doc, 1, 1);
      c->deadband_width = child_number(e, "deadband_width", 0.0, doc, report_);
      c->hysteresis_width = child_number(e, "hysteresis_width", 0.0, doc, report_);
      for (pugi::xml_node r = e.child("rate_limit"); r; r = r.next_sibling("rate_limit")) {
        const Param limit = param(r, doc);
        const std::string sense = std::string(r.attribute("sense").value()).substr(0, 4);
        if (sense == "incr") {
          c->has_incr = true;
          c->rate_incr = limit;
        } else if (sense == "decr") {
          c->has_decr = true;
          c->rate_decr = limit;
        } else if (sense.empty()) {
          c->has_incr = c->has_decr = true;
          c->rate_incr = c->rate_decr = limit;
        } else {
          report_.error(doc.where(r), "rate_limit sense must be \"incr\" or \"decr\"");
          ok = false;
        }
      }
      c->bias = child_number(e, "bias", 0.0, doc, report_);
      if (const pugi::xml_node l = e.child("lag")) {
        c->has_lag = true;
        c->lag = param(l, doc);
      }
      // JSBSim ties the malfunction switches under the component's own property.
      const std::string base =
          c->outputs.empty() ? std::string("fcs/actuator") : catalog_.name(c->output);
      c->fail_zero = catalog_.intern(base + "/malfunction/fail_zero");
      c->fail_hardover = catalog_.intern(base + "/malfunction/fail_hardover");
      c->fail_stuck = catalog_.intern(base + "/malfunction/fail_stuck");
      c->saturated = catalog_.intern(base + "/saturated");
      for (PropertyId id : {c->fail_zero, c->fail_hardover, c->fail_stuck, c->saturated}) {
        catalog_.note_written(id, where);  // malfunction switches default to off
      }
      c->s_prev_out = hidden(*c);
      c->s_prev_hyst = hidden(*c);
      c->s_prev_rate = hidden(*c);
      c->s_lag_in = hidden(*c);
      c->s_lag_out = hidden(*c);
      c->s_initialized = hidden(*c);
      return done(std::move(c), ok);
    }
    if (type == "fcs_function") {
      auto c = std::make_unique<FcsFunction>();
      ok = common(*c, e, doc, 0, 1);
      const pugi::xml_node f = e.child("function");
      if (!f) {
        report_.error(where, "fcs_function should contain a <function> element");
        ok = false;
      } else {
        const std::size_t errors = report_.error_count();
        c->function = Function::compile(f, doc, catalog_, report_);
        ok = ok && report_.error_count() == errors;
      }
      return done(std::move(c), ok);
    }
    report_.error(where, "unknown flight control component <" + type + ">");
    return nullptr;
  }

  // A <test> (or nested group): logic="AND|OR", one comparison per text line, nested groups.
  bool condition_group(pugi::xml_node t, const XmlDocument& doc, Condition& out) {
    out.group = true;
    bool ok = true;
    const std::string logic = t.attribute("logic").value();
    if (logic == "OR") {
      out.logic_and = false;
    } else if (!logic.empty() && logic != "AND") {
      report_.error(doc.where(t), "unrecognized logic \"" + logic + "\" (AND or OR)");
      ok = false;
    }
    for (pugi::xml_node c = t.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        ok = comparisons(c.value(), doc.where(t), out) && ok;
      } else if (c.type() == pugi::node_element) {
        if (std::string_view(c.name()) == "description") continue;
        if (std::string_view(c.name()) != std::string_view(t.name())) {
          // FGCondition: a nested group has the tag of its parent (<test> in a switch).
          report_.error(doc.where(c), str_cat({"unrecognized <", c.name(), "> in <", t.name(),
                                               "> (a nested group is a <", t.name(), ">)"}));
          ok = false;
          continue;
        }
        Condition sub;
        ok = condition_group(c, doc, sub) && ok;
        out.children.push_back(std::move(sub));
      }
    }
    if (ok && out.children.empty()) {
      report_.error(doc.where(t), "empty condition");
      ok = false;
    }
    return ok;
  }

  bool comparisons(std::string_view text, const std::string& where, Condition& group) {
    bool ok = true;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::vector<std::string> tok;
      std::string cur;
      for (const char ch : text.substr(pos, end - pos)) {
        if (std::isspace(static_cast<unsigned char>(ch)) != 0) {
          if (!cur.empty()) tok.push_back(std::move(cur));
          cur.clear();
        } else {
          cur.push_back(ch);
        }
      }
      if (!cur.empty()) tok.push_back(std::move(cur));
      pos = end + 1;
      if (tok.empty()) continue;
      if (tok.size() != 3) {
        report_.error(where,
                      "a condition is \"property operator value\", found \"" + join(tok) + "\"");
        ok = false;
        continue;
      }
      Condition c;
      const std::string& op = tok[1];
      if (op == "==" || op == "eq" || op == "EQ") {
        c.cmp = Condition::Cmp::kEq;
      } else if (op == "!=" || op == "ne" || op == "NE") {
        c.cmp = Condition::Cmp::kNe;
      } else if (op == ">" || op == "gt" || op == "GT") {
        c.cmp = Condition::Cmp::kGt;
      } else if (op == ">=" || op == "ge" || op == "GE") {
        c.cmp = Condition::Cmp::kGe;
      } else if (op == "<" || op == "lt" || op == "LT") {
        c.cmp = Condition::Cmp::kLt;
      } else if (op == "<=" || op == "le" || op == "LE") {
        c.cmp = Condition::Cmp::kLe;
      } else {
        report_.error(where, "unknown comparison operator \"" + op + "\"");
        ok = false;
        continue;
      }
      const PropertyRef left = parse_property_ref(tok[0], "", catalog_, where, report_);
      c.left = {true, left.id, left.sign};
      c.right = param_text(tok[2], where);
      group.children.push_back(std::move(c));
    }
    return ok;
  }

  static std::string join(const std::vector<std::string>& tok) {
    std::string s;
    for (const std::string& t : tok) s += (s.empty() ? "" : " ") + t;
    return s;
  }

  static std::unique_ptr<const FcsComponent> done(std::unique_ptr<BasicComponent> c, bool ok) {
    if (!ok) return nullptr;
    return c;
  }

  FlightControlSystem& fcs_;
  std::filesystem::path dir_;
  PropertyCatalog& catalog_;
  LoadReport& report_;
  std::list<XmlDocument> files_;  // system files stay open while their nodes are read
};

FlightControlSystem FlightControlSystem::load(const std::vector<pugi::xml_node>& elements,
                                              const XmlDocument& doc,
                                              const std::filesystem::path& aircraft_dir,
                                              PropertyCatalog& catalog, LoadReport& report) {
  FlightControlSystem fcs;
  fcs.dt_slot_ = catalog.add_hidden("fcs step");
  catalog.set_initial(fcs.dt_slot_, 1.0 / 120.0);  // JSBSim's default step until the first run
  FcsLoader loader(fcs, aircraft_dir, catalog, report);
  for (const pugi::xml_node el : elements) loader.load_element(el, doc);
  fcs.steps_.reserve(fcs.components_.size() + fcs.channels_.size());
  for (Channel& ch : fcs.channels_) {
    ch.first_step = fcs.steps_.size();
    for (std::size_t i = ch.first; i != ch.first + ch.count; ++i) {
      fcs.steps_.push_back(fcs::flatten(*fcs.components_[i]));
    }
    fcs.steps_.push_back(fcs::end_of_channel_step());
  }
  return fcs;
}

}  // namespace aerie::fdm
