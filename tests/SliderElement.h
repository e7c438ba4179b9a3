#ifndef FLEXBEAM_TESTS_SLIDER_ELEMENT_H_
#define FLEXBEAM_TESTS_SLIDER_ELEMENT_H_

// The simplest flexible element: a point mass m sliding along a unit direction d fixed in body
// B, through the point r0 of B, held by a spring k and damper c (s = 0 at r0). Its state
// z = (s, sdot) is extra state of FlexibleBeamSubsystem; the same mechanics built natively in
// Simbody is a Slider body with a MobilityLinearSpring and MobilityLinearDamper.
//
// With everything in Ground: r = R_GB (r0 + s d), d_G = R_GB d, and for B's spatial
// acceleration (alpha, a) the point accelerates as
//   pddot = a + alpha x r + kappa + sddot d_G,  kappa = w x (w x r) + 2 sdot w x d_G.
// Along d_G:  m sddot = m d_G.g - k s - c sdot - m d_G.(a + alpha x r + kappa).
// The point pushes on B with F = -m (pddot - g) at r; eliminating sddot,
//   F = -m P (a - r~ alpha + kappa - g) + d_G (k s + c sdot),   P = I - d_G d_G^T,
// and moment r x F about B's origin: affine in (alpha, a), as the interface requires.

#include "EigenSimTK.h"
#include "FlexibleElement.h"

namespace flexbeam {
namespace test {

using internal::skew;
using internal::toEigen;

class SliderElement : public internal::FlexibleElement {
public:
    SliderElement(const SimTK::MobilizedBody& body, const SimTK::Vec3& r0, const SimTK::UnitVec3& d,
                  double mass, double stiffness, double damping, double s0, double sdot0)
        : body_(body), r0_(r0), d_(d), m_(mass), k_(stiffness), c_(damping), s0_(s0), sdot0_(sdot0) {
        interface_.bodies = {body.getMobilizedBodyIndex()};
    }
    std::string getName() const override { return "slider"; }
    void checkTopology(const SimTK::MultibodySystem& system) const override {
        if (&body_.getMatterSubsystem().getSystem() != &system)
            throw std::invalid_argument("SliderElement: body belongs to another system");
    }
    const internal::ElementInterface& getInterface() const override { return interface_; }
    int getNumZ() const override { return 2; }
    Eigen::VectorXd getDefaultZ() const override { return Eigen::Vector2d(s0_, sdot0_); }

    internal::InterfaceLinearization linearize(const SimTK::State& state,
                                               const internal::ElementContext& context,
                                               const Eigen::VectorXd& z) const override {
        const Kinematics k = kinematics(state, z);
        const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - k.d * k.d.transpose();
        const Eigen::Vector3d g = toEigen(context.gravity);
        const Eigen::Matrix3d rSkew = skew(k.r);
        Eigen::Matrix<double, 3, 6> DF;
        DF << -m_ * P * rSkew, m_ * P;
        const Eigen::Vector3d F0 = -m_ * P * (k.kappa - g) + k.d * (k_ * z(0) + c_ * z(1));
        internal::InterfaceLinearization lin;
        lin.inertia.resize(6, 6);
        lin.inertia << rSkew * DF, DF;
        lin.rhs.resize(6);
        lin.rhs << rSkew * F0, F0;
        // sddot = d.g - (k s + c sdot)/m - d.kappa - (r x d).alpha - d.a
        lin.zdotBias = Eigen::Vector2d(z(1), k.d.dot(g) - (k_ * z(0) + c_ * z(1)) / m_ -
                                                 k.d.dot(k.kappa));
        lin.zdotGain = Eigen::MatrixXd::Zero(2, 6);
        lin.zdotGain.block<1, 3>(1, 0) = -k.r.cross(k.d).transpose();
        lin.zdotGain.block<1, 3>(1, 3) = -k.d.transpose();
        return lin;
    }
    SimTK::Real calcKineticEnergy(const SimTK::State& state, const Eigen::VectorXd& z) const override {
        const Kinematics k = kinematics(state, z);
        return 0.5 * m_ * (k.v + k.w.cross(k.r) + z(1) * k.d).squaredNorm();
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State& state, const internal::ElementContext& context,
                                    const Eigen::VectorXd& z) const override {
        const Kinematics k = kinematics(state, z);
        return 0.5 * k_ * z(0) * z(0) - m_ * toEigen(context.gravity).dot(k.origin + k.r);
    }

private:
    struct Kinematics {
        Eigen::Vector3d r, d, w, v, origin, kappa;
    };
    Kinematics kinematics(const SimTK::State& state, const Eigen::VectorXd& z) const {
        const SimTK::Transform& X = body_.getBodyTransform(state);
        const SimTK::SpatialVec& V = body_.getBodyVelocity(state);
        Kinematics k;
        k.r = toEigen(X.R() * (r0_ + z(0) * SimTK::Vec3(d_)));
        k.d = toEigen(X.R() * SimTK::Vec3(d_));
        k.w = toEigen(V[0]), k.v = toEigen(V[1]), k.origin = toEigen(X.p());
        k.kappa = k.w.cross(k.w.cross(k.r)) + 2 * z(1) * k.w.cross(k.d);
        return k;
    }

    SimTK::MobilizedBody body_;
    SimTK::Vec3 r0_;
    SimTK::UnitVec3 d_;
    double m_, k_, c_, s0_, sdot0_;
    internal::ElementInterface interface_;
};

}  // namespace test
}  // namespace flexbeam

#endif  // FLEXBEAM_TESTS_SLIDER_ELEMENT_H_
