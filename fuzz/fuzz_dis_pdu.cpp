// libFuzzer target for the DIS PDU decoder: any bytes give a PDU or a one-line error, never
// both, never a crash or an out-of-bounds read; a decoded PDU encodes (the decoder only accepts
// what the encoder can write) and decodes back to itself, up to the articulation parameters,
// which are skipped on decode and never written.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>

#include "aerie/dis/pdu.hpp"

namespace {

// What a decoded PDU looks like once re-encoded: no articulation parameters.
aerie::dis::Pdu normalized(aerie::dis::Pdu pdu) {
  if (auto* es = std::get_if<aerie::dis::EntityStatePdu>(&pdu)) {
    es->articulation_parameter_count = 0;
    es->header.length_bytes = aerie::dis::kEntityStateSize;
  }
  return pdu;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const aerie::dis::DecodeResult r = aerie::dis::decode(std::span<const std::uint8_t>(data, size));
  if (r.pdu.has_value() == !r.error.empty()) __builtin_trap();
  if (!r) {
    if (r.error.find('\n') != std::string::npos || r.error.size() > 200) __builtin_trap();
    return 0;
  }
  std::array<std::uint8_t, aerie::dis::kEntityStateSize> buf{};
  const std::size_t n = aerie::dis::encode(*r.pdu, buf);
  if (n == 0) __builtin_trap();
  const aerie::dis::DecodeResult again =
      aerie::dis::decode(std::span<const std::uint8_t>(buf.data(), n));
  if (!again || !(*again.pdu == normalized(*r.pdu))) __builtin_trap();
  return 0;
}
