#ifndef FLEXBEAM_MODEL_PLANAR_HIGHER_ORDER_FIELD_H_
#define FLEXBEAM_MODEL_PLANAR_HIGHER_ORDER_FIELD_H_

/** @file
The planar inextensible beam's field to order p >= 2 in its section angle (docs/theory.md §14):
with theta = v' (the planar rotation vartheta3, linear in qbar) and u = 0 on the whole span,

    r_a = (x + int_0^x c_p(theta), int_0^x s_p(theta), 0),
    R b2 = (-s_p(theta), 1 + c_p(theta), 0),

c_p and s_p being cos theta - 1 and sin theta to order p. Order 2 is the second-order field of
§2 on that subspace; each order adds the next Taylor term. Every entry is a polynomial of degree
<= p in qbar, hence linear in the monomials of a MonomialBasis of degree p: the field is given
as its coefficient matrices Phi (3 x N_s) at x, which is all the invariants (§5) and the run-time
evaluation need. For a beam reduced without axial content (ReductionBasis::CantileverModes with
AxialModel::Inextensible): the constructor checks that u vanishes. */

#include <Eigen/Dense>
#include <vector>

#include "FieldKinematics.h"
#include "GaussQuadrature.h"
#include "MonomialBasis.h"
#include "SecondOrderField.h"

namespace flexbeam {
namespace model {

class PlanarHigherOrderField final : public FieldKinematics {
public:
    /** The field of order basis.degree() (>= 2) over `rows`' reduced coordinates (its rows of v
    and v' only: SecondOrderField::rowsAt). Throws std::logic_error if rows' u is not zero on
    the mesh or the mesh is not planar. */
    PlanarHigherOrderField(const FiniteElementMesh& mesh, const SecondOrderField& rows,
                           const MonomialBasis& basis);

    int order() const { return basis_.degree(); }

    /** The section at x in [0, L]: its axis point r_a = axis s(q), its axes R b2 = normal s(q)
    and R b3 = b3 (constant), and its angle theta = angle q (the rotation vector's third
    component, exactly linear). */
    struct Section {
        Eigen::Matrix<double, 3, Eigen::Dynamic> axis, normal;
        Eigen::RowVectorXd angle;
    };
    Section evaluate(double x) const;
    /** cos theta and sin theta to order p: the direction cosines' entries. */
    double truncatedCosine(double theta) const;
    double truncatedSine(double theta) const;
    /** Gauss points per element that integrate the invariants' integrands exactly on a
    uniform segment (degree 4p + 2: the axis' entries have degree 2p + 1 in x). */
    int invariantGaussPoints() const { return 2 * order() + 2; }

    /** FieldKinematics: the section's angle theta = angle q is its rotation vector's third
    component; its direction cosines are cos and sin of theta to order p; the tip pose is the
    planar (t1, t2, vartheta3), t the tip's displacement from its undeformed place (L, 0). */
    SectionPose sectionPose(double x, const Eigen::VectorXd& q) const override;
    Eigen::Matrix<double, 6, Eigen::Dynamic> sectionPoseJacobian(
        double x, const Eigen::VectorXd& q) const override;
    Eigen::Vector3d materialPoint(double x, double y, double z,
                                  const Eigen::VectorXd& q) const override;
    Eigen::Matrix<double, 3, Eigen::Dynamic> axisCoefficients(double x) const override;
    Eigen::VectorXd tipPose(const Eigen::VectorXd& q) const override;
    Eigen::MatrixXd tipPoseJacobian(const Eigen::VectorXd& q) const override;
    InertiaInvariants computeInvariants() const override;
    /** max(5, p + 2) points: exact for loads of degree 2 against the axis (degree 2p + 1). */
    std::vector<GaussPoint> loadRule() const override;

private:
    /** multinomial(alpha) prod_i psi_i^alpha_i for each monomial: the coefficients of
    theta^|alpha| = (psi . q)^|alpha|, psi = the rows of v' at x. */
    Eigen::VectorXd powerCoefficients(const Eigen::RowVectorXd& slope) const;
    /** int_{x_e}^{x} of powerCoefficients, inside element e (exact: a polynomial of degree
    2p in x). */
    Eigen::VectorXd integrateWithin(int e, double x) const;

    Section compute(double x) const;

    const FiniteElementMesh& mesh_;
    const SecondOrderField& rows_;
    const MonomialBasis& basis_;
    std::vector<GaussPoint> withinElementRule_;  // p + 1 points
    Eigen::VectorXd multinomial_;           // |alpha|! / prod alpha_i!
    std::vector<int> monomialDegree_;       // |alpha|
    std::vector<Eigen::VectorXd> atElementStart_;  // int_0^{x_e} powerCoefficients
    Section tip_;  // at x = L, which every observation of the tip asks for
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_PLANAR_HIGHER_ORDER_FIELD_H_
