#include "PlanarHigherOrderField.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "InertiaInvariants.h"

namespace flexbeam {
namespace model {
namespace {

double factorial(int k) {
    double f = 1;
    for (int i = 2; i <= k; ++i) f *= i;
    return f;
}

/** The Taylor coefficient of theta^j in cos theta (j even) or sin theta (j odd). */
double taylorCoefficient(int j) {
    const double sign = ((j % 2 == 0 ? j / 2 : (j - 1) / 2) % 2 == 0) ? 1 : -1;
    return sign / factorial(j);
}

}  // namespace

PlanarHigherOrderField::PlanarHigherOrderField(const FiniteElementMesh& mesh,
                                               const SecondOrderField& rows,
                                               const MonomialBasis& basis)
    : mesh_(mesh), rows_(rows), basis_(basis),
      withinElementRule_(gaussLegendre(basis.degree() + 1)) {
    if (mesh.getVariant() != BeamVariant::Planar || basis.degree() < 2)
        throw std::logic_error("PlanarHigherOrderField: needs a planar mesh and degree >= 2");
    const int Ns = basis.size();
    multinomial_.resize(Ns);
    for (int a = 0; a < Ns; ++a) {
        int degree = 0;
        double denominator = 1;
        for (int alpha : basis.exponents()[a]) degree += alpha, denominator *= factorial(alpha);
        monomialDegree_.push_back(degree);
        multinomial_(a) = factorial(degree) / denominator;
    }
    // u must vanish (the field assumes an inextensible axis without axial coordinates): at the
    // nodes its rows are the reduction's axial rows, and it is linear on each element.
    for (int e = 0; e < mesh.getNumElements(); ++e)
        if (!rows.rowsAt(mesh.getElementStart(e) + mesh.getElementLength(e)).u.isZero(0))
            throw std::logic_error("PlanarHigherOrderField: the reduction has axial content");
    atElementStart_.assign(1, Eigen::VectorXd::Zero(Ns));
    for (int e = 0; e < mesh.getNumElements(); ++e) {
        const double end = mesh.getElementStart(e) + mesh.getElementLength(e);
        atElementStart_.push_back(atElementStart_.back() + integrateWithin(e, end));
    }
    tip_ = compute(mesh.getLength());
}

Eigen::VectorXd PlanarHigherOrderField::powerCoefficients(const Eigen::RowVectorXd& slope) const {
    return basis_.value(slope.transpose()).cwiseProduct(multinomial_);
}

Eigen::VectorXd PlanarHigherOrderField::integrateWithin(int e, double x) const {
    const double start = mesh_.getElementStart(e), length = x - start;
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(basis_.size());
    if (length <= 0) return sum;
    // theta is a quadratic in x on an element (v is a Hermite cubic), its powers to p of degree
    // <= 2p, which p + 1 points integrate exactly.
    for (const GaussPoint& g : withinElementRule_)
        sum += (g.weight * length) * powerCoefficients(rows_.rowsAt(start + g.xi * length).dv);
    return sum;
}

PlanarHigherOrderField::Section PlanarHigherOrderField::evaluate(double x) const {
    return x == mesh_.getLength() ? tip_ : compute(x);
}

PlanarHigherOrderField::Section PlanarHigherOrderField::compute(double x) const {
    const int e = mesh_.findElement(x), n = basis_.numCoordinates(), Ns = basis_.size();
    const DeformationRows r = rows_.rowsAt(x);
    const Eigen::VectorXd integral = atElementStart_[e] + integrateWithin(e, x);
    const Eigen::VectorXd power = powerCoefficients(r.dv);
    Section section;
    section.axis.setZero(3, Ns);
    section.normal.setZero(3, Ns);
    section.axis(0, 0) = x;
    section.normal(1, 0) = 1;
    // Degree 1: the deflection v itself (int_0^x v' = v, v(0) = 0) and -theta in R b2.
    section.axis.block(1, 1, 1, n) = r.v;
    section.normal.block(0, 1, 1, n) = -r.dv;
    for (int a = 1 + n; a < Ns; ++a) {
        const int j = monomialDegree_[a];
        const double c = taylorCoefficient(j);
        if (j % 2 == 0) {  // cos: the axis' x, the normal's y
            section.axis(0, a) = c * integral(a);
            section.normal(1, a) = c * power(a);
        } else {  // sin: the axis' y, minus the normal's x
            section.axis(1, a) = c * integral(a);
            section.normal(0, a) = -c * power(a);
        }
    }
    section.angle = r.dv;
    return section;
}

double PlanarHigherOrderField::truncatedCosine(double theta) const {
    double sum = 0;
    for (int j = 0; j <= order(); j += 2) sum += taylorCoefficient(j) * std::pow(theta, j);
    return sum;
}

double PlanarHigherOrderField::truncatedSine(double theta) const {
    double sum = 0;
    for (int j = 1; j <= order(); j += 2) sum += taylorCoefficient(j) * std::pow(theta, j);
    return sum;
}

SectionPose PlanarHigherOrderField::sectionPose(double x, const Eigen::VectorXd& q) const {
    const Section k = evaluate(x);
    const double theta = k.angle.dot(q);
    const double c = truncatedCosine(theta), s = truncatedSine(theta);
    Eigen::Matrix3d R;
    R << c, -s, 0, s, c, 0, 0, 0, 1;
    return {k.axis * basis_.value(q), Eigen::Vector3d(0, 0, theta), R};
}

Eigen::Matrix<double, 6, Eigen::Dynamic> PlanarHigherOrderField::sectionPoseJacobian(
    double x, const Eigen::VectorXd& q) const {
    const Section k = evaluate(x);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, q.size());
    J.topRows<2>().setZero();
    J.row(2) = k.angle;
    J.bottomRows<3>() = basis_.timesJacobian(k.axis, q);
    return J;
}

Eigen::Vector3d PlanarHigherOrderField::materialPoint(double x, double y, double z,
                                                      const Eigen::VectorXd& q) const {
    const Section k = evaluate(x);
    return (k.axis + y * k.normal) * basis_.value(q) + Eigen::Vector3d(0, 0, z);
}

Eigen::Matrix<double, 3, Eigen::Dynamic> PlanarHigherOrderField::axisCoefficients(double x) const {
    return evaluate(x).axis;
}

Eigen::VectorXd PlanarHigherOrderField::tipPose(const Eigen::VectorXd& q) const {
    const double L = mesh_.getLength();
    const SectionPose tip = sectionPose(L, q);
    return Eigen::Vector3d(tip.position(0) - L, tip.position(1), tip.rotationVector(2));
}

Eigen::MatrixXd PlanarHigherOrderField::tipPoseJacobian(const Eigen::VectorXd& q) const {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> section =
        sectionPoseJacobian(mesh_.getLength(), q);
    Eigen::MatrixXd J(3, q.size());
    J << section.middleRows<2>(3), section.row(2);  // the rows of (t1, t2, vartheta3)
    return J;
}

InertiaInvariants PlanarHigherOrderField::computeInvariants() const {
    return computeInertiaInvariants(mesh_, *this, basis_);
}

std::vector<GaussPoint> PlanarHigherOrderField::loadRule() const {
    return gaussLegendre(std::max(5, order() + 2));
}

}  // namespace model
}  // namespace flexbeam
