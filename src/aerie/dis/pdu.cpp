#include "aerie/dis/pdu.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace aerie::dis {
namespace {

// Big-endian writer over a buffer the caller has checked is large enough.
class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}
  void u8(std::uint8_t v) { out_[pos_++] = v; }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v >> 8U));
    u8(static_cast<std::uint8_t>(v));
  }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v >> 16U));
    u16(static_cast<std::uint16_t>(v));
  }
  void u64(std::uint64_t v) {
    u32(static_cast<std::uint32_t>(v >> 32U));
    u32(static_cast<std::uint32_t>(v));
  }
  void f32(double v) { u32(std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  std::size_t pos() const { return pos_; }

 private:
  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
};

// Big-endian reader; past the end it yields zeros and remembers, so a caller that checked the
// size up front cannot read out of bounds even if that check were wrong.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() {
    if (pos_ >= in_.size()) {
      overrun_ = true;
      return 0;
    }
    return in_[pos_++];
  }
  std::uint16_t u16() {
    const auto hi = static_cast<std::uint16_t>(u8());
    return static_cast<std::uint16_t>((hi << 8U) | u8());
  }
  std::uint32_t u32() {
    const std::uint32_t hi = u16();
    return (hi << 16U) | u16();
  }
  std::uint64_t u64() {
    const std::uint64_t hi = u32();
    return (hi << 32U) | u32();
  }
  double f32() { return static_cast<double>(std::bit_cast<float>(u32())); }
  double f64() { return std::bit_cast<double>(u64()); }
  void skip(std::size_t n) {
    if (n > in_.size() - pos_) {
      overrun_ = true;
      pos_ = in_.size();
      return;
    }
    pos_ += n;
  }
  bool overrun() const { return overrun_; }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool overrun_ = false;
};

bool fits_float(double v) {
  return std::isfinite(v) && std::isfinite(static_cast<float>(v));
}
bool fits_float(const Vec3& v) {
  return fits_float(v.x) && fits_float(v.y) && fits_float(v.z);
}
bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void write_header(Writer& w, const PduHeader& h, PduType type, ProtocolFamily family,
                  std::size_t length) {
  w.u8(h.protocol_version);
  w.u8(h.exercise_id);
  w.u8(static_cast<std::uint8_t>(type));
  w.u8(static_cast<std::uint8_t>(family));
  w.u32(h.timestamp);
  w.u16(static_cast<std::uint16_t>(length));
  // v7 puts the PDU status byte where v6 has two bytes of padding.
  w.u8(h.protocol_version == kProtocolVersion7 ? h.pdu_status : 0);
  w.u8(0);
}

PduHeader read_header(Reader& r) {
  PduHeader h;
  h.protocol_version = r.u8();
  h.exercise_id = r.u8();
  h.pdu_type = r.u8();
  h.protocol_family = r.u8();
  h.timestamp = r.u32();
  h.length_bytes = r.u16();
  const std::uint8_t status = r.u8();
  r.u8();
  h.pdu_status = h.protocol_version == kProtocolVersion7 ? status : 0;
  return h;
}

bool version_ok(std::uint8_t v) {
  return v == kProtocolVersion6 || v == kProtocolVersion7;
}

void write_id(Writer& w, const EntityId& id) {
  w.u16(id.site);
  w.u16(id.application);
  w.u16(id.entity);
}
EntityId read_id(Reader& r) {
  EntityId id;
  id.site = r.u16();
  id.application = r.u16();
  id.entity = r.u16();
  return id;
}
void write_type(Writer& w, const EntityType& t) {
  w.u8(t.kind);
  w.u8(t.domain);
  w.u16(t.country);
  w.u8(t.category);
  w.u8(t.subcategory);
  w.u8(t.specific);
  w.u8(t.extra);
}
EntityType read_type(Reader& r) {
  EntityType t;
  t.kind = r.u8();
  t.domain = r.u8();
  t.country = r.u16();
  t.category = r.u8();
  t.subcategory = r.u8();
  t.specific = r.u8();
  t.extra = r.u8();
  return t;
}
void write_f32s(Writer& w, const Vec3& v) {
  w.f32(v.x);
  w.f32(v.y);
  w.f32(v.z);
}
Vec3 read_f32s(Reader& r) {
  Vec3 v;
  v.x = r.f32();
  v.y = r.f32();
  v.z = r.f32();
  return v;
}

DecodeResult fail(std::string message) {
  DecodeResult r;
  r.error = std::move(message);
  return r;
}

std::string needs(const char* what, std::size_t need, std::size_t got) {
  return std::string(what) + " needs " + std::to_string(need) + " bytes, got " +
         std::to_string(got);
}

// Checks the size the PDU needs against the data and the header's length field.
std::string check_length(const char* what, std::size_t need, const PduHeader& h, std::size_t got) {
  if (got < need) return needs(what, need, got);
  if (h.length_bytes > got) {
    return std::string(what) + ": length field says " + std::to_string(h.length_bytes) +
           " bytes, data has " + std::to_string(got);
  }
  if (h.length_bytes != need) {
    return std::string(what) + ": length field says " + std::to_string(h.length_bytes) +
           " bytes, the PDU is " + std::to_string(need);
  }
  return {};
}

std::string check_family(const char* what, const PduHeader& h, ProtocolFamily want) {
  if (h.protocol_family == static_cast<std::uint8_t>(want)) return {};
  return std::string(what) + " (PDU type " + std::to_string(h.pdu_type) +
         ") belongs to protocol family " + std::to_string(static_cast<int>(want)) + ", got " +
         std::to_string(h.protocol_family);
}

DecodeResult decode_entity_state(std::span<const std::uint8_t> data, const PduHeader& h) {
  constexpr const char* kWhat = "Entity State PDU";
  if (std::string e = check_family(kWhat, h, ProtocolFamily::kEntityInformation); !e.empty()) {
    return fail(std::move(e));
  }
  if (data.size() < kEntityStateSize) return fail(needs(kWhat, kEntityStateSize, data.size()));
  // The articulation parameter count sits at offset 19, so the full size is known from here.
  const std::size_t count = data[19];
  const std::size_t need = kEntityStateSize + kArticulationParameterSize * count;
  if (std::string e = check_length(kWhat, need, h, data.size()); !e.empty()) {
    return fail(std::move(e));
  }
  Reader r(data.first(need));
  EntityStatePdu p;
  p.header = read_header(r);
  p.entity_id = read_id(r);
  p.force_id = r.u8();
  p.articulation_parameter_count = r.u8();
  p.entity_type = read_type(r);
  p.alternative_entity_type = read_type(r);
  p.linear_velocity_ecef_mps = read_f32s(r);
  p.location_ecef_m.x = r.f64();
  p.location_ecef_m.y = r.f64();
  p.location_ecef_m.z = r.f64();
  p.orientation.psi_rad = r.f32();
  p.orientation.theta_rad = r.f32();
  p.orientation.phi_rad = r.f32();
  p.appearance = r.u32();
  p.dead_reckoning.algorithm = r.u8();
  for (std::uint8_t& b : p.dead_reckoning.other_parameters) b = r.u8();
  p.dead_reckoning.linear_acceleration_mps2 = read_f32s(r);
  p.dead_reckoning.angular_velocity_body_rad_s = read_f32s(r);
  p.marking.character_set = r.u8();
  for (char& c : p.marking.characters) c = static_cast<char>(r.u8());
  p.capabilities = r.u32();
  r.skip(kArticulationParameterSize * count);
  if (r.overrun()) return fail(std::string(kWhat) + ": internal size error");  // unreachable

  if (!finite(p.location_ecef_m)) return fail(std::string(kWhat) + ": location is not finite");
  if (!finite(p.linear_velocity_ecef_mps)) {
    return fail(std::string(kWhat) + ": linear velocity is not finite");
  }
  const EulerAngles& o = p.orientation;
  if (!finite(Vec3{o.psi_rad, o.theta_rad, o.phi_rad})) {
    return fail(std::string(kWhat) + ": orientation is not finite");
  }
  if (!finite(p.dead_reckoning.linear_acceleration_mps2) ||
      !finite(p.dead_reckoning.angular_velocity_body_rad_s)) {
    return fail(std::string(kWhat) + ": dead reckoning parameters are not finite");
  }
  DecodeResult out;
  out.pdu = p;
  return out;
}

DecodeResult decode_remove_entity(std::span<const std::uint8_t> data, const PduHeader& h) {
  constexpr const char* kWhat = "Remove Entity PDU";
  if (std::string e = check_family(kWhat, h, ProtocolFamily::kSimulationManagement); !e.empty()) {
    return fail(std::move(e));
  }
  if (std::string e = check_length(kWhat, kRemoveEntitySize, h, data.size()); !e.empty()) {
    return fail(std::move(e));
  }
  Reader r(data.first(kRemoveEntitySize));
  RemoveEntityPdu p;
  p.header = read_header(r);
  p.originating_id = read_id(r);
  p.receiving_id = read_id(r);
  p.request_id = r.u32();
  if (r.overrun()) return fail(std::string(kWhat) + ": internal size error");  // unreachable
  DecodeResult out;
  out.pdu = p;
  return out;
}

}  // namespace

Marking make_marking(std::string_view text) {
  Marking m;
  const std::size_t n = text.size() < kMarkingLength ? text.size() : kMarkingLength;
  for (std::size_t i = 0; i < n; ++i) m.characters[i] = text[i];
  return m;
}

std::string_view marking_text(const Marking& m) {
  std::size_t n = 0;
  while (n < kMarkingLength && m.characters[n] != '\0') ++n;
  return {m.characters.data(), n};
}

std::size_t encode(const EntityStatePdu& p, std::span<std::uint8_t> out) {
  if (out.size() < kEntityStateSize) return 0;
  const EulerAngles& o = p.orientation;
  if (!finite(p.location_ecef_m) || !fits_float(p.linear_velocity_ecef_mps) ||
      !fits_float(Vec3{o.psi_rad, o.theta_rad, o.phi_rad}) ||
      !fits_float(p.dead_reckoning.linear_acceleration_mps2) ||
      !fits_float(p.dead_reckoning.angular_velocity_body_rad_s)) {
    return 0;
  }
  Writer w(out);
  write_header(w, p.header, PduType::kEntityState, ProtocolFamily::kEntityInformation,
               kEntityStateSize);
  write_id(w, p.entity_id);
  w.u8(p.force_id);
  w.u8(0);  // articulation parameters: none are sent
  write_type(w, p.entity_type);
  write_type(w, p.alternative_entity_type);
  write_f32s(w, p.linear_velocity_ecef_mps);
  w.f64(p.location_ecef_m.x);
  w.f64(p.location_ecef_m.y);
  w.f64(p.location_ecef_m.z);
  w.f32(o.psi_rad);
  w.f32(o.theta_rad);
  w.f32(o.phi_rad);
  w.u32(p.appearance);
  w.u8(p.dead_reckoning.algorithm);
  for (const std::uint8_t b : p.dead_reckoning.other_parameters) w.u8(b);
  write_f32s(w, p.dead_reckoning.linear_acceleration_mps2);
  write_f32s(w, p.dead_reckoning.angular_velocity_body_rad_s);
  w.u8(p.marking.character_set);
  for (const char c : p.marking.characters) w.u8(static_cast<std::uint8_t>(c));
  w.u32(p.capabilities);
  return w.pos();
}

std::size_t encode(const RemoveEntityPdu& p, std::span<std::uint8_t> out) {
  if (out.size() < kRemoveEntitySize) return 0;
  Writer w(out);
  write_header(w, p.header, PduType::kRemoveEntity, ProtocolFamily::kSimulationManagement,
               kRemoveEntitySize);
  write_id(w, p.originating_id);
  write_id(w, p.receiving_id);
  w.u32(p.request_id);
  return w.pos();
}

std::size_t encode(const Pdu& pdu, std::span<std::uint8_t> out) {
  return std::visit([out](const auto& p) { return encode(p, out); }, pdu);
}

DecodeResult decode(std::span<const std::uint8_t> data) {
  if (data.size() < kHeaderSize) return fail(needs("DIS header", kHeaderSize, data.size()));
  Reader r(data.first(kHeaderSize));
  const PduHeader h = read_header(r);
  if (!version_ok(h.protocol_version)) {
    return fail("unknown DIS protocol version " + std::to_string(h.protocol_version) +
                " (supported: 6, 7)");
  }
  switch (h.pdu_type) {
    case static_cast<std::uint8_t>(PduType::kEntityState):
      return decode_entity_state(data, h);
    case static_cast<std::uint8_t>(PduType::kRemoveEntity):
      return decode_remove_entity(data, h);
    default:
      return fail("unsupported DIS PDU type " + std::to_string(h.pdu_type) +
                  " (supported: 1 Entity State, 12 Remove Entity)");
  }
}

}  // namespace aerie::dis
