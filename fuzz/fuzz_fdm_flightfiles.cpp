// libFuzzer target: the INIT.json and CONTROLS.csv readers of `aerie fly` on arbitrary text.
// They must reject bad input with a message, never crash or hang. Seeds:
// fuzz/corpus/fdm_flightfiles/.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "aerie/fdm/flight.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string error;
  auto init = aerie::fdm::parse_init_json(text, error);
  if (init && !init->is_trim) {
    // What parses must print and read back.
    std::string again;
    if (!aerie::fdm::parse_init_json(aerie::fdm::init_json(init->state), again)) __builtin_trap();
  }
  auto rows = aerie::fdm::parse_controls_csv(text, 1.0 / 120.0, {}, error);
  if (rows) {
    for (std::size_t i = 0; i < rows->size(); ++i) {
      if ((*rows)[i].frame != static_cast<long>(i) + 1) __builtin_trap();
    }
  }
  return 0;
}
