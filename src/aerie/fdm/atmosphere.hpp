#pragma once
// The 1976 U.S. Standard Atmosphere as JSBSim's FGStandardAtmosphere computes it (no bias, no
// gradient): temperature is linear in geopotential altitude between the standard layers and
// pressure follows the hydrostatic law layer by layer. JSBSim's units: ft, Rankine, psf,
// slug/ft^3, ft/s. The object holds only the precomputed layer constants; it is immutable and
// shared by every aircraft.

#include <array>

#include "aerie/base/units.hpp"
#include "aerie/fdm/jsbsim_units.hpp"

namespace aerie::fdm {

struct AtmosphereSample {
  double temperature_R = 0.0;
  double pressure_psf = 0.0;
  double density_slug_ft3 = 0.0;
  double sound_speed_fps = 0.0;
};

class StandardAtmosphere final {
 public:
  // JSBSim's constants (FGAtmosphere.h): gas constant, molar mass of air, g0 and gamma.
  static constexpr double kFtToM = units::kFootToMeter;
  static constexpr double kKgToSlug = jsbsim::kKgToSlug;
  static constexpr double kRstar =
      8.31432 * kKgToSlug / (jsbsim::kKelvinToRankine * kFtToM * kFtToM);
  static constexpr double kMair = 28.9645 * kKgToSlug / 1000.0;
  static constexpr double kG0_fps2 = units::kStandardGravity_mps2 / kFtToM;
  static constexpr double kReng = kRstar / kMair;  // ft*lbf/(slug*R)
  static constexpr double kGamma = 1.4;
  static constexpr double kSeaLevelPressure_psf = 2116.228;
  static constexpr double kSeaLevelTemperature_R = 518.67;
  // ISA 1976 effective Earth radius used for geopotential altitude (6356766 m).
  static constexpr double kEarthRadius_ft = 6356766.0 / kFtToM;

  StandardAtmosphere();

  // Conditions at geometric altitude above sea level (JSBSim uses h-sl, position/h-sl-ft).
  [[nodiscard]] AtmosphereSample at(double altitude_ft) const;
  [[nodiscard]] double sea_level_density() const { return sea_level_density_; }
  [[nodiscard]] double sea_level_sound_speed() const { return sea_level_sound_speed_; }

  static double geopotential_altitude(double h_ft) {
    return h_ft * kEarthRadius_ft / (h_ft + kEarthRadius_ft);
  }

 private:
  static constexpr int kLayers = 9;
  std::array<double, kLayers> base_alt_{};   // geopotential ft
  std::array<double, kLayers> base_temp_{};  // R
  std::array<double, kLayers> lapse_{};      // R/ft (last is 0)
  std::array<double, kLayers> base_press_{};
  std::array<double, kLayers> exponent_{};            // g0 M / (R* lapse), pressure law
  std::array<double, kLayers> isothermal_divisor_{};  // R* T_base, pressure law at lapse 0
  double sea_level_density_ = 0.0;
  double sea_level_sound_speed_ = 0.0;
};

}  // namespace aerie::fdm
