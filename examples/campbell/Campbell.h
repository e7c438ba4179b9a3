#ifndef FLEXBEAM_EXAMPLES_CAMPBELL_H_
#define FLEXBEAM_EXAMPLES_CAMPBELL_H_

/** @file
Campbell diagram of a uniform rotating cantilever from the library's linearization
(flexbeam/Linearization.h): one spatial beam (or N in series) clamped to a hub spinning at
constant Omega about b3, normal to the beam, with zero hub radius. For each speed the whole
Simbody system is brought to its steady state and linearized; every vibration mode is labelled
flap (bending along b3, out of the plane of rotation), lag (along b2, in it), torsion or axial
from its deflected shape (FlexibleBeam::calcModeFamilyEnergies). Speeds run in parallel, one
System per thread (flexbeam/ParallelSweep.h).

The unit beam: EI = rho A = L = 1 in both bending planes, so lambda = omega / sqrt(EI /
(rho A L^4)) = omega and delta = Omega, as in the references (Wright et al. 1982). Its section
is a thin one: rotary inertias rho I2 = 1e-6 (flap) and rho I3 = 1e-5 (lag), EA = EI / r3^2 =
1e5 from the same radius of gyration, and GJ = 4e-3, which puts the first torsion frequency at
lambda = 30 on the diagram. The different rotary inertias also split flap from lag at rest
(relative 1e-5), so the families are told apart there by their shapes too. */

#include <vector>

#include "flexbeam/BeamSection.h"
#include "flexbeam/ReductionOptions.h"

namespace flexbeam {
namespace examples {

struct CampbellOptions {
    int beams = 1;          ///< in series, >= 1
    int bendingModes = 4;   ///< fixed-interface normal modes per bending family per beam, >= 2
    int torsionModes = 4;   ///< per beam, >= 0 (2: the first torsion frequency 0.14 % high, 4: 0.05 %)
    int elements = 16;      ///< finite elements per beam used to build its invariants, >= 2
    /** The references assume an inextensible blade; Dynamic keeps the axial vibration, and
    the centrifugal stretch and the Coriolis coupling to it then lower lag by 0.7 % and flap
    by 0.1 % at delta = 12 (`campbell --axial dynamic`). */
    AxialModel axial = AxialModel::Inextensible;
    int threads = 0;        ///< for a sweep: 0 = every core, 1 = sequential
    void validate() const;  ///< throws std::invalid_argument naming the bad option
};

/** The unit beam's section (file comment). */
BeamSection campbellSection();

/** The circular frequencies [rad/s] of the vibration modes at one speed, by family, each
ascending. */
struct CampbellPoint {
    double spin = 0;
    std::vector<double> flap, lag, torsion, axial;
};

CampbellPoint calcCampbellPoint(double spin, const CampbellOptions& options);
/** calcCampbellPoint at every speed, in parallel (options.threads). */
std::vector<CampbellPoint> calcCampbellDiagram(const std::vector<double>& spins,
                                               const CampbellOptions& options);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_CAMPBELL_H_
