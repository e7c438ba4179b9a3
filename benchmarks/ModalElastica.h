#ifndef FLEXBEAM_BENCHMARKS_MODAL_ELASTICA_H_
#define FLEXBEAM_BENCHMARKS_MODAL_ELASTICA_H_

/** @file
An independent model of the planar spin-up (examples/spinup/SpinUp.h) that asks one question:
how much of a single beam's error is the truncation of its field at second order?

The beam is an inextensible, shear-free planar rod (a dynamic elastica) clamped at the hub's
centre along the hub's x axis. Its section angle is expanded in the clamped-free Euler-Bernoulli
modes phi_i (analytic), theta(s) = sum_i q_i phi_i'(s), so that its curvature theta' is linear
in q and its bending energy 1/2 int EI theta'^2 ds exactly quadratic, as FlexBeam's is. Its axis
in the hub frame is

    X(s) = s + int_0^s c(theta) ds',   Y(s) = int_0^s sigma(theta) ds',

with (c, sigma) = (cos theta - 1, sin theta) for the exact field, and their Taylor polynomials
for the truncated ones: order 2 is (-theta^2/2, theta), FlexBeam's inextensible second-order
field in these coordinates (docs/theory.md §9.1: the axis (x - 1/2 int v'^2, v) with v' =
theta); order 3 adds -theta^3/6 to sigma, order 4 also theta^4/24 to c. Whatever the field,
the equations of motion are Lagrange's for it, all terms kept (d'Alembert: the virtual work of
the material points' inertia in the rotating hub frame plus the elastic force),

    M(q) qddot = -int mu J^T (h + 2 w k x rdot + wdot k x r - w^2 r) ds - K q,
    M = int mu J^T J ds,   J_i = dr/dq_i = int_0^s (c'(theta), sigma'(theta)) phi_i' ds',
    h = Jdot qdot = int_0^s (c''(theta), sigma''(theta)) thetadot^2 ds',

w and wdot being the hub's prescribed rate and acceleration (docs/theory.md §13 derives them).
The integrals along the span use Gauss-Legendre nodes on equal segments, the running integrals
int_0^s the exact integral of each segment's interpolating polynomial through its nodes, so the
quadrature converges spectrally; time steps are classical fixed-step Runge-Kutta.

Nothing here is FlexBeam's: no finite elements, no invariants, no Simbody. So order 2 checks
FlexBeam's second-order inertia independently (its cantilever-mode spin-up must agree), and
the exact field says what one beam would give if the field were not truncated. */

#include <Eigen/Dense>

#include "SpinUp.h"

namespace flexbeam {
namespace benchmarks {

/** How the axis is expanded in the section angle (ModalElastica.h). */
enum class ElasticaField { SecondOrder, ThirdOrder, FourthOrder, Exact };

/** "second order", "third order", "fourth order", "exact". */
const char* describeElasticaField(ElasticaField field);

struct ModalElasticaOptions {
    int modes = 2;                             ///< clamped-free modes kept, in [1, 8]
    ElasticaField field = ElasticaField::Exact;
    double youngsModulus = 6.8952e10;          ///< E [Pa], the benchmark beam's section otherwise
    int segments = 8;                          ///< quadrature segments along the span, [1, 1000]
    int nodesPerSegment = 8;                   ///< Gauss-Legendre nodes per segment, in [2, 12]
    double timeStep = 1e-3;                    ///< fixed Runge-Kutta step [s], > 0
    double duration = 20.0;                    ///< simulated time [s], > 0
    examples::SpinUpManoeuvre manoeuvre;
    /** Throws std::invalid_argument naming the member and its range. */
    void validate() const;
};

/** The beam's equations (the file comment) at one state of the hub and the beam. */
class ModalElastica {
public:
    /** Throws std::invalid_argument (ModalElasticaOptions::validate). */
    explicit ModalElastica(const ModalElasticaOptions& options);

    int getNumModes() const { return static_cast<int>(frequencies_.size()); }
    /** The modes' clamped-free natural frequencies, sqrt(EI / mu) beta_i^2 [rad/s]. */
    const Eigen::VectorXd& getFrequencies() const { return frequencies_; }

    /** qddot at (q, qdot) with the hub turning at `rate` and accelerating at `acceleration`. */
    Eigen::VectorXd calcAccelerations(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                      double rate, double acceleration) const;
    /** The tip's deflection normal to the hub's x axis, Y(L) [m], and its rate in the hub frame. */
    double calcTipDeflection(const Eigen::VectorXd& q) const;
    double calcTipDeflectionRate(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const;
    /** For a hub turning at a constant `rate`: the Jacobi integral of the motion relative to
    the hub, T_rel + V_elastic - 1/2 rate^2 int mu |r|^2 ds, conserved by the equations then. */
    double calcJacobiIntegral(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                              double rate) const;

private:
    struct Axis;  // r, J and h at the nodes
    Axis calcAxis(const Eigen::VectorXd& q, const Eigen::VectorXd* qdot) const;
    /** out(node) = int_0^s(node) f ds' (the running integral of the node values f). */
    Eigen::VectorXd integrateFromRoot(const Eigen::VectorXd& f) const;

    ElasticaField field_;
    double massPerLength_ = 0, length_ = 0;
    Eigen::VectorXd nodes_, weights_;  // the span's quadrature
    Eigen::MatrixXd runningIntegral_;  // per segment: node values -> int from its start
    int nodesPerSegment_ = 0;
    Eigen::MatrixXd slope_;            // phi_i'(node): row per node
    Eigen::MatrixXd stiffness_;        // K = int EI phi_i'' phi_j'' ds
    Eigen::VectorXd frequencies_;
};

struct ModalElasticaResult {
    double maxDeflection = 0;  ///< the tip's signed deflection of largest magnitude [m]
    double atTime = 0;         ///< when [s]
    int steps = 0;             ///< Runge-Kutta steps taken
    double fastestFrequency = 0;  ///< the highest mode's clamped-free frequency [rad/s]
};

/** Integrates the spin-up from rest (q = qdot = 0) for `options.duration` and finds the tip's
peak between steps (StepPeak.h). Throws std::invalid_argument (ModalElasticaOptions::validate)
and std::runtime_error if the state stops being finite (a step too large for the modes kept). */
ModalElasticaResult runModalElasticaSpinUp(const ModalElasticaOptions& options);

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_MODAL_ELASTICA_H_
