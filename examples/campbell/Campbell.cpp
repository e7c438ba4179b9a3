#include "Campbell.h"

#include <Simbody.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "flexbeam/FlexibleBeamSeries.h"

namespace flexbeam {
namespace examples {
namespace {

using namespace SimTK;

BeamSection unitSection(CampbellDirection direction) {
    BeamSection s;
    // EA = 1e7 EI / L^2: effectively inextensible, as the reference solutions assume (with
    // 1e5 the centrifugal stretch lowers the lag frequency by 0.3 % at delta = 12).
    s.axialStiffness = 1e7, s.torsionalStiffness = 1.0, s.massPerLength = 1.0;
    // A trace of rotary inertia (1e-6 of rho A L^2) gives the twist the inertia the spatial
    // element needs; it moves the bending frequencies by ~1e-6.
    s.rotaryInertia2 = s.rotaryInertia3 = 1e-6;
    // The family not under study is made 1e4 times stiffer, out of the lowest frequencies.
    s.bendingStiffness2 = direction == CampbellDirection::Flap ? 1.0 : 1e4;
    s.bendingStiffness3 = direction == CampbellDirection::Flap ? 1e4 : 1.0;
    return s;
}

/** The hub spinning steadily with the beams in series, as a first-order system
y' = f(y) over its free states: every state but the hub's angle (cyclic: nothing depends on it,
and its rate Omega is never zero at a steady state) and its prescribed rate. */
class SpinningBeams {
public:
    SpinningBeams(CampbellDirection direction, double spin, const CampbellOptions& o)
        : matter_(system_), forces_(system_), beams_(system_) {
        ReductionOptions reduction;
        reduction.elements = o.elements;
        reduction.normalModes = o.modes;
        reduction.variant =
            direction == CampbellDirection::Flap ? BeamVariant::Spatial : BeamVariant::Planar;
        reduction.axial = o.axial;
        series_.reset(new FlexibleBeamSeries(
            beams_, BeamDefinition::uniform(1.0, unitSection(direction)), o.beams, reduction,
            [&](const Body& hubBody) {
                MobilizedBody::Pin hub(matter_.Ground(), Transform(), hubBody, Transform());
                Motion::Steady(hub, spin);
                return hub;
            }));
        state_ = system_.realizeTopology();
        system_.realizeModel(state_);
        system_.realize(state_, Stage::Time);
        system_.prescribe(state_);  // the hub's rate (Motion::Steady)

        const MobilizedBody& hub = series_->getBeam(0).getFrameBody();
        const int hubQ = hub.getFirstQIndex(state_), hubU = state_.getNQ() + hub.getFirstUIndex(state_);
        for (int i = 0; i < state_.getNY(); ++i)
            if (i != hubQ && i != hubU) free_.push_back(i);
    }

    Eigen::VectorXd getFreeState() const {
        Eigen::VectorXd y(free_.size());
        for (std::size_t i = 0; i < free_.size(); ++i) y(i) = state_.getY()[free_[i]];
        return y;
    }

    /** f(y): the free part of dy/dt. */
    Eigen::VectorXd calcDerivative(const Eigen::VectorXd& y) {
        for (std::size_t i = 0; i < free_.size(); ++i) state_.updY()[free_[i]] = y(i);
        system_.realize(state_, Stage::Acceleration);
        Eigen::VectorXd f(free_.size());
        for (std::size_t i = 0; i < free_.size(); ++i) f(i) = state_.getYDot()[free_[i]];
        return f;
    }

    /** df/dy by central differences; f is smooth and, near the steady state, nearly affine. */
    Eigen::MatrixXd calcJacobian(const Eigen::VectorXd& y) {
        const double h = 1e-6;
        Eigen::MatrixXd J(y.size(), y.size());
        for (int j = 0; j < y.size(); ++j) {
            Eigen::VectorXd plus = y, minus = y;
            plus(j) += h, minus(j) -= h;
            J.col(j) = (calcDerivative(plus) - calcDerivative(minus)) / (2 * h);
        }
        return J;
    }

private:
    MultibodySystem system_;
    SimbodyMatterSubsystem matter_;
    GeneralForceSubsystem forces_;  // the flexible-beam subsystem must come last
    FlexibleBeamSubsystem beams_;
    std::unique_ptr<FlexibleBeamSeries> series_;
    State state_;
    std::vector<int> free_;
};

}  // namespace

void CampbellOptions::validate() const {
    if (beams < 1) throw std::invalid_argument("beams must be at least 1");
    // Two per family are reported; with one mode the second frequency would be the stiff family's.
    if (modes < 2) throw std::invalid_argument("modes must be at least 2");
    if (elements < 2) throw std::invalid_argument("elements must be at least 2");
}

const char* toString(CampbellDirection direction) {
    return direction == CampbellDirection::Flap ? "flap" : "lag";
}

std::vector<double> calcCampbellFrequencies(CampbellDirection direction, double spin,
                                            const CampbellOptions& options) {
    options.validate();
    SpinningBeams system(direction, spin, options);
    // Steady state: the equilibrium f(y*) = 0 of the co-rotating beams (at rest relative to
    // the hub, stretched by the centrifugal load), by Newton from the undeformed state.
    Eigen::VectorXd y = system.getFreeState();
    Eigen::MatrixXd J = system.calcJacobian(y);
    for (int iteration = 0; iteration < 20; ++iteration) {
        const Eigen::VectorXd f = system.calcDerivative(y);
        if (f.lpNorm<Eigen::Infinity>() < 1e-11) break;
        if (iteration == 19)
            throw std::runtime_error("campbell: the steady spinning state did not converge");
        y -= J.partialPivLu().solve(f);
        J = system.calcJacobian(y);
    }
    // About it, y' = J (y - y*): the vibration eigenvalues are +-i omega (undamped; Coriolis
    // keeps them imaginary). An inextensible beam's constraint stabilization adds two real
    // decaying ones, which are not vibrations: only eigenvalues on the imaginary axis count.
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(J).eigenvalues();
    std::vector<double> omegas;
    for (int i = 0; i < lambda.size(); ++i)
        if (lambda(i).imag() > 1e-6 && std::abs(lambda(i).real()) < 1e-4 * lambda(i).imag())
            omegas.push_back(lambda(i).imag());
    std::sort(omegas.begin(), omegas.end());
    if (omegas.size() < 2)
        throw std::runtime_error("campbell: fewer than two vibration modes found");
    return omegas;
}

}  // namespace examples
}  // namespace flexbeam
