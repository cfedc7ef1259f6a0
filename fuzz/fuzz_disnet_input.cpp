// libFuzzer target for DisNetIO's input path (remote_entities.hpp): any datagram, from either
// of two senders, at any time, is taken or counted and dropped, never a crash; every event
// names a slot within the capacity, a slot is filled only by an Arrive and emptied only by a
// Leave, every bad PDU is counted against its sender, and a filled slot's state dead-reckons
// to finite numbers. The first byte picks the sender and how far time moves on.

#include <cmath>
#include <cstddef>
#include <cstdint>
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
  aerie::disnet::ReceiveSettings settings;
  settings.own_entities = {1, 2};
  settings.capacity = 3;
  settings.timeout_s = 2.0;
  settings.max_pdus_per_sender_per_s = 50;
  aerie::disnet::RemoteEntities remote(settings);
  std::vector<bool> filled(settings.capacity, false);
  const aerie::geo::LocalFrame reference({0.68, -1.83, 0});
  std::vector<RemoteEvent> events;
  double now = 0.0;
  // The input is a run of records: [control byte][length byte][that many bytes]...
  std::span<const std::uint8_t> rest(data, size);
  while (rest.size() >= 2) {
    const std::uint8_t control = rest[0];
    const std::size_t length = std::min<std::size_t>(rest[1] * 2U, rest.size() - 2);
    const auto datagram = rest.subspan(2, length);
    rest = rest.subspan(2 + length);
    now += (control >> 1U) * 0.05;
    events.clear();
    const std::uint64_t bad_before = remote.counters().bad;
    remote.receive(datagram, (control & 1U) != 0 ? "10.0.0.1:3000" : "10.0.0.2:3000", now, events);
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
  (void)remote.staleness();
  return 0;
}
