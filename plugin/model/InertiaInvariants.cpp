#include "InertiaInvariants.h"

#include "GaussQuadrature.h"
#include "ReferenceSection.h"

#include <vector>

namespace flexbeam {
namespace model {

namespace {

/** A section's field r = a + y b + z c as coefficient matrices: axis a, b = R b2, c = R b3. */
struct SectionCoefficients {
    Eigen::Matrix<double, 3, Eigen::Dynamic> a, b, c;
};

/** The invariants by the Gauss rule `rule` on every element, the field's coefficients at x
from `sample` (theory §5.3), then the combinations the evaluation contracts. */
template <class Rule, class Sample>
InertiaInvariants integrateInvariants(const FiniteElementMesh& mesh, int Ns, const Rule& rule,
                                      const Sample& sample) {
    InertiaInvariants inv;
    inv.firstMoment.setZero(3, Ns);
    for (auto& row : inv.secondMoment)
        for (Eigen::MatrixXd& P : row) P.setZero(Ns, Ns);

    // P_ij += weight X_i^T Y_j, written into P_ij directly (noalias: no N_s x N_s temporary).
    // A row that is exactly zero (a planar beam's out-of-plane axis components, the section
    // normal's in-plane ones) adds exact zeros, so its products are skipped: the sums are the
    // same to the bit (for finite entries), and a planar beam needs about a third of the outer
    // products.
    const auto addOuter = [&](const Eigen::Matrix<double, 3, Eigen::Dynamic>& X,
                              const Eigen::Matrix<double, 3, Eigen::Dynamic>& Y, double weight) {
        if (weight == 0) return;
        for (int i = 0; i < 3; ++i) {
            if (X.row(i).isZero(0)) continue;
            for (int j = 0; j < 3; ++j)
                if (!Y.row(j).isZero(0))
                    inv.secondMoment[i][j].noalias() += weight * X.row(i).transpose() * Y.row(j);
        }
    };
    // The rule on each part of an element in one segment (the whole element unless it took a
    // sliver segment): the section is smooth there.
    for (int e = 0; e < mesh.getNumElements(); ++e) {
        for (const SectionPoint& p : mesh.sectionQuadrature(e, rule)) {
            const double dx = p.weight, x = p.x;
            const ReferenceSection s = toReferenceAxes(mesh.sectionAt(p));
            // r = a + y b + z c: axis a, b = R b2, c = R b3 (theory §5.1), integrated over the
            // section with its moments about the axis (theory §10.3).
            const SectionCoefficients k = sample(x);
            const auto& a = k.a;
            const auto& b = k.b;
            const auto& c = k.c;
            inv.mass += dx * s.massPerLength;
            inv.firstMoment += dx * (s.massPerLength * a + s.firstMomentY * b + s.firstMomentZ * c);
            // ∫rho r r^T dA = m a a^T + S_y (a b^T + b a^T) + S_z (a c^T + c a^T)
            //                + I_yy b b^T + I_zz c c^T + I_yz (b c^T + c b^T).
            addOuter(a, a, dx * s.massPerLength);
            addOuter(a, b, dx * s.firstMomentY), addOuter(b, a, dx * s.firstMomentY);
            addOuter(a, c, dx * s.firstMomentZ), addOuter(c, a, dx * s.firstMomentZ);
            addOuter(b, b, dx * s.secondMomentYY);
            addOuter(c, c, dx * s.secondMomentZZ);
            addOuter(b, c, dx * s.secondMomentYZ), addOuter(c, b, dx * s.secondMomentYZ);
        }
    }
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) inv.secondMomentIsZero[a][b] = inv.secondMoment[a][b].isZero(0);
    const auto& P = inv.secondMoment;
    inv.secondMomentTrace = P[0][0] + P[1][1] + P[2][2];
    std::array<Eigen::MatrixXd, 3> cross;  // C_i
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, l = (i + 2) % 3;
        cross[i] = P[l][j] - P[j][l];
        inv.secondMomentCrossIsZero[i] = cross[i].isZero(0);
    }
    // Stack the nonzero matrices; a zero one gets the index just past the last block.
    const auto stack = [Ns](const std::vector<const Eigen::MatrixXd*>& blocks,
                            Eigen::MatrixXd& stacked) {
        stacked.resize(Eigen::Index(blocks.size()) * Ns, Ns);
        for (std::size_t b = 0; b < blocks.size(); ++b)
            stacked.middleRows(Eigen::Index(b) * Ns, Ns) = *blocks[b];
    };
    std::vector<const Eigen::MatrixXd*> moments, crosses;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (!inv.secondMomentIsZero[i][j]) moments.push_back(&P[i][j]);
    for (int i = 0; i < 3; ++i)
        if (!inv.secondMomentCrossIsZero[i]) crosses.push_back(&cross[i]);
    stack(moments, inv.stackedSecondMoments);
    stack(crosses, inv.stackedCrossMoments);
    int next = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            inv.stackedSecondMoment[i][j] = inv.secondMomentIsZero[i][j] ? int(moments.size()) : next++;
    next = 0;
    for (int i = 0; i < 3; ++i)
        inv.stackedCross[i] = inv.secondMomentCrossIsZero[i] ? int(crosses.size()) : next++;
    return inv;
}

}  // namespace

InertiaInvariants computeInertiaInvariants(const FiniteElementMesh& mesh,
                                           const SecondOrderField& field,
                                           const MonomialBasis& basis) {
    // Degree 10 integrands: the square of the field's quadratic part.
    return integrateInvariants(mesh, basis.size(), gaussLegendre6(), [&](double x) {
        const SectionKinematics k = field.evaluate(x);
        return SectionCoefficients{basis.coefficients(k.axis),
                                   basis.coefficients(k.sectionAxis(1)),
                                   basis.coefficients(k.sectionAxis(2))};
    });
}

InertiaInvariants computeInertiaInvariants(const FiniteElementMesh& mesh,
                                           const PlanarHigherOrderField& field,
                                           const MonomialBasis& basis) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> outOfPlane = Eigen::MatrixXd::Zero(3, basis.size());
    outOfPlane(2, 0) = 1;  // R b3 = b3
    return integrateInvariants(mesh, basis.size(), gaussLegendre(field.invariantGaussPoints()),
                               [&](double x) {
                                   const PlanarHigherOrderField::Section k = field.evaluate(x);
                                   return SectionCoefficients{k.axis, k.normal, outOfPlane};
                               });
}

}  // namespace model
}  // namespace flexbeam
