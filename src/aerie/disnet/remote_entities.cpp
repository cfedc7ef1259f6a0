#include "aerie/disnet/remote_entities.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <utility>

#include "aerie/dis/orientation.hpp"
#include "aerie/disnet/entity_state.hpp"

namespace aerie::disnet {

namespace {
std::uint64_t key(const dis::EntityId& id) {
  return (std::uint64_t{id.site} << 32U) | (std::uint64_t{id.application} << 16U) | id.entity;
}

constexpr std::string_view kOtherSenders = "other";
// An aircraft's envelope, generously: below the Dead Sea to the edge of space, and faster
// than any UAV by far. Anything outside is a broken or hostile sender.
constexpr double kMinAltitude_m = -1000.0;
constexpr double kMaxAltitude_m = 100000.0;
constexpr double kMaxSpeed_mps = 3000.0;
constexpr double kMaxAcceleration_mps2 = 1000.0;
constexpr double kMaxAngularRate_rad_s = 100.0;
constexpr double kMinGeocentric_m = 6.0e6;  // keeps the geodetic conversion well away from 0
constexpr double kMaxGeocentric_m = 7.0e6;

// Seconds from timestamp `a` to `b`, both past the hour, the shorter way round the hour.
double stamp_order(std::uint32_t a, std::uint32_t b) {
  double d = dis_timestamp_past_hour_s(b) - dis_timestamp_past_hour_s(a);
  if (d >= 1800.0) d -= 3600.0;
  if (d < -1800.0) d += 3600.0;
  return d;
}

// A rate for a message: 2000, not 2000.000000.
std::string rate_text(double per_s) {
  if (per_s == std::floor(per_s) && per_s < 1e15) return std::to_string(std::llround(per_s));
  std::ostringstream s;
  s << per_s;
  return s.str();
}

std::uint16_t length_field(std::span<const std::uint8_t> pdu) {
  return static_cast<std::uint16_t>((pdu[8] << 8U) | pdu[9]);
}
}  // namespace

Kinematics received_kinematics(const dis::EntityStatePdu& pdu, DrAlgorithm algorithm,
                               double time_s) {
  Kinematics k;
  k.time_s = time_s;
  k.location_m = pdu.location_ecef_m;
  k.acceleration_mps2 = pdu.dead_reckoning.linear_acceleration_mps2;
  k.angular_velocity_body_rad_s = pdu.dead_reckoning.angular_velocity_body_rad_s;
  const Mat3 ecef_to_body = dis::euler_321_matrix(
      pdu.orientation.phi_rad, pdu.orientation.theta_rad, pdu.orientation.psi_rad);
  k.body_to_ecef = ecef_to_body.transposed();
  k.velocity_mps = algorithm >= DrAlgorithm::Fpb ? k.body_to_ecef * pdu.linear_velocity_ecef_mps
                                                 : pdu.linear_velocity_ecef_mps;
  return k;
}

std::string entity_text(const dis::EntityId& id) {
  return std::to_string(id.site) + ":" + std::to_string(id.application) + ":" +
         std::to_string(id.entity);
}

std::string implausible(const dis::EntityStatePdu& pdu) {
  const double r = norm(pdu.location_ecef_m);
  if (!(r >= kMinGeocentric_m && r <= kMaxGeocentric_m)) {
    return "location " + std::to_string(r / 1000.0) + " km from the Earth's centre";
  }
  const double alt = dis::geodetic_from_location(pdu.location_ecef_m).alt_m;
  if (!(alt >= kMinAltitude_m && alt <= kMaxAltitude_m)) {
    return "altitude " + std::to_string(alt) + " m is no aircraft's";
  }
  if (!(norm(pdu.linear_velocity_ecef_mps) <= kMaxSpeed_mps)) return "speed beyond 3000 m/s";
  if (!(norm(pdu.dead_reckoning.linear_acceleration_mps2) <= kMaxAcceleration_mps2)) {
    return "acceleration beyond 1000 m/s^2";
  }
  if (!(norm(pdu.dead_reckoning.angular_velocity_body_rad_s) <= kMaxAngularRate_rad_s)) {
    return "angular velocity beyond 100 rad/s";
  }
  return {};
}

void SeriesStats::add(double v) {
  ++count_;
  sum_ += v;
  max_ = std::max(max_, v);
  if (values_.size() < cap_) values_.push_back(v);
}

double SeriesStats::p99() const {
  if (values_.empty()) return 0.0;
  std::vector<double> e = values_;
  const auto k =
      std::min(e.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(e.size())));
  std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(k), e.end());
  return e[k];
}

RemoteEntities::RemoteEntities(ReceiveSettings settings) : settings_(std::move(settings)) {
  std::sort(settings_.own_entities.begin(), settings_.own_entities.end());
  slots_.resize(settings_.capacity + settings_.bound_entities.size());
  for (std::size_t i = settings_.capacity; i > 0; --i) free_.push_back(i - 1);
}

void RemoteEntities::release(std::size_t slot, double now_s) {
  Slot& s = slots_[slot];
  const double age = std::max(0.0, now_s - s.state.sent.time_s);
  const double tail = std::max(0.0, now_s - s.receipt_s);
  s.age_integral_s2 += tail * (age + (age - tail)) / 2.0;  // the age grows from age-tail to age
  s.held_s += tail;
  s.left_age_s = age;
  slots_[slot].used = false;
  slot_of_.erase(key(slots_[slot].state.entity_id));
  if (slot < settings_.capacity) {
    // Keep the lowest free slot last, so arrivals fill slots in order (deterministic).
    free_.insert(std::upper_bound(free_.begin(), free_.end(), slot, std::greater<>()), slot);
  }
}

std::optional<std::size_t> RemoteEntities::bound_slot(const dis::EntityId& id) const {
  if (id.site != settings_.site_id || id.application != settings_.application_id) {
    return std::nullopt;
  }
  const auto& b = settings_.bound_entities;
  const auto it = std::find(b.begin(), b.end(), id.entity);
  if (it == b.end()) return std::nullopt;
  return settings_.capacity + static_cast<std::size_t>(it - b.begin());
}

std::pair<SenderStats*, RemoteEntities::Window*> RemoteEntities::sender(std::string_view from) {
  auto it = senders_.find(from);
  if (it == senders_.end()) {
    const std::string key =
        senders_.size() < kMaxTrackedSenders ? std::string(from) : std::string(kOtherSenders);
    it = senders_.try_emplace(key).first;
  }
  return {&it->second, &windows_[it->first]};
}

bool RemoteEntities::Window::over(double now_s, double limit) {
  if (now_s < start_s || now_s - start_s >= 1.0) {
    start_s = now_s;
    count = 0.0;
  }
  count += 1.0;
  return count > limit;
}

void RemoteEntities::forget_quiet_entities(double now_s) {
  // Once a second: a window that started more than a second ago would restart anyway.
  if (now_s >= entity_windows_pruned_s_ && now_s - entity_windows_pruned_s_ < 1.0) return;
  entity_windows_pruned_s_ = now_s;
  std::erase_if(entity_windows_, [now_s](const auto& e) {
    return now_s < e.second.start_s || now_s - e.second.start_s >= 1.0;
  });
}

void RemoteEntities::refuse(SenderStats& sender, std::string why) {
  ++sender.dropped;
  ++counters_.bad;
  sender.last_error = std::move(why);
}

void RemoteEntities::receive(std::span<const std::uint8_t> datagram, std::string_view from,
                             Receipt at, std::vector<RemoteEvent>& out) {
  ++counters_.datagrams;
  auto [s, rate] = sender(from);
  if (datagram.size() > settings_.max_datagram_bytes) {
    refuse(*s, "datagram of " + std::to_string(datagram.size()) + " bytes (at most " +
                   std::to_string(settings_.max_datagram_bytes) + ")");
    return;
  }
  while (!datagram.empty()) {
    if (datagram.size() < dis::kHeaderSize) {
      refuse(*s, "DIS header needs 12 bytes, got " + std::to_string(datagram.size()));
      return;
    }
    const std::size_t length = length_field(datagram);
    if (length < dis::kHeaderSize || length > datagram.size()) {
      refuse(*s, "length field says " + std::to_string(length) + " bytes, datagram has " +
                     std::to_string(datagram.size()));
      return;
    }
    // decode checks the length field itself; after a refused PDU the rest of the datagram
    // cannot be trusted.
    if (!handle(datagram, *s, *rate, at, out)) return;
    datagram = datagram.subspan(length);
  }
}

double RemoteEntities::valid_time(std::uint32_t timestamp, Receipt at, bool& timestamped) {
  timestamped = false;
  if (!settings_.absolute_timestamps) return at.sim_s;
  if ((timestamp & 1U) == 0 || !std::isfinite(at.utc_s)) {
    ++counters_.receipt_fallbacks;
    return at.sim_s;
  }
  // Both past the hour; an age of more than half an hour either way is the other hour's.
  double age = std::fmod(at.utc_s, 3600.0) - dis_timestamp_past_hour_s(timestamp);
  if (age >= 1800.0) age -= 3600.0;
  if (age < -1800.0) age += 3600.0;
  if (std::abs(age) > settings_.timeout_s) {
    ++counters_.receipt_fallbacks;  // clocks not synchronised after all
    return at.sim_s;
  }
  timestamped = true;
  ++aged_;
  age_sum_s_ += age;
  age_max_s_ = std::max(age_max_s_, age);
  return at.sim_s - age;
}

bool RemoteEntities::own_pdu(std::span<const std::uint8_t> pdu, dis::EntityId& id) const {
  // Entity State: the entity id follows the header; Remove Entity: the originating id, then
  // the receiving id, the entity removed.
  const std::size_t at = static_cast<dis::PduType>(pdu[2]) == dis::PduType::kEntityState
                             ? dis::kHeaderSize
                             : dis::kHeaderSize + 6;
  // Within this PDU (the datagram may go on); if it is too short the decoder says so.
  if (std::min<std::size_t>(pdu.size(), length_field(pdu)) < at + 6) return false;
  const auto u16 = [&](std::size_t i) {
    return static_cast<std::uint16_t>((pdu[at + i] << 8U) | pdu[at + i + 1]);
  };
  id = {u16(0), u16(2), u16(4)};
  return own(id);
}

bool RemoteEntities::handle(std::span<const std::uint8_t> bytes, SenderStats& s, Window& rate,
                            Receipt at, std::vector<RemoteEvent>& out) {
  const double now_s = at.sim_s;
  const std::uint8_t version = bytes[0];
  if (version != dis::kProtocolVersion6 && version != dis::kProtocolVersion7) {
    refuse(s, "DIS protocol version " + std::to_string(version) + " (understood: 6, 7)");
    return false;
  }
  if (bytes[1] != settings_.exercise_id) {
    ++counters_.other_exercise;
    return true;
  }
  const auto type = static_cast<dis::PduType>(bytes[2]);
  if (type != dis::PduType::kEntityState && type != dis::PduType::kRemoveEntity) {
    ++counters_.other_type;
    return true;
  }
  dis::EntityId id{};
  if (own_pdu(bytes, id)) {
    ++counters_.own;
    return true;
  }
  if (rate.over(now_s, settings_.max_pdus_per_sender_per_s)) {
    ++s.flood;
    refuse(s, "more than " + rate_text(settings_.max_pdus_per_sender_per_s) +
                  " PDUs a second from this sender");
    return true;
  }
  const auto entity_rate = entity_windows_.find(key(id));
  Window* entity_window = entity_rate != entity_windows_.end() ? &entity_rate->second : nullptr;
  if (entity_window == nullptr && entity_windows_.size() < kMaxTrackedEntities) {
    entity_window = &entity_windows_[key(id)];
  }
  if (entity_window != nullptr && entity_window->over(now_s, settings_.max_pdus_per_entity_per_s)) {
    ++s.flood;
    refuse(s, "entity " + entity_text(id) + ": more than " +
                  rate_text(settings_.max_pdus_per_entity_per_s) + " PDUs a second");
    return true;
  }
  const dis::DecodeResult r = dis::decode(bytes);
  if (!r) {
    refuse(s, r.error);
    return false;
  }
  if (const auto* rm = std::get_if<dis::RemoveEntityPdu>(&*r.pdu)) {
    // A Remove Entity names the entity it removes as its receiver; the sender is its
    // simulation (site, application, 0).
    ++s.pdus;
    const auto slot = find(rm->receiving_id);
    if (!slot) return true;
    release(*slot, now_s);
    ++counters_.removes;
    ++counters_.departures;
    out.push_back({RemoteEvent::Kind::Leave, *slot, {}});
    return true;
  }
  const auto& es = std::get<dis::EntityStatePdu>(*r.pdu);
  const auto algorithm = dr_algorithm_from_wire(es.dead_reckoning.algorithm);
  if (!algorithm) {
    refuse(s, "dead-reckoning algorithm " + std::to_string(es.dead_reckoning.algorithm) +
                  " (understood: 1 to 9)");
    return true;
  }
  if (std::string why = implausible(es); !why.empty()) {
    refuse(s, "Entity State of " + entity_text(es.entity_id) + ": " + why);
    return true;
  }
  bool timestamped = false;
  bool undated = false;  // its true time is unknown: no dead-reckoning error, no gap from it
  double valid_s = valid_time(es.header.timestamp, at, timestamped);
  auto slot = find(es.entity_id);
  if (slot && valid_s < slots_[*slot].state.sent.time_s) {
    const Slot& held = slots_[*slot];
    if (timestamped &&
        (!held.timestamped || stamp_order(held.timestamp, es.header.timestamp) < 0)) {
      ++counters_.out_of_order;  // an older state than the one held: a reordered datagram
      return true;
    }
    // It came after the state held, and is not stamped older: the simulation time it maps to
    // went back because the frames fell further behind the wall clock (WallClockMap follows
    // the lag). It is the newer state: keep the states in the order they came.
    valid_s = slots_[*slot].state.sent.time_s;
    undated = true;
  }
  ++s.pdus;
  ++counters_.entity_states;
  RemoteState state;
  state.entity_id = es.entity_id;
  state.force_id = es.force_id;
  state.entity_type = es.entity_type;
  state.marking = std::string(dis::marking_text(es.marking));
  state.appearance = es.appearance;
  state.algorithm = *algorithm;
  state.sent = received_kinematics(es, *algorithm, valid_s);

  RemoteEvent::Kind kind = RemoteEvent::Kind::Update;
  if (slot) {
    Slot& old = slots_[*slot];
    if (!undated) {
      const Kinematics guess = extrapolate(old.state.sent, old.state.algorithm, valid_s);
      const double error = norm(guess.location_m - state.sent.location_m);
      errors_m_.add(error);
      old.errors.add(error);
      const double gap = valid_s - old.state.sent.time_s;
      gap_sum_s_ += gap;
      gap_max_s_ = std::max(gap_max_s_, gap);
      old.gap_sum_s += gap;
      old.gap_max_s = std::max(old.gap_max_s, gap);
    }
    // The state's age over the time since the last receipt: from its age then to its age now.
    const double held = std::max(0.0, now_s - old.receipt_s);
    const double age_now = std::max(0.0, now_s - old.state.sent.time_s);
    old.age_integral_s2 += held * (age_now + std::max(0.0, age_now - held)) / 2.0;
    old.held_s += held;
  } else if (const auto bound = bound_slot(es.entity_id)) {
    slot = bound;
    kind = RemoteEvent::Kind::Arrive;
    ++counters_.arrivals;
  } else {
    if (free_.empty()) {
      ++counters_.no_slot;
      return true;
    }
    slot = free_.back();
    free_.pop_back();
    kind = RemoteEvent::Kind::Arrive;
    ++counters_.arrivals;
  }
  if (kind == RemoteEvent::Kind::Arrive) slot_of_[key(es.entity_id)] = *slot;
  Slot& target = slots_[*slot];
  target.used = true;
  target.state = state;
  target.receipt_s = now_s;
  target.timestamp = es.header.timestamp;
  target.timestamped = timestamped;
  ++target.entity_states;
  if (kind == RemoteEvent::Kind::Arrive) ++target.arrivals;
  out.push_back({kind, *slot, std::move(state)});
  return true;
}

void RemoteEntities::expire(double now_s, std::vector<RemoteEvent>& out) {
  forget_quiet_entities(now_s);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    if (!s.used || now_s - s.receipt_s < settings_.timeout_s) continue;
    release(i, now_s);
    ++counters_.timeouts;
    out.push_back({RemoteEvent::Kind::Leave, i, {}});
  }
}

bool RemoteEntities::own(const dis::EntityId& id) const {
  return id.site == settings_.site_id && id.application == settings_.application_id &&
         std::binary_search(settings_.own_entities.begin(), settings_.own_entities.end(),
                            id.entity);
}

std::optional<std::size_t> RemoteEntities::find(const dis::EntityId& id) const {
  const auto it = slot_of_.find(key(id));
  if (it == slot_of_.end()) return std::nullopt;
  return it->second;
}

StalenessFigures RemoteEntities::staleness() const {
  StalenessFigures f;
  f.aged = aged_;
  if (aged_ > 0) {
    f.mean_age_at_receipt_s = age_sum_s_ / static_cast<double>(aged_);
    f.max_age_at_receipt_s = age_max_s_;
  }
  f.samples = errors_m_.count();
  if (f.samples == 0) return f;
  f.mean_m = errors_m_.mean();
  f.p99_m = errors_m_.p99();
  f.max_m = errors_m_.max();
  f.mean_gap_s = gap_sum_s_ / static_cast<double>(f.samples);
  f.max_gap_s = gap_max_s_;
  return f;
}

std::optional<SlotFigures> RemoteEntities::slot_figures(std::size_t slot, double now_s) const {
  if (slot >= slots_.size() || slots_[slot].arrivals == 0) return std::nullopt;
  const Slot& s = slots_[slot];
  SlotFigures f;
  f.arrivals = s.arrivals;
  f.entity_states = s.entity_states;
  f.last_entity = s.state.entity_id;
  f.last_marking = s.state.marking;
  f.present = s.used;
  double integral = s.age_integral_s2;
  f.held_s = s.held_s;
  if (s.used) {
    // The time since the last receipt counts too.
    const double age = std::max(0.0, now_s - s.state.sent.time_s);
    const double tail = std::max(0.0, now_s - s.receipt_s);
    integral += tail * (age + std::max(0.0, age - tail)) / 2.0;
    f.held_s += tail;
    f.last_pdu_age_s = age;
  } else {
    f.last_pdu_age_s = s.left_age_s;
  }
  f.mean_state_age_s = f.held_s > 0.0 ? integral / f.held_s : 0.0;
  f.error_samples = s.errors.count();
  f.error_mean_m = s.errors.mean();
  f.error_p99_m = s.errors.p99();
  f.error_max_m = s.errors.max();
  if (f.error_samples > 0) {
    f.gap_mean_s = s.gap_sum_s / static_cast<double>(f.error_samples);
    f.gap_max_s = s.gap_max_s;
  }
  return f;
}

std::size_t RemoteEntities::present() const {
  return slot_of_.size();
}

const RemoteState* RemoteEntities::in_slot(std::size_t slot) const {
  return slot < slots_.size() && slots_[slot].used ? &slots_[slot].state : nullptr;
}

double RemoteEntities::last_receipt_s(std::size_t slot) const {
  return slot < slots_.size() ? slots_[slot].receipt_s : 0.0;
}

}  // namespace aerie::disnet
