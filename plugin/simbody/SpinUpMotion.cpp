#include "flexbeam/SpinUpMotion.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "NumberText.h"

namespace flexbeam {
namespace {

double sinc(double x) { return std::abs(x) < 1e-4 ? 1 - x * x / 6 : std::sin(x) / x; }

class SpinUpImplementation : public SimTK::Motion::Custom::Implementation {
public:
    explicit SpinUpImplementation(const SpinUpLaw& law) : law_(law) {}
    Implementation* clone() const override { return new SpinUpImplementation(*this); }
    SimTK::Motion::Level getLevel(const SimTK::State&) const override {
        return SimTK::Motion::Position;
    }
    void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
        double rate, acceleration;
        law_.evaluate(s.getTime(), q[0], rate, acceleration);
    }
    void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* qdot) const override {
        double angle, acceleration;
        law_.evaluate(s.getTime(), angle, qdot[0], acceleration);
    }
    void calcPrescribedPositionDotDot(const SimTK::State& s, int,
                                      SimTK::Real* qddot) const override {
        double angle, rate;
        law_.evaluate(s.getTime(), angle, rate, qddot[0]);
    }

private:
    SpinUpLaw law_;
};

}  // namespace

void SpinUpLaw::validate() const {
    if (!std::isfinite(finalRate))
        throw std::invalid_argument("SpinUpLaw.finalRate (Omega) must be finite; got " +
                                    toText(finalRate));
    if (!(std::isfinite(spinUpTime) && spinUpTime > 0))
        throw std::invalid_argument("SpinUpLaw.spinUpTime (T) must be positive and finite; got " +
                                    toText(spinUpTime));
}

void SpinUpLaw::evaluate(double t, double& angle, double& rate, double& acceleration) const {
    // Checked here too, not only in prescribeSpinUp: the law is a public aggregate that a client
    // may fill and evaluate directly, and a NaN time would fall through to the t >= T branch
    // (angle NaN, rate Omega) and an invalid law would return NaN or inf without a word.
    validate();
    if (!(t < std::numeric_limits<double>::infinity()))
        throw std::invalid_argument(
            "SpinUpLaw::evaluate: the time t must be a number below +infinity; got " + toText(t));
    const double pi = 3.14159265358979323846, T = spinUpTime, omega = finalRate;
    if (t <= 0) {
        angle = rate = acceleration = 0;
    } else if (t < T) {
        // With c = T / 2 pi, theta = Omega / T [t^2 / 2 + c^2 (cos(t / c) - 1)], written through
        // sinc so that no c^2 is formed: it neither overflows for a huge T nor cancels at
        // small t. c^2 (cos(t / c) - 1) = -(t^2 / 2) sinc^2(t / 2c), c sin(t / c) = t sinc(t / c).
        const double x = pi * t / T;  // t / 2c
        const double s = sinc(x);
        angle = omega / T * (t * t / 2) * (1 - s * s);
        rate = omega / T * t * (1 - sinc(2 * x));
        acceleration = omega / T * 2 * std::sin(x) * std::sin(x);  // 1 - cos(t / c)
    } else {
        angle = omega * (t - T / 2), rate = omega, acceleration = 0;
    }
}

SimTK::Motion prescribeSpinUp(SimTK::MobilizedBody& mobilizer, const SpinUpLaw& law) {
    law.validate();
    // isInstanceOf dereferences the handle: an empty one (a default-constructed Pin) would stop
    // the program on Simbody's assertion instead of throwing.
    if (mobilizer.isEmptyHandle())
        throw std::invalid_argument(
            "prescribeSpinUp: the mobilizer is an empty handle (a default-constructed "
            "MobilizedBody); pass a Pin or Slider that has been added to a "
            "SimbodyMatterSubsystem");
    if (!SimTK::MobilizedBody::Pin::isInstanceOf(mobilizer) &&
        !SimTK::MobilizedBody::Slider::isInstanceOf(mobilizer))
        throw std::invalid_argument(
            "prescribeSpinUp: the mobilizer must be a MobilizedBody::Pin or a "
            "MobilizedBody::Slider (one coordinate, qdot = u)");
    return SimTK::Motion::Custom(mobilizer, new SpinUpImplementation(law));
}

}  // namespace flexbeam
