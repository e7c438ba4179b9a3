#ifndef FLEXBEAM_MODEL_SECOND_ORDER_FIELD_H_
#define FLEXBEAM_MODEL_SECOND_ORDER_FIELD_H_

/** @file
The displacement field of the beam to second order in the reduced coordinates (paper eq.
14-15, 28-35; docs/theory.md §2 and §5).

A section at x is carried to its deformed place by the axis displacement u_a(x) and the section
rotation R(x). Both follow from the generalized deformations by integrating the geometrically
exact Euler-Bernoulli kinematics (curvatures per unit deformed length, the paper's convention)
  r_a' = (1 + u') R b1,     R' = (1 + u') R k~,   k = (phi', -w'', v''),
and expanding to second order:
  theta      = (phi, -w', v')                                     (first-order rotation)
  vartheta   = theta + ∫[u' theta' + 1/2 theta x theta'] dx       (rotation vector)
  R          = I + vartheta~ + 1/2 theta~ theta~                  (direction cosines)
  u_a        = (u, v, w) + ∫[u' (0, v', w') + (R b1)_2nd] dx
The point (x, y, z) of the section then moves to  r = (x,0,0) + u_a + y R b2 + z R b3,
which expands to eq. 28-30 of the paper (with the sign of the y-bracket integrand of eq. 28 and
eq. 33 corrected: theory §2.4). With `secondOrder = false` every quadratic term is dropped and
R = I + theta~ (the linear FFR field S q). */

#include <Eigen/Dense>
#include <vector>

#include "FiniteElementMesh.h"
#include "QuadraticPolynomial.h"

namespace flexbeam {
namespace model {

/** The deformed section at x as polynomials in qbar. */
struct SectionKinematics {
    QuadraticVector3 axis;      ///< (x, 0, 0) + u_a: deformed axis point in the beam frame
    QuadraticVector3 rotation;  ///< vartheta: rotation vector of the section
    Eigen::Matrix<double, 3, Eigen::Dynamic> firstOrderRotation;  ///< theta rows
    bool secondOrder = true;

    /** R b_j (column j of the second-order direction cosines) as a polynomial. */
    QuadraticVector3 sectionAxis(int j) const;
    /** Place of the material point (x, y, z) of this section: axis + y R b2 + z R b3. */
    QuadraticVector3 materialPoint(double y, double z) const;
    /** Direction cosines R(q) (second order; not exactly orthogonal). */
    Eigen::Matrix3d directionCosines(const Eigen::VectorXd& q) const;
};

class SecondOrderField {
public:
    /** `reduction`: FE free coordinates = reduction * qbar. */
    SecondOrderField(const FiniteElementMesh& mesh, const Eigen::MatrixXd& reduction,
                     bool secondOrder);

    int size() const { return n_; }
    bool isSecondOrder() const { return secondOrder_; }
    /** Generalized deformations and derivatives at x as rows over qbar. */
    DeformationRows rowsAt(double x) const;
    /** The section at x in [0, L]. */
    SectionKinematics evaluate(double x) const;

private:
    struct NestedIntegrals {  // quadratic coefficients at one x
        std::array<Eigen::MatrixXd, 3> rotation;  // ∫[u' theta' + 1/2 theta x theta']
        std::array<Eigen::MatrixXd, 3> axis;      // ∫[u' (0,v',w') + (R b1)_2nd]
    };
    std::array<Eigen::MatrixXd, 3> rotationIntegrand(const DeformationRows& r) const;
    std::array<Eigen::MatrixXd, 3> axisIntegrand(const DeformationRows& r,
                                                 const std::array<Eigen::MatrixXd, 3>& rot) const;
    /** Integrals from the start of element e to x, added to their values at the start: from
    the integrands' values at the element's Gauss points (docs/theory.md §5.3). */
    NestedIntegrals integrateWithin(int e, double x) const;

    const FiniteElementMesh& mesh_;
    int n_;
    bool secondOrder_;
    std::vector<Eigen::MatrixXd> elementReduction_;  // per element: local dofs x n
    std::vector<NestedIntegrals> atElementStart_;
    /** An integrand's three coefficient matrices at an element's 5 Gauss points. */
    using GaussPointValues = std::array<std::array<Eigen::MatrixXd, 3>, 5>;
    /** Per element, the rotation integrand (2.6), a cubic in x, and the axis integrand (2.8), a
    quartic, at its Gauss points: each one's interpolant through them is exact and gives its
    integral to any point of the element. */
    std::vector<GaussPointValues> rotationAtGaussPoints_, axisAtGaussPoints_;
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_SECOND_ORDER_FIELD_H_
