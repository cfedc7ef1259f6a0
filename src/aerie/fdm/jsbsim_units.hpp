#pragma once
// JSBSim's own conversion factors (FGJSBBase, FGElectric), in one place as JSBSim keeps them.
//
// The exact SI factors live in base (aerie/base/units.hpp: feet, nautical miles, hours,
// degrees and radians, standard gravity); what is defined here is only what JSBSim rounds or
// names on its own, because aerie replays JSBSim to the last bit and needs JSBSim's numbers
// (0.06852168 kg to slug, not 1 / 14.5939029...). Base does not need this header; code outside
// the fdm uses base's exact factors. The XML unit table (xml.cpp) is FGXMLElement's, which
// JSBSim keeps apart with factors of its own (M to FT 3.2808399, KTS to FT/SEC 1.6878098571).

#include "aerie/base/units.hpp"

namespace aerie::fdm::jsbsim {

inline constexpr double kInchToFt = 1.0 / 12.0;  // inchtoft
// ktstofps and fpstokts from the exact foot, nautical mile and hour.
inline constexpr double kKtsToFps =
    units::kNauticalMileToMeter / (units::kHourToSecond * units::kFootToMeter);
inline constexpr double kFpsToKts =
    units::kHourToSecond * units::kFootToMeter / units::kNauticalMileToMeter;
// slugtolb: one slug weighs 32.174049 lbf, so this is also JSBSim's g0 in ft/s^2 (Nz).
inline constexpr double kSlugToLb = 32.174049;
inline constexpr double kLbToSlug = 1.0 / kSlugToLb;
inline constexpr double kKgToSlug = 0.06852168;    // kgtoslug (FGAtmosphere's gas constants)
inline constexpr double kKelvinToRankine = 1.8;    // KelvinToRankine
inline constexpr double kHpToFtLbfPerSec = 550.0;  // hptoftlbssec
inline constexpr double kHpToWatts = 745.7;        // FGElectric's hptowatts

}  // namespace aerie::fdm::jsbsim
