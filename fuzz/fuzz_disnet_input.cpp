// libFuzzer target for DisNetIO's input path (remote_entities.hpp): any datagram, from either
// of two senders, at any time, is taken or counted and dropped, never a crash; every event
// names a slot within the capacity, a slot is filled only by an Arrive and emptied only by a
// Leave, every bad PDU is counted against its sender, and a filled slot's state dead-reckons
// to finite numbers, dated within the timeout of its receipt. The first byte picks the timestamps:
// bit 0 relative (0) or absolute (1), and for absolute the UTC clock at the start, (byte >> 1)
// * 30 s from one second before an hour's turn (so ages cross the hour), unknown (NaN) at 127.
// Then a run of records: [control byte][length byte][2 x length bytes]; the control byte
// picks the sender (bit 0) and how far time moves on (the rest, 50 ms steps).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "aerie/core/snapshot.hpp"
#include "aerie/disnet/remote_entities.hpp"
#include "aerie/disnet/remote_player.hpp"

namespace {
using aerie::disnet::RemoteEvent;

bool finite(const aerie::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  aerie::disnet::ReceiveSettings settings;
  settings.own_entities = {1, 2};
  settings.capacity = 3;
  settings.timeout_s = 2.0;
  settings.max_pdus_per_sender_per_s = 50;
  settings.max_pdus_per_entity_per_s = 20;
  settings.absolute_timestamps = (mode & 1U) != 0;
  constexpr double kHourTurn = 472222.0 * 3600.0;  // some hour's turn in 2023 (UTC seconds)
  const double utc0 = (mode >> 1U) == 127 ? std::numeric_limits<double>::quiet_NaN()
                                          : kHourTurn - 1.0 + (mode >> 1U) * 30.0;
  aerie::disnet::RemoteEntities remote(settings);
  std::vector<bool> filled(settings.capacity, false);
  const aerie::geo::LocalFrame reference({0.68, -1.83, 0});
  std::vector<RemoteEvent> events;
  double now = 0.0;
  std::span<const std::uint8_t> rest(data + 1, size - 1);
  while (rest.size() >= 2) {
    const std::uint8_t control = rest[0];
    const std::size_t length = std::min<std::size_t>(rest[1] * 2U, rest.size() - 2);
    const auto datagram = rest.subspan(2, length);
    rest = rest.subspan(2 + length);
    now += (control >> 1U) * 0.05;
    events.clear();
    const std::uint64_t bad_before = remote.counters().bad;
    const aerie::disnet::Receipt at{now, utc0 + now};
    remote.receive(datagram, (control & 1U) != 0 ? "10.0.0.1:3000" : "10.0.0.2:3000", at, events);
    remote.expire(now, events);
    std::uint64_t dropped = 0;
    for (const auto& [from, s] : remote.senders()) dropped += s.dropped;
    if (dropped != remote.counters().bad || remote.counters().bad < bad_before) __builtin_trap();
    for (const RemoteEvent& e : events) {
      if (e.slot >= settings.capacity) __builtin_trap();
      switch (e.kind) {
        case RemoteEvent::Kind::Arrive:
          if (filled[e.slot]) __builtin_trap();
          filled[e.slot] = true;
          break;
        case RemoteEvent::Kind::Update:
          if (!filled[e.slot]) __builtin_trap();
          break;
        case RemoteEvent::Kind::Leave:
          if (!filled[e.slot]) __builtin_trap();
          filled[e.slot] = false;
          break;
      }
      if (e.kind != RemoteEvent::Kind::Leave) {
        // Absolute: its timestamp's time, within the timeout of its receipt; else the receipt.
        if (!(std::abs(e.state.sent.time_s - now) <= settings.timeout_s)) __builtin_trap();
        aerie::core::PlayerState s;
        aerie::disnet::write_state(e.state, now + 1.0, reference, s);
        if (!std::isfinite(s.lat_rad) || !std::isfinite(s.alt_m) || !finite(s.pos_ned_m) ||
            !finite(s.vel_ned_mps) || !std::isfinite(s.psi_rad)) {
          __builtin_trap();
        }
      }
    }
    std::size_t in_use = 0;
    for (const bool f : filled) in_use += f ? 1 : 0;
    if (in_use != remote.present()) __builtin_trap();
  }
  const aerie::disnet::StalenessFigures f = remote.staleness();
  if (!std::isfinite(f.mean_age_at_receipt_s) || !std::isfinite(f.max_age_at_receipt_s) ||
      (!settings.absolute_timestamps && f.aged != 0)) {
    __builtin_trap();
  }
  return 0;
}
