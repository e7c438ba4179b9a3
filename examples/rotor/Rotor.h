#ifndef FLEXBEAM_EXAMPLES_ROTOR_H_
#define FLEXBEAM_EXAMPLES_ROTOR_H_

/** @file
A rotor blade from a station table (pretwisted, tapered, its mass centroid ahead of the axis)
clamped with precone to a hub at a radius; the hub turns about the vertical z of Ground under
gravity. Two uses:
- a spin-up (flexbeam::prescribeSpinUp): the tip's flap (along the root frame's b3, out of
  the rotation plane), lag (along b2) and twist, the root section loads and the hub torque
  that drives the motion, against time;
- a Campbell diagram of the assembled rotor: at each speed (Motion::Steady) the system is
  brought to its steady coned state and linearized (flexbeam/Linearization.h), every vibration
  labelled by its deflected shape, the speeds in parallel. */

#include <functional>
#include <string>
#include <vector>

namespace flexbeam {
namespace examples {

struct RotorOptions {
    std::string bladeTable;       ///< station table (flexbeam/BeamStationTable.h)
    int beams = 1;                ///< in series along the blade, >= 1
    int bendingModes = 2;         ///< normal modes per bending family (flap, lag) per beam
    int torsionModes = 1;         ///< per beam
    int elements = 12;            ///< finite elements per beam
    double hubRadius = 0.4;       ///< [m], >= 0
    double preconeDegrees = 2.5;  ///< the blade's tilt out of the rotation plane, |.| < 30
    bool gravity = true;          ///< 9.81 m/s^2 along -z
    double finalRate = 6.0;       ///< [rad/s] after the spin-up
    double spinUpTime = 4.0;      ///< [s]
    double duration = 6.0;        ///< [s]
    double reportInterval = 0.01; ///< [s]
    double accuracy = 1e-6;       ///< Runge-Kutta-Merson
    void validate() const;        ///< throws std::invalid_argument naming the option
};

/** One report of the spin-up. Tip motions in the blade's root frame; root loads in the root
section's axes, what the blade exerts on the hub (moment then force). */
struct RotorSample {
    double t = 0, hubAngle = 0, hubRate = 0;
    double flap = 0, lag = 0, twist = 0;  ///< [m], [m], [rad]
    double rootTorsion = 0, rootFlapMoment = 0, rootLagMoment = 0;  ///< M1, M2, M3 [N m]
    double rootAxialForce = 0;  ///< N [N]
    double hubTorque = 0;       ///< what the Motion applies to the hub [N m]
    double energy = 0;          ///< the whole system's [J] (gravity included)
};

struct RotorRun {
    std::vector<RotorSample> samples;
    long long steps = 0;
    bool withinValidityRange = true;
};

RotorRun runRotorSpinUp(const RotorOptions& options,
                        const std::function<void(const RotorSample&)>& onSample = nullptr);

struct RotorCampbellPoint {
    double spin = 0;
    std::vector<double> flap, lag, torsion, axial;  ///< [rad/s], each ascending
};

/** The rotor's vibration frequencies at each speed, in parallel on `threads` (0: every
core). */
std::vector<RotorCampbellPoint> calcRotorCampbell(const RotorOptions& options,
                                                  const std::vector<double>& spins, int threads = 0);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_ROTOR_H_
