// FIRST COMMIT STUB: declarations only; the loader follows.
#include "aerie/fdm/fcs.hpp"

namespace aerie::fdm {
FlightControlSystem::FlightControlSystem() = default;
FlightControlSystem::~FlightControlSystem() = default;
FlightControlSystem::FlightControlSystem(FlightControlSystem&&) noexcept = default;
FlightControlSystem& FlightControlSystem::operator=(FlightControlSystem&&) noexcept = default;
}  // namespace aerie::fdm
