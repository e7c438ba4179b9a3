#include "TipPoseMap.h"

#include <stdexcept>

namespace flexbeam {
namespace model {

TipPoseMap::TipPoseMap(const SecondOrderField& field, double length, BeamVariant variant) {
    const SectionKinematics tip = field.evaluate(length);
    // Components of P: Spatial (t1, t2, t3, vartheta1, vartheta2, vartheta3); Planar (t1, t2,
    // vartheta3). t = axis - (L, 0, 0).
    struct Component { const QuadraticVector3* source; int index; };
    const Component spatial[] = {{&tip.axis, 0},     {&tip.axis, 1},     {&tip.axis, 2},
                                 {&tip.rotation, 0}, {&tip.rotation, 1}, {&tip.rotation, 2}};
    const Component planar[] = {{&tip.axis, 0}, {&tip.axis, 1}, {&tip.rotation, 2}};
    const bool isSpatial = variant == BeamVariant::Spatial;
    const Component* components = isSpatial ? spatial : planar;
    const int nb = isSpatial ? 6 : 3, n = field.size();
    linear_.resize(nb, n);
    quadratic_.resize(nb * n, n);
    for (int j = 0; j < nb; ++j) {
        linear_.row(j) = components[j].source->linear.row(components[j].index);
        updQuadratic(j) = components[j].source->quadratic[components[j].index];
    }
}

TipPoseMap TipPoseMap::inMobilizerCoordinates(BeamVariant variant) const {
    TipPoseMap m;
    const int nb = getNumBoundary();
    m.linear_.resize(nb, linear_.cols());
    m.quadratic_.resize(quadratic_.rows(), quadratic_.cols());
    if (variant == BeamVariant::Planar) {  // MobilizedBody::Planar: (angle about z, x, y)
        const int order[] = {2, 0, 1};
        for (int j = 0; j < 3; ++j)
            m.linear_.row(j) = linear_.row(order[j]), m.updQuadratic(j) = quadratic(order[j]);
        return m;
    }
    // MobilizedBody::Bushing: body-fixed X-Y-Z angles (e1, e2, e3), then translation. Their
    // rotation equals exp(vartheta~) to second order when (BCH formula, theory §4.4)
    //   e = vartheta - 1/2 (theta2 theta3, -theta1 theta3, theta1 theta2),
    // theta being the first-order part of vartheta (the boundary rotation coordinates).
    const int order[] = {3, 4, 5, 0, 1, 2};
    for (int j = 0; j < 6; ++j)
        m.linear_.row(j) = linear_.row(order[j]), m.updQuadratic(j) = quadratic(order[j]);
    const auto theta = [&](int i) { return Eigen::RowVectorXd(linear_.row(3 + i)); };
    m.updQuadratic(0) -= 0.5 * symmetricProduct(theta(1), theta(2));
    m.updQuadratic(1) += 0.5 * symmetricProduct(theta(0), theta(2));
    m.updQuadratic(2) -= 0.5 * symmetricProduct(theta(0), theta(1));
    return m;
}

Eigen::VectorXd TipPoseMap::evaluate(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd Qq = quadratic_ * q;
    Eigen::VectorXd p = linear_ * q;
    for (int j = 0; j < getNumBoundary(); ++j) p(j) += q.dot(Qq.segment(j * size(), size()));
    return p;
}

Eigen::MatrixXd TipPoseMap::jacobian(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd Qq = quadratic_ * q;
    Eigen::MatrixXd J = linear_;
    for (int j = 0; j < getNumBoundary(); ++j)
        J.row(j) += 2 * Qq.segment(j * size(), size()).transpose();
    return J;
}

Eigen::MatrixXd TipPoseMap::hessian(int j) const { return 2 * quadratic(j); }

Eigen::VectorXd TipPoseMap::curvature(const Eigen::VectorXd& qdot) const {
    const Eigen::VectorXd Qqdot = quadratic_ * qdot;
    Eigen::VectorXd c(getNumBoundary());
    for (int j = 0; j < getNumBoundary(); ++j)
        c(j) = 2 * qdot.dot(Qqdot.segment(j * size(), size()));
    return c;
}

template <int NB>
bool TipPoseMap::solveBoundaryFixed(const Eigen::VectorXd& pose, const Eigen::VectorXd& modes,
                                    Eigen::VectorXd& boundary) const {
    // With the modes q_n fixed, P_j is a quadratic in the boundary coordinates b alone:
    //   P_j(b) = c_j + l_j b + b^T Q_j,bb b,  c_j = L_j,n q_n + q_n^T Q_j,nn q_n,
    //   l_j = L_j,b + 2 (Q_j,bn q_n)^T,
    // so after one pass over the quadratic forms Newton's iteration runs on NB (3 or 6)
    // unknowns in fixed-size storage.
    using Vector = Eigen::Matrix<double, NB, 1>;
    using Matrix = Eigen::Matrix<double, NB, NB>;
    const int k = int(modes.size());
    Vector c, b, residual;
    Matrix l, jacobian;
    for (int j = 0; j < NB; ++j) {
        const auto Qj = quadratic(j);
        // Coefficient loops (lazyProduct): no temporaries for these short products.
        c(j) = linear_.row(j).tail(k).dot(modes) +
               modes.dot(Qj.bottomRightCorner(k, k).lazyProduct(modes));
        l.row(j) = linear_.row(j).template head<NB>() +
                   2 * Qj.template topRows<NB>().rightCols(k).lazyProduct(modes).transpose();
    }
    // Planar (NB = 3): the closed-form inverse (one division) instead of a pivoting LU, whose
    // dependent divisions would hold the solve; the Jacobians are near a permutation.
    const auto solve = [](const Matrix& A, const Vector& r) -> Vector {
        if constexpr (NB == 3) return A.inverse() * r;
        else return A.partialPivLu().solve(r);
    };
    const Vector target = Eigen::Map<const Vector>(pose.data());
    b = solve(l, target - c);  // first guess: the part affine in b
    for (int iteration = 0; iteration < 50; ++iteration) {
        for (int j = 0; j < NB; ++j) {
            const Vector Qb = quadratic(j).template topLeftCorner<NB, NB>() * b;
            residual(j) = c(j) + l.row(j).dot(b) + b.dot(Qb) - target(j);
            jacobian.row(j) = l.row(j) + 2 * Qb.transpose();
        }
        if (residual.norm() <= 1e-15 * (1 + target.norm())) {
            boundary = b;
            return true;
        }
        b -= solve(jacobian, residual);
    }
    boundary = b;  // round-off may stall the iteration just above its tolerance
    Eigen::VectorXd q(NB + k);
    q << b, modes;
    return (evaluate(q) - pose).norm() <= 1e-12 * (1 + pose.norm());
}

Eigen::VectorXd TipPoseMap::solveBoundary(const Eigen::VectorXd& pose,
                                          const Eigen::VectorXd& modes) const {
    Eigen::VectorXd boundary;
    const bool converged = getNumBoundary() == 3 ? solveBoundaryFixed<3>(pose, modes, boundary)
                                                 : solveBoundaryFixed<6>(pose, modes, boundary);
    if (converged) return boundary;
    throw std::runtime_error(
        "TipPoseMap: the tip pose cannot be mapped back to boundary coordinates (deformation far "
        "outside the second-order model's range); put more beams in series");
}

}  // namespace model
}  // namespace flexbeam
