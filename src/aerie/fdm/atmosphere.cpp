#include "aerie/fdm/atmosphere.hpp"

#include <cmath>

namespace aerie::fdm {

StandardAtmosphere::StandardAtmosphere() {
  // FGStandardAtmosphere's table: geopotential altitude (ft) and temperature (R).
  base_alt_ = {0.0,         36089.2388,  65616.7979,  104986.8766, 154199.4751,
               167322.8346, 232939.6325, 278385.8268, 298556.4304};
  base_temp_ = {518.67, 389.97, 389.97, 411.57, 487.17, 487.17, 386.37, 336.5028, 336.5028};
  for (int i = 0; i + 1 < kLayers; ++i) {
    lapse_[i] = (base_temp_[i + 1] - base_temp_[i]) / (base_alt_[i + 1] - base_alt_[i]);
  }
  lapse_[kLayers - 1] = 0.0;
  base_press_[0] = kSeaLevelPressure_psf;
  for (int b = 0; b + 1 < kLayers; ++b) {
    const double dh = base_alt_[b + 1] - base_alt_[b];
    const double tmb = base_temp_[b];
    if (lapse_[b] != 0.0) {
      const double exponent = kG0_fps2 * kMair / (kRstar * lapse_[b]);
      base_press_[b + 1] = base_press_[b] * std::pow(tmb / (tmb + lapse_[b] * dh), exponent);
    } else {
      base_press_[b + 1] = base_press_[b] * std::exp(-kG0_fps2 * kMair * dh / (kRstar * tmb));
    }
  }
  // The layer constants of at(), computed as it would compute them (the same bits).
  for (int b = 0; b < kLayers; ++b) {
    exponent_[b] = lapse_[b] != 0.0 ? kG0_fps2 * kMair / (kRstar * lapse_[b]) : 0.0;
    isothermal_divisor_[b] = kRstar * base_temp_[b];
  }
  sea_level_density_ = kSeaLevelPressure_psf / (kReng * kSeaLevelTemperature_R);
  sea_level_sound_speed_ = std::sqrt(kGamma * kReng * kSeaLevelTemperature_R);
}

AtmosphereSample StandardAtmosphere::at(double altitude_ft) const {
  const double h = geopotential_altitude(altitude_ft);
  int b = 0;
  while (b < kLayers - 2 && h >= base_alt_[b + 1]) ++b;
  AtmosphereSample s;
  const double dh = h - base_alt_[b];
  if (h < 0.0) {
    s.temperature_R = base_temp_[0] + h * lapse_[0];
  } else if (h >= base_alt_[kLayers - 1]) {
    s.temperature_R = base_temp_[kLayers - 1];
  } else {
    s.temperature_R = base_temp_[b] + lapse_[b] * dh;
  }
  const double tmb = base_temp_[b];
  if (lapse_[b] != 0.0) {
    s.pressure_psf = base_press_[b] * std::pow(tmb / (tmb + lapse_[b] * dh), exponent_[b]);
  } else {
    s.pressure_psf = base_press_[b] * std::exp(-kG0_fps2 * kMair * dh / isothermal_divisor_[b]);
  }
  s.density_slug_ft3 = s.pressure_psf / (kReng * s.temperature_R);
  s.sound_speed_fps = std::sqrt(kGamma * kReng * s.temperature_R);
  return s;
}

}  // namespace aerie::fdm
