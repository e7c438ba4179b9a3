#ifndef FLEXBEAM_EXAMPLES_CAMPBELL_H_
#define FLEXBEAM_EXAMPLES_CAMPBELL_H_

/** @file
Campbell diagram of a uniform rotating cantilever: the root is clamped to a
hub spinning at constant Omega about b3, normal to the beam, with zero hub radius. The Simbody
system (hub on a Pin with Motion::Steady, N FlexibleBeams in series) is linearized about its
steady spinning state, and the natural frequencies are the imaginary parts of the eigenvalues
of the state-space Jacobian.

Why through Simbody rather than the reduced model alone: beams in series are coupled by
Simbody's tip bodies, so the series has no model-only form; linearizing the whole system also
checks the element's coupling (its q = 0 linearization carries the centrifugal stiffening).

Units: a unit beam, EI = rho A = L = 1, so lambda = omega / sqrt(EI / (rho A L^4)) = omega and
delta = Omega. Flap (out of the rotation plane, w along b3) uses the spatial beam made stiff in
the plane (EI3 = 1e4), lag (in the plane, v, with the axial u it couples to by Coriolis) the
planar beam: the two families then never mix through the Omega = 0 degeneracy. */

#include <string>
#include <vector>

#include "flexbeam/BeamSection.h"

namespace flexbeam {
namespace examples {

enum class CampbellDirection { Flap, Lag };

struct CampbellOptions {
    int beams = 1;      ///< in series, >= 1
    int modes = 4;      ///< fixed-interface normal modes per beam, >= 2
    int elements = 16;  ///< finite elements per beam used to build its invariants, >= 2
    /** The references assume an inextensible blade; Dynamic keeps the (very stiff) axial
    vibration in the linearization. */
    AxialModel axial = AxialModel::Inextensible;
    void validate() const;  ///< throws std::invalid_argument naming the bad option
};

/** Circular frequencies [rad/s] of the unit beam spinning at `spin` rad/s, ascending; the
lowest ones are the `direction` family. */
std::vector<double> calcCampbellFrequencies(CampbellDirection direction, double spin,
                                            const CampbellOptions& options);

const char* toString(CampbellDirection direction);  ///< "flap" or "lag"

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_CAMPBELL_H_
