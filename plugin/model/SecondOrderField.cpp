#include "SecondOrderField.h"

#include "GaussQuadrature.h"

namespace flexbeam {
namespace model {
namespace {

using Rows3 = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/** a x e_j for the unit vector e_j, applied to each coefficient of a (3 components). */
template <class Get>
void crossWithUnit(int j, Get a, double out[3]) {
    // a x e1 = (0, a3, -a2); a x e2 = (-a3, 0, a1); a x e3 = (a2, -a1, 0)
    const double a1 = a(0), a2 = a(1), a3 = a(2);
    if (j == 0) out[0] = 0, out[1] = a3, out[2] = -a2;
    else if (j == 1) out[0] = -a3, out[1] = 0, out[2] = a1;
    else out[0] = a2, out[1] = -a1, out[2] = 0;  // j == 2
}

std::array<Eigen::MatrixXd, 3> zeros3(int n) {
    return {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
}

/** W_k(sigma) = ∫_0^sigma L_k, L_k the Lagrange polynomial of the k-th 5-point Gauss node on
[0, 1] (degree 4), so that ∫_0^sigma f = sum_k W_k(sigma) f(xi_k) for any f of degree <= 4. The
3-point rule on [0, sigma] integrates L_k exactly (degree 4 <= 5). */
std::array<double, 5> lagrangeIntegralWeights(double sigma) {
    const auto& nodes = gaussLegendre5();
    static const double inner[3][2] = {{0.5 - 0.5 * 0.7745966692414834, 5.0 / 18},
                                       {0.5, 8.0 / 18},
                                       {0.5 + 0.5 * 0.7745966692414834, 5.0 / 18}};
    std::array<double, 5> W{};
    for (const auto& g : inner) {
        const double t = sigma * g[0];
        for (int k = 0; k < 5; ++k) {
            double L = 1;
            for (int j = 0; j < 5; ++j)
                if (j != k) L *= (t - nodes[j].xi) / (nodes[k].xi - nodes[j].xi);
            W[k] += sigma * g[1] * L;
        }
    }
    return W;
}

/** sum += ∫[x_e, x_e + sigma h] f for an element of length h, from f's values at the element's
5 Gauss points (exact for f of degree <= 4) and W = lagrangeIntegralWeights(sigma). */
void addIntegral(const std::array<double, 5>& W, double h,
                 const std::array<std::array<Eigen::MatrixXd, 3>, 5>& values,
                 std::array<Eigen::MatrixXd, 3>& sum) {
    for (int k = 0; k < 5; ++k)
        for (int i = 0; i < 3; ++i) sum[i] += (h * W[k]) * values[k][i];
}

}  // namespace

QuadraticVector3 SectionKinematics::sectionAxis(int j) const {
    const int n = axis.size();
    QuadraticVector3 p(n);
    p.constant(j) = 1;
    // vartheta x b_j: linear part from theta, quadratic part from vartheta's quadratic part.
    for (int k = 0; k < n; ++k) {
        double c[3];
        crossWithUnit(j, [&](int i) { return rotation.linear(i, k); }, c);
        for (int i = 0; i < 3; ++i) p.linear(i, k) = c[i];
    }
    if (!secondOrder) return p;
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) {
            double c[3];
            crossWithUnit(j, [&](int i) { return rotation.quadratic[i](k, l); }, c);
            for (int i = 0; i < 3; ++i) p.quadratic[i](k, l) = c[i];
        }
    // 1/2 theta x (theta x b_j) = 1/2 (theta theta_j - |theta|^2 b_j)
    Eigen::MatrixXd thetaSquared = Eigen::MatrixXd::Zero(n, n);
    for (int m = 0; m < 3; ++m)
        thetaSquared += symmetricProduct(firstOrderRotation.row(m), firstOrderRotation.row(m));
    for (int i = 0; i < 3; ++i) {
        p.quadratic[i] += 0.5 * symmetricProduct(firstOrderRotation.row(i), firstOrderRotation.row(j));
        if (i == j) p.quadratic[i] -= 0.5 * thetaSquared;
    }
    return p;
}

QuadraticVector3 SectionKinematics::materialPoint(double y, double z) const {
    QuadraticVector3 p = axis;
    QuadraticVector3 b2 = sectionAxis(1), b3 = sectionAxis(2);
    b2 *= y, b3 *= z;
    p += b2, p += b3;
    return p;
}

Eigen::Matrix3d SectionKinematics::directionCosines(const Eigen::VectorXd& q) const {
    Eigen::Matrix3d R;
    for (int j = 0; j < 3; ++j) R.col(j) = sectionAxis(j).evaluate(q);
    return R;
}

SecondOrderField::SecondOrderField(const FiniteElementMesh& mesh,
                                   const Eigen::MatrixXd& reduction, bool secondOrder)
    : mesh_(mesh), n_(int(reduction.cols())), secondOrder_(secondOrder) {
    const int elements = mesh.getNumElements(), local = 2 * mesh.getNumDofsPerNode();
    elementReduction_.resize(elements);
    for (int e = 0; e < elements; ++e) {
        elementReduction_[e].setZero(local, n_);
        for (int i = 0; i < local; ++i) {
            const int g = mesh.getGlobalDof(e, i);
            if (g >= 0) elementReduction_[e].row(i) = reduction.row(g);
        }
    }
    atElementStart_.resize(elements + 1);
    atElementStart_[0] = {zeros3(n_), zeros3(n_)};
    if (!secondOrder_) {
        for (int e = 0; e < elements; ++e) atElementStart_[e + 1] = atElementStart_[0];
        return;
    }
    // Element by element: the axis integrand at a point needs the rotation integral up to it,
    // which starts from the element's start value.
    rotationAtGaussPoints_.resize(elements), axisAtGaussPoints_.resize(elements);
    const auto& nodes = gaussLegendre5();
    for (int e = 0; e < elements; ++e) {
        const double start = mesh.getElementStart(e), h = mesh.getElementLength(e);
        std::array<DeformationRows, 5> rows;
        for (int k = 0; k < 5; ++k) {
            rows[k] = rowsAt(start + nodes[k].xi * h);
            rotationAtGaussPoints_[e][k] = rotationIntegrand(rows[k]);
        }
        for (int k = 0; k < 5; ++k) {
            std::array<Eigen::MatrixXd, 3> rotation = atElementStart_[e].rotation;
            addIntegral(lagrangeIntegralWeights(nodes[k].xi), h, rotationAtGaussPoints_[e],
                        rotation);
            axisAtGaussPoints_[e][k] = axisIntegrand(rows[k], rotation);
        }
        atElementStart_[e + 1] = integrateWithin(e, start + h);
    }
}

DeformationRows SecondOrderField::rowsAt(double x) const {
    const int e = mesh_.findElement(x);
    return mesh_.evaluateLocal(e, x).transformed(elementReduction_[e]);
}

std::array<Eigen::MatrixXd, 3> SecondOrderField::rotationIntegrand(const DeformationRows& r) const {
    // u' theta' + 1/2 theta x theta', theta = (phi, -w', v')   (theory eq. 2.6)
    return {symmetricProduct(r.du, r.dphi) +
                0.5 * (symmetricProduct(r.dv, r.ddw) - symmetricProduct(r.dw, r.ddv)),
            -symmetricProduct(r.du, r.ddw) +
                0.5 * (symmetricProduct(r.dv, r.dphi) - symmetricProduct(r.phi, r.ddv)),
            symmetricProduct(r.du, r.ddv) +
                0.5 * (symmetricProduct(r.dw, r.dphi) - symmetricProduct(r.phi, r.ddw))};
}

std::array<Eigen::MatrixXd, 3> SecondOrderField::axisIntegrand(
    const DeformationRows& r, const std::array<Eigen::MatrixXd, 3>& rot) const {
    // u' (0, v', w') + second-order part of R b1 = (-(v'^2+w'^2)/2, rot3 - phi w'/2,
    // -rot2 + phi v'/2)   (theory eq. 2.8)
    return {-0.5 * (symmetricProduct(r.dv, r.dv) + symmetricProduct(r.dw, r.dw)),
            symmetricProduct(r.du, r.dv) + rot[2] - 0.5 * symmetricProduct(r.phi, r.dw),
            symmetricProduct(r.du, r.dw) - rot[1] + 0.5 * symmetricProduct(r.phi, r.dv)};
}

SecondOrderField::NestedIntegrals SecondOrderField::integrateWithin(int e, double x) const {
    // On an element the integrand (2.6) is a cubic and (2.8) a quartic (u, phi linear; v, w
    // cubic: theory §5.3), so their interpolants through the 5 Gauss points are exact and
    // integrate exactly: ∫[x_e, x] f = h sum_k W_k(sigma) f(xi_k), sigma = (x - x_e) / h.
    const double start = mesh_.getElementStart(e), h = mesh_.getElementLength(e);
    NestedIntegrals result = atElementStart_[e];
    if (x <= start) return result;
    const std::array<double, 5> W = lagrangeIntegralWeights((x - start) / h);
    addIntegral(W, h, rotationAtGaussPoints_[e], result.rotation);
    addIntegral(W, h, axisAtGaussPoints_[e], result.axis);
    return result;
}

SectionKinematics SecondOrderField::evaluate(double x) const {
    const DeformationRows r = rowsAt(x);
    SectionKinematics k;
    k.secondOrder = secondOrder_;
    k.axis = QuadraticVector3(n_);
    k.axis.constant = Eigen::Vector3d(x, 0, 0);
    k.axis.linear.row(0) = r.u, k.axis.linear.row(1) = r.v, k.axis.linear.row(2) = r.w;
    k.rotation = QuadraticVector3(n_);
    k.rotation.linear.row(0) = r.phi, k.rotation.linear.row(1) = -r.dw,
    k.rotation.linear.row(2) = r.dv;
    k.firstOrderRotation = k.rotation.linear;
    if (secondOrder_) {
        const NestedIntegrals nested = integrateWithin(mesh_.findElement(x), x);
        k.axis.quadratic = nested.axis;
        k.rotation.quadratic = nested.rotation;
    }
    return k;
}

}  // namespace model
}  // namespace flexbeam
