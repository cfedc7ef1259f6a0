// Plugins that must be refused, one per AERIE_TEST_PLUGIN_KIND:
//  1 registers a type whose name aerie already has ("Player");
//  2 declares another plugin API version;
//  3 declares none.
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/plugin.hpp"

namespace {

class Impostor final : public aerie::core::Player {};

#if AERIE_TEST_PLUGIN_KIND == 1
AERIE_DECLARE_PLUGIN()
const aerie::core::Registration<Impostor, aerie::core::Player> kImpostor{"Player", "impostor"};
#elif AERIE_TEST_PLUGIN_KIND == 2
extern "C" __attribute__((visibility("default"))) int aerie_plugin_api_version() {
  return 999;
}
const aerie::core::Registration<Impostor, aerie::core::Player> kImpostor{"Impostor", "impostor"};
#else
const aerie::core::Registration<Impostor, aerie::core::Player> kImpostor{"Impostor", "impostor"};
#endif

}  // namespace
