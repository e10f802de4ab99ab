#pragma once

#include <cmath>

namespace waymark::barometry {

/// Specific gas constant of dry air, J/(kg·K) (DESIGN.md ⚠ Elevation: not Boltzmann's constant).
constexpr double kDryAirGasConstant = 287.05;
constexpr double kStandardGravity = 9.80665;     ///< m/s²
constexpr double kStandardTemperatureK = 288.15; ///< 15 °C, when a log has no temperature
constexpr double kCelsiusToKelvin = 273.15;

/// Height of the level at pressure `p` above the level at pressure `pRef` (hypsometric equation,
/// isothermal layer at `temperatureK`): Δz = (R_d·T/g)·ln(pRef/p). Units of p and pRef only need to agree.
inline double heightAboveM(double pRef, double p, double temperatureK = kStandardTemperatureK) {
    return kDryAirGasConstant * temperatureK / kStandardGravity * std::log(pRef / p);
}

/// The pressure `heightM` above a level at pressure `pRef` (the inverse of heightAboveM).
inline double pressureAbove(double pRef, double heightM, double temperatureK = kStandardTemperatureK) {
    return pRef * std::exp(-heightM * kStandardGravity / (kDryAirGasConstant * temperatureK));
}

} // namespace waymark::barometry
