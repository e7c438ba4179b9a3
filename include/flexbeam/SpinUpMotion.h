#ifndef FLEXBEAM_SPIN_UP_MOTION_H_
#define FLEXBEAM_SPIN_UP_MOTION_H_

/** @file
The smooth spin-up of a hub (the paper's eq. 36) as a Simbody Motion: from rest, the rate
rises to Omega over T with zero acceleration at both ends, then stays at Omega,

    theta(t) = Omega / T [t^2 / 2 + (T / 2 pi)^2 (cos(2 pi t / T) - 1)],   0 <= t < T,
    theta(t) = Omega (t - T / 2),                                          t >= T,

so the acceleration Omega / T (1 - cos(2 pi t / T)) is continuous: no jerk at the start or at
the end. Before t = 0 the hub is at rest.

@code
  MobilizedBody::Pin hub(matter.Ground(), Transform(), hubBody, Transform());
  flexbeam::prescribeSpinUp(hub, flexbeam::SpinUpLaw{10.0, 2.0});  // 10 rad/s after 2 s
@endcode */

#include <Simbody.h>

namespace flexbeam {

struct SpinUpLaw {
    double finalRate = 0;   ///< Omega [rad/s], finite
    double spinUpTime = 1;  ///< T [s], finite and > 0
    /** Throws std::invalid_argument naming the member. */
    void validate() const;
    /** theta(t), its rate and its acceleration. Throws std::invalid_argument for an invalid law
    (validate()) or a time t that is NaN or +infinity. */
    void evaluate(double t, double& angle, double& rate, double& acceleration) const;
};

/** Prescribes the coordinate of a MobilizedBody::Pin (or Slider) to follow `law` (validated
here), at the position level: the hub's angle, rate and acceleration are given, and Simbody
computes the torque that drives it (MobilizedBody::getMotionMultipliers, with the opposite
sign). Throws std::invalid_argument for an empty handle or any other mobilizer. */
SimTK::Motion prescribeSpinUp(SimTK::MobilizedBody& mobilizer, const SpinUpLaw& law);

}  // namespace flexbeam

#endif  // FLEXBEAM_SPIN_UP_MOTION_H_
