#ifndef FLEXBEAM_EXAMPLES_SPINUP_H_
#define FLEXBEAM_EXAMPLES_SPINUP_H_

/** @file
The planar spin-up benchmark (paper §3.2, eq. 36; docs/simbody.md §5): a beam clamped to a hub
whose angle is prescribed, theta(t) = Omega/T [t^2/2 + (T/2pi)^2 (cos(2 pi t/T) - 1)] for t < T,
Omega (t - T/2) after. Defaults: the classic benchmark (Wu & Haug 1988) with E = 6.8952e10 Pa;
the paper prints E = 1.3359e10, which does not give its own Table 2 (several metres of
deflection instead of 0.54 m). */

#include <functional>
#include <string>
#include <vector>

namespace flexbeam {
namespace examples {

struct SpinUpOptions {
    int beams = 1;            ///< in series
    int modes = 2;            ///< fixed-interface normal modes per beam
    bool linear = false;      ///< classical linear FFR model instead of the second-order one
    double youngsModulus = 6.8952e10;
    double omega = 4.0;       ///< final spin rate [rad/s]
    double spinUpTime = 15.0; ///< T [s]
    double duration = 20.0;   ///< simulated time [s]
    int elementsPerBeam = 12; ///< finite elements used to build each beam's invariants
    double accuracy = 1e-6;   ///< integrator accuracy
    double reportInterval = 0.01;
    /** Stop (and report divergence) when the tip deflection exceeds this [m]. */
    double divergenceLimit = 8.0;
    bool visualize = false;   ///< show the run in simbody-visualizer
    /** "rkmerson" (explicit Runge-Kutta-Merson) or "cpodes" (implicit BDF, for stiff axial
    modes). */
    std::string integrator = "rkmerson";
};

struct SpinUpSample {
    double time, tipTransverse, tipAxial, theta;
};

struct SpinUpResult {
    std::vector<SpinUpSample> samples;
    double maxDeflection = 0;  ///< signed value of largest |tip transverse deflection| [m]
    double timeOfMax = 0;
    bool diverged = false;
    int steps = 0;  ///< integrator steps taken
};

/** Runs the benchmark; `onSample` sees each report as it is made. */
SpinUpResult runSpinUp(const SpinUpOptions& options,
                       const std::function<void(const SpinUpSample&)>& onSample = nullptr);

/** The prescribed hub angle of eq. 36 and its first two time derivatives. */
void spinUpAngle(double t, double omega, double T, double& theta, double& rate, double& accel);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_SPINUP_H_
