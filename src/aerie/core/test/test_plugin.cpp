// A plugin for the --plugin tests: a shared library whose static initialiser registers one
// more player type with the factory of the program that loads it (built as a MODULE that
// does not link aerie_core: it resolves the registry from the aerie executable).
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/plugin.hpp"

AERIE_DECLARE_PLUGIN()

namespace {

class PluginBeacon final : public aerie::core::Player {
 public:
  static void declare_slots(aerie::core::SlotTable<PluginBeacon>& t) {
    t.frequency("blinkRate", &PluginBeacon::blink_rate_hz_, "How often the beacon blinks")
        .range(0.1, 10);
  }

 private:
  double blink_rate_hz_ = 1.0;
};

const aerie::core::Registration<PluginBeacon, aerie::core::Player> kBeaconType{
    "PluginBeacon", "A test player type that comes from a plugin"};

}  // namespace
