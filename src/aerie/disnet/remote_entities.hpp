#pragma once
// The receiving side of DIS, without sockets or threads: datagrams in, decisions out. Each
// datagram is split into its PDUs (a datagram may carry several, each with its length field)
// and each PDU is decoded with the dis codec, then checked and filtered:
//   - other exercises, and PDU types other than Entity State and Remove Entity: counted, ignored;
//   - our own PDUs looping back (multicast loopback, a broadcast we hear): same site and
//     application and one of our entity ids; counted, ignored;
//   - bad input (truncated, lying length field, wrong version, non-finite numbers, a location
//     no aircraft has, absurd speeds, an unknown dead-reckoning algorithm, an oversized
//     datagram, a flood): counted per sender (address:port) with the last reason, dropped.
// Floods are cut per entity (one entity id sending more than max_pdus_per_entity_per_s) and,
// far above what a federation node sends, per sender: a node of 2,000 UAVs sends ~3,500
// Entity States a second, so a per-sender limit near that would drop a legitimate node
// (docs/federation.md). Own PDUs are recognised (by their entity id) before any rate is
// counted: they are ignored as own, never taken for a flood.
// What is left turns into arrivals (a remote entity gets a free slot), updates and departures
// (Remove Entity, or silence for the timeout), in the order they happened. Slots are the
// capacity the simulation reserved (remote_player.hpp), then one bound slot for each player
// another node of the federation owns (same site and application, its id); an arrival with no
// free slot is counted and ignored until one frees.
//
// Times are the receiver's simulation seconds. A datagram comes with its receipt time (taken
// on the I/O thread when it arrived, mapped to simulation time by the caller) and, for
// absolute timestamps, the UTC time of that receipt. The state of a PDU is valid
//   - relative timestamps (the default; the sender's clock is not ours): at its receipt;
//   - absolute timestamps (clocks synchronised, bit 0 of the timestamp set): at the time the
//     timestamp names, i.e. the receipt time less the PDU's age (receipt UTC minus the
//     timestamp, both taken past the hour). A PDU with a relative timestamp, or one whose age
//     is beyond the timeout (clocks not synchronised after all), falls back to its receipt
//     and is counted; one older than the state already held is counted and ignored.
// A state dated by its receipt is never older than the one held (datagrams are taken in the
// order they came): if the receipt maps to an earlier time (the frames fell further behind
// the wall clock), it takes the held state's time. So does a timestamped one whose timestamp
// is not older than the held state's (the receiver's own map from UTC to simulation time
// moved back): only an older timestamp is out of order.
// The extrapolation runs from that time. Dead-reckoning error: when an entity's next Entity
// State arrives, how far the extrapolation of the previous one to the new one's time was from
// it (the staleness cost); per slot and over all.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "aerie/dis/pdu.hpp"
#include "aerie/disnet/dead_reckoning.hpp"

namespace aerie::disnet {

struct ReceiveSettings {
  std::uint8_t exercise_id = 1;
  std::uint16_t site_id = 1;
  std::uint16_t application_id = 1;
  std::vector<std::uint16_t> own_entities;  // our entity ids (the loopback filter), sorted
  std::size_t capacity = 0;                 // remote slots any entity may fill
  // Slots capacity, capacity+1, ...: our site and application's entities with these ids
  // (players another node of the federation owns) and no other.
  std::vector<std::uint16_t> bound_entities;
  double timeout_s = 12.0;  // silence after which an entity leaves
  // An entity sending more than this is flooding: twice the most an aerie entity sends (one
  // Entity State per check at the default checkRate of 50 Hz).
  double max_pdus_per_entity_per_s = 100.0;
  // All a sender's PDUs: several times what 10,000 entities send at the default thresholds
  // (~17,500 a second), a bound on the decoding work a hostile sender can cause.
  double max_pdus_per_sender_per_s = 100000.0;
  std::size_t max_datagram_bytes = 8192;  // larger is no DIS a UDP network carries
  bool absolute_timestamps = false;       // see the file comment
};

// When a datagram arrived: simulation seconds, and UTC seconds since 1970 (absolute
// timestamps only; NaN when not known).
struct Receipt {
  double sim_s = 0.0;
  double utc_s = std::numeric_limits<double>::quiet_NaN();
};

// What a remote entity is, as its last Entity State said.
struct RemoteState {
  dis::EntityId entity_id{};
  std::uint8_t force_id = 0;
  dis::EntityType entity_type{};
  std::string marking;
  std::uint32_t appearance = 0;
  DrAlgorithm algorithm = DrAlgorithm::Fpw;
  Kinematics sent{};  // ECEF, at the time the state is valid (see the file comment)
};

struct RemoteEvent {
  enum class Kind : std::uint8_t { Arrive, Update, Leave };
  Kind kind = Kind::Update;
  std::size_t slot = 0;
  RemoteState state;  // Arrive, Update
};

struct SenderStats {
  std::uint64_t pdus = 0;     // accepted
  std::uint64_t dropped = 0;  // bad input or flood
  std::uint64_t flood = 0;    // of those, over the rate limit
  std::string last_error;
};

struct ReceiveCounters {
  std::uint64_t datagrams = 0;
  std::uint64_t entity_states = 0;  // accepted
  std::uint64_t removes = 0;        // accepted, for an entity we had
  std::uint64_t other_exercise = 0;
  std::uint64_t other_type = 0;
  std::uint64_t own = 0;
  std::uint64_t bad = 0;  // bad input and floods, all senders
  std::uint64_t no_slot = 0;
  std::uint64_t arrivals = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t departures = 0;  // by Remove Entity
  // Absolute timestamps: PDUs taken at their receipt instead (a relative timestamp, an age
  // beyond the timeout), and PDUs older than the state held (ignored).
  std::uint64_t receipt_fallbacks = 0;
  std::uint64_t out_of_order = 0;
};

// Mean, p99 and maximum of a series (dead-reckoning errors), p99 from the first `cap` values.
class SeriesStats {
 public:
  explicit SeriesStats(std::size_t cap) : cap_(cap) {}
  void add(double v);
  std::uint64_t count() const { return count_; }
  double mean() const { return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_); }
  double max() const { return max_; }
  double p99() const;

 private:
  std::size_t cap_;
  std::vector<double> values_;
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
};

// Dead-reckoning error figures (metres) and PDU ages, over the run.
struct StalenessFigures {
  std::size_t samples = 0;
  double mean_m = 0.0;
  double p99_m = 0.0;
  double max_m = 0.0;
  double mean_gap_s = 0.0;  // between successive Entity States of one entity
  double max_gap_s = 0.0;
  // Absolute timestamps: the PDUs' age at receipt (latency plus clock offset).
  std::size_t aged = 0;
  double mean_age_at_receipt_s = 0.0;
  double max_age_at_receipt_s = 0.0;
};

// One slot over the run (a slot may hold several entities, one after the other).
struct SlotFigures {
  std::uint64_t arrivals = 0;
  std::uint64_t entity_states = 0;
  dis::EntityId last_entity{};  // the entity it held last
  std::string last_marking;
  bool present = false;           // holds an entity now
  double last_pdu_age_s = 0.0;    // at `now_s` if present, else when it was emptied
  double mean_state_age_s = 0.0;  // the age of its state, averaged over the time it was held
  double held_s = 0.0;            // how long it held an entity
  std::uint64_t error_samples = 0;
  double error_mean_m = 0.0;
  double error_p99_m = 0.0;
  double error_max_m = 0.0;
  double gap_mean_s = 0.0;
  double gap_max_s = 0.0;
};

class RemoteEntities {
 public:
  static constexpr std::size_t kMaxTrackedSenders = 256;
  // Entity rate windows kept at most (beyond, new entities are limited per sender only).
  static constexpr std::size_t kMaxTrackedEntities = 1U << 18U;

  explicit RemoteEntities(ReceiveSettings settings);

  // One datagram from `from` received at `at`: its events are appended to `out`.
  void receive(std::span<const std::uint8_t> datagram, std::string_view from, Receipt at,
               std::vector<RemoteEvent>& out);
  void receive(std::span<const std::uint8_t> datagram, std::string_view from, double now_s,
               std::vector<RemoteEvent>& out) {
    receive(datagram, from, Receipt{now_s}, out);
  }
  // Entities silent for the timeout at `now_s` leave.
  void expire(double now_s, std::vector<RemoteEvent>& out);

  const ReceiveCounters& counters() const { return counters_; }
  // Senders by address:port (the first kMaxTrackedSenders; later ones count under "other").
  const std::map<std::string, SenderStats, std::less<>>& senders() const { return senders_; }
  StalenessFigures staleness() const;
  std::size_t present() const;
  // The entity in `slot` and the time its last PDU came, if the slot is in use.
  const RemoteState* in_slot(std::size_t slot) const;
  double last_receipt_s(std::size_t slot) const;
  std::size_t slots() const { return slots_.size(); }
  // What `slot` went through, ages taken at `now_s`; null if it never held an entity.
  std::optional<SlotFigures> slot_figures(std::size_t slot, double now_s) const;

 private:
  struct Slot {
    bool used = false;
    RemoteState state;
    double receipt_s = 0.0;
    std::uint32_t timestamp = 0;  // of its state's PDU
    bool timestamped = false;     // its state is dated by that (absolute) timestamp
    // Over the run.
    std::uint64_t arrivals = 0;
    std::uint64_t entity_states = 0;
    SeriesStats errors{kMaxSlotErrorSamples};
    double gap_sum_s = 0.0;
    double gap_max_s = 0.0;
    double age_integral_s2 = 0.0;  // of the state's age over the time held
    double held_s = 0.0;
    double left_age_s = 0.0;  // the state's age when the slot was last emptied
  };
  // p99 per slot from its first 512 errors: 4 KB a slot, 40 MB for 10,000 remote entities.
  static constexpr std::size_t kMaxSlotErrorSamples = 512;
  // The state's time for a PDU stamped `timestamp` received at `at`; `timestamped` says
  // whether it is the timestamp's (else the receipt's).
  double valid_time(std::uint32_t timestamp, Receipt at, bool& timestamped);
  struct Window {
    double start_s = -1.0;
    double count = 0.0;
    // Counts one more event at `now_s` in a one-second window: true when over `limit`.
    bool over(double now_s, double limit);
  };
  // One PDU (`pdu` starts at it and goes on to the datagram's end), `rate` its sender's
  // window. False when the PDU itself was unreadable (not just refused for its content).
  bool handle(std::span<const std::uint8_t> pdu, SenderStats& sender, Window& rate, Receipt at,
              std::vector<RemoteEvent>& out);
  // Whether the PDU is one of ours looping back, from the entity id it names (before it is
  // decoded and counted against any rate).
  bool own_pdu(std::span<const std::uint8_t> pdu, dis::EntityId& id) const;
  void refuse(SenderStats& sender, std::string why);
  void release(std::size_t slot, double now_s);
  bool own(const dis::EntityId& id) const;
  std::optional<std::size_t> find(const dis::EntityId& id) const;
  std::optional<std::size_t> bound_slot(const dis::EntityId& id) const;
  std::pair<SenderStats*, Window*> sender(std::string_view from);
  void forget_quiet_entities(double now_s);

  ReceiveSettings settings_;
  ReceiveCounters counters_;
  std::vector<Slot> slots_;
  std::unordered_map<std::uint64_t, std::size_t> slot_of_;  // entity id -> slot in use
  std::vector<std::size_t> free_;                           // free shared slots, lowest last
  std::map<std::string, SenderStats, std::less<>> senders_;
  std::map<std::string, Window, std::less<>> windows_;
  std::unordered_map<std::uint64_t, Window> entity_windows_;  // entity id -> its rate
  double entity_windows_pruned_s_ = 0.0;
  static constexpr std::size_t kMaxErrorSamples = 1U << 20U;  // p99 from the first million
  SeriesStats errors_m_{kMaxErrorSamples};
  double gap_sum_s_ = 0.0;
  double gap_max_s_ = 0.0;
  std::uint64_t aged_ = 0;
  double age_sum_s_ = 0.0;
  double age_max_s_ = 0.0;
};

// The kinematics of an Entity State PDU at time `time_s`, for the receiver: velocity in ECEF
// whatever the algorithm (body-axis forms carry it in body axes), acceleration as carried.
Kinematics received_kinematics(const dis::EntityStatePdu& pdu, DrAlgorithm algorithm,
                               double time_s);

// "site:application:entity".
std::string entity_text(const dis::EntityId& id);

// Why an Entity State's numbers are no aircraft's ("" if they are fine).
std::string implausible(const dis::EntityStatePdu& pdu);

}  // namespace aerie::disnet
