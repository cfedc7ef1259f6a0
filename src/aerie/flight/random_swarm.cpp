#include "aerie/flight/random_swarm.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "aerie/base/random.hpp"
#include "aerie/base/units.hpp"
#include "aerie/core/errors.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/slot.hpp"
#include "aerie/edl/source.hpp"

namespace aerie::flight {

namespace {

const core::Registration<RandomSwarm, core::Player> kRandomSwarmType{
    "RandomSwarm",
    "Stands for `count` copies of a UAV template, placed at random (seeded) within `radius` of a "
    "point, between two altitudes, no two closer than minSeparation, headings over "
    "headingSpread around heading; ids from `id` up."};

constexpr std::uint64_t kStreamSalt = 0x5357'41524dULL;  // "SWARM"
constexpr int kMaxTriesPerUav = 10000;

edl::NodePtr copy_node(const edl::Node& n) {
  auto c = std::make_unique<edl::Node>();
  c->kind = n.kind;
  c->location = n.location;
  c->text = n.text;
  c->number = n.number;
  c->is_integer = n.is_integer;
  for (const auto& a : n.args) c->args.push_back(copy_node(*a));
  for (const auto& s : n.slots) {
    c->slots.push_back({s.name, s.name_location, s.value ? copy_node(*s.value) : nullptr});
  }
  for (const auto& i : n.items) {
    c->items.push_back({i.label, i.label_location, i.value ? copy_node(*i.value) : nullptr});
  }
  return c;
}

// The form's `count:` as written (an integer literal after macro expansion), or -1.
std::int64_t count_in(const edl::Node& form) {
  for (const auto& s : form.slots) {
    if (s.name == "count" && s.value && s.value->kind == edl::NodeKind::Number &&
        s.value->is_integer && s.value->number >= 0) {
      return static_cast<std::int64_t>(s.value->number);
    }
  }
  return -1;
}

void set_slot(core::Component& c, std::string_view name, core::SlotValue v) {
  const core::SlotSpec* spec = core::Factory::instance().find_slot(*c.type(), name);
  if (spec == nullptr)
    throw std::logic_error("RandomSwarm: member has no slot " + std::string(name));
  spec->set(c, std::move(v));
  c.note_slot_given(std::string(name));
}
}  // namespace

void RandomSwarm::declare_slots(core::SlotTable<RandomSwarm>& t) {
  t.integer("count", &RandomSwarm::count_, "How many UAVs").range(0, 1000000);
  t.distance("radius", &RandomSwarm::radius_m_, "Horizontal radius of the placement disc")
      .range(0, 1e6);
  t.distance("centerNorth", &RandomSwarm::center_north_m_,
             "North offset of the disc's centre from the reference point")
      .range(-1e7, 1e7);
  t.distance("centerEast", &RandomSwarm::center_east_m_, "East offset of the disc's centre")
      .range(-1e7, 1e7);
  t.distance("minAltitude", &RandomSwarm::min_alt_m_, "Lowest initial altitude (MSL)")
      .range(-1e3, 1e5);
  t.distance("maxAltitude", &RandomSwarm::max_alt_m_, "Highest initial altitude (MSL)")
      .range(-1e3, 1e5);
  t.distance("minSeparation", &RandomSwarm::min_separation_m_,
             "No two UAVs start closer than this (3-D)")
      .range(0, 1e5);
  t.angle("heading", &RandomSwarm::heading_rad_,
          "Centre of the initial headings, clockwise from north; bare: degrees")
      .range(-2 * units::kPi, 2 * units::kPi)
      .bare("Degrees", units::kDegToRad);
  t.angle("headingSpread", &RandomSwarm::heading_spread_rad_,
          "Initial headings are uniform over this angle centred on `heading` (360 degrees: "
          "any heading; 0: all on `heading`, aligned); bare: degrees")
      .range(0, 2 * units::kPi)
      .bare("Degrees", units::kDegToRad);
  t.integer("stream", &RandomSwarm::stream_, "Random stream of the placement (with --seed)")
      .range(0, 1000000);
  t.component("template", &RandomSwarm::template_,
              "The UAV every member is built from (its id is replaced: id, id+1, ...)");
}

bool RandomSwarm::build_slot(const edl::Node& form, const edl::Slot& slot, core::Builder& builder) {
  if (slot.name != "template") return false;
  template_given_ = true;
  const std::int64_t n = count_in(form);
  if (n < 0) return true;  // the `count` slot reports its own problem
  const core::TypeInfo* player = builder.factory().find("Player");
  // The first copy reports the template's problems; the others would only repeat them.
  edl::Diagnostics quiet;
  core::Builder quiet_builder(builder.factory(), builder.sources(), quiet);
  for (std::int64_t k = 0; k < n; ++k) {
    edl::NodePtr copy = copy_node(*slot.value);
    bool had_id = false;
    for (auto& s : copy->slots) {
      if (s.name == "id") {
        had_id = true;
        s.value->number = static_cast<double>(id() + k);
        s.value->is_integer = true;
      }
    }
    if (!had_id) {
      auto num = std::make_unique<edl::Node>();
      num->kind = edl::NodeKind::Number;
      num->location = copy->location;
      num->number = static_cast<double>(static_cast<std::int64_t>(id()) + k);
      num->is_integer = true;
      copy->slots.push_back({"id", copy->location, std::move(num)});
    }
    std::unique_ptr<core::Component> c =
        k == 0 ? builder.build(*copy, player) : quiet_builder.build(*copy, player);
    if (!c) return true;
    if (k == 0 && builder.diagnostics().has_errors()) return true;
    members_.push_back(static_cast<core::Player*>(
        adopt(std::move(c), "template", "uav" + std::to_string(id() + k))));
  }
  return true;
}

void RandomSwarm::validate(edl::Diagnostics& diags) const {
  core::Player::validate(diags);
  if (!template_given_) diags.error(location(), "RandomSwarm: give a template: ( UAV ... )");
  if (min_alt_m_ > max_alt_m_) {
    diags.error(location(), "RandomSwarm: minAltitude is above maxAltitude");
  }
  if (static_cast<double>(id()) + static_cast<double>(count_) - 1.0 > 65535.0) {
    diags.error(location(), "RandomSwarm: ids " + std::to_string(id()) + ".." +
                                std::to_string(id() + count_ - 1) + " pass 65535");
  }
}

double RandomSwarm::initial_heading(double u) const {
  constexpr double kTurn = 2.0 * units::kPi;
  // A full circle has no centre; 2 pi u is also the heading the thesis's placement drew.
  if (heading_spread_rad_ >= kTurn) return kTurn * u;
  const double h = std::fmod(heading_rad_ + heading_spread_rad_ * (u - 0.5), kTurn);
  return h < 0.0 ? h + kTurn : h;
}

std::vector<core::Player*> RandomSwarm::expand(core::Simulation& /*sim*/, std::uint64_t seed) {
  Random rng(seed, kStreamSalt + static_cast<std::uint64_t>(stream_));
  // Rejection sampling on a grid of cells of minSeparation: each candidate checks only the
  // 27 cells around it, so 10,000 UAVs place in milliseconds.
  const double cell = std::max(min_separation_m_, 1.0);
  std::map<std::tuple<long long, long long, long long>, std::vector<Vec3>> grid;
  auto key = [&](const Vec3& p) {
    return std::make_tuple(std::llround(std::floor(p.x / cell)),
                           std::llround(std::floor(p.y / cell)),
                           std::llround(std::floor(p.z / cell)));
  };
  const double sep2 = min_separation_m_ * min_separation_m_;
  std::size_t placed_count = 0;
  for (core::Player* m : members_) {
    Vec3 p;
    bool placed = false;
    for (int attempt = 0; attempt < kMaxTriesPerUav && !placed; ++attempt) {
      const double r = radius_m_ * std::sqrt(rng.uniform());
      const double a = rng.uniform(0.0, 2.0 * units::kPi);
      p = {center_north_m_ + r * std::cos(a), center_east_m_ + r * std::sin(a),
           rng.uniform(min_alt_m_, max_alt_m_)};
      placed = true;
      const auto [kx, ky, kz] = key(p);
      for (long long dx = -1; dx <= 1 && placed; ++dx) {
        for (long long dy = -1; dy <= 1 && placed; ++dy) {
          for (long long dz = -1; dz <= 1 && placed; ++dz) {
            const auto it = grid.find({kx + dx, ky + dy, kz + dz});
            if (it == grid.end()) continue;
            for (const Vec3& q : it->second) {
              if (norm_squared(q - p) < sep2) {
                placed = false;
                break;
              }
            }
          }
        }
      }
    }
    if (!placed) {
      // Say how far placement got and in what volume, so the user knows how much to widen it.
      throw core::ScenarioError(
          *this, "cannot place " + std::to_string(count_) + " UAVs " +
                     core::format_si(min_separation_m_, "m") + " apart within a radius of " +
                     core::format_si(radius_m_, "m") + " between altitudes " +
                     core::format_si(min_alt_m_, "m") + " and " + core::format_si(max_alt_m_, "m") +
                     ": gave up after placing " + std::to_string(placed_count) +
                     " (widen radius or the altitude band, or lower minSeparation)");
    }
    grid[key(p)].push_back(p);
    ++placed_count;
    set_slot(*m, "initXPos", p.x);
    set_slot(*m, "initYPos", p.y);
    set_slot(*m, "initAlt", p.z);
    set_slot(*m, "initHeading", initial_heading(rng.uniform()));
  }
  return members_;
}

}  // namespace aerie::flight
