#ifndef FLEXBEAM_EXAMPLES_PRINCETON_H_
#define FLEXBEAM_EXAMPLES_PRINCETON_H_

/** @file
The Princeton beam experiment (paper §3.2, Table 1; docs/simbody.md §5): a cantilever whose root is
rotated about the beam axis by theta, under a dead vertical tip load. At theta = 0 the load
acts along the chord (strong bending, EI = 36.28 N m^2), at 90 deg along the thickness (weak,
EI = 2.429 N m^2). Loads 4.448, 8.896 and 13.345 N (the paper's Table 1 prints kN, a typo).
Each case is a static equilibrium solved by Newton on the total potential energy. */

#include "flexbeam/BeamSection.h"
#include "flexbeam/ReductionOptions.h"

namespace flexbeam {
namespace examples {

struct PrincetonTip {
    double flap;      ///< tip displacement along the thickness b3, clamp frame [m]
    double lag;       ///< along the chord b2 [m]
    double axial;     ///< along the axis b1 [m]
    double twistDeg;  ///< tip section rotation about the beam axis [deg]
    double residual;  ///< largest generalized force left [N or N m]
    bool converged, withinValidityRange;
};

/** One case: tip `load` [N], root angle `thetaDeg`, `beams` in series with `modes` each;
generalized forces solved below `forceTolerance`. The example uses the dynamic axial model
(the inextensible axis pays off in dynamics only); `axial` lets a test solve the other. */
PrincetonTip solvePrinceton(double load, double thetaDeg, int beams, int modes,
                            double forceTolerance = 1e-6,
                            flexbeam::AxialModel axial = flexbeam::AxialModel::Dynamic);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_PRINCETON_H_
