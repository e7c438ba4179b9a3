#ifndef FLEXBEAM_BEAM_SECTION_H_
#define FLEXBEAM_BEAM_SECTION_H_

/** @file
Cross-section and beam data of the reduced beam (docs/theory.md §1).

The beam axis is the material x axis b1 of the beam frame; b2 and b3 (y and z) are the principal
axes of the cross-section. The mass centroid and the shear centre of every section lie on the
axis, so that ∫ρ y dA = ∫ρ z dA = ∫ρ yz dA = 0. Shear deformation is not modelled (Euler-Bernoulli
kinematics, paper §2). */

#include <array>
#include <string>
#include <vector>

#include "flexbeam/BuildCheck.h"

namespace flexbeam {

/** Stiffness and inertia of a cross-section, all per unit length, in SI units. */
struct BeamSection {
    double axialStiffness = 0;      ///< EA [N]
    double torsionalStiffness = 0;  ///< GJ [N m^2]
    double bendingStiffness2 = 0;   ///< EI2, bending about b2 (deflection w along b3) [N m^2]
    double bendingStiffness3 = 0;   ///< EI3, bending about b3 (deflection v along b2) [N m^2]
    double massPerLength = 0;       ///< rho A [kg/m]
    double rotaryInertia2 = 0;      ///< ∫rho z^2 dA, section inertia about b2 [kg m]; may be 0
    double rotaryInertia3 = 0;      ///< ∫rho y^2 dA, section inertia about b3 [kg m]; may be 0

    /** Homogeneous solid rectangle: `width` along b2 (y), `height` along b3 (z). The torsion
    constant is Saint-Venant's series for a rectangle. */
    static BeamSection rectangle(double youngsModulus, double shearModulus, double density,
                                 double width, double height);

    /** Torsional mass moment per unit length, ∫rho (y^2 + z^2) dA. */
    double getPolarRotaryInertia() const { return rotaryInertia2 + rotaryInertia3; }

    /** Throws std::invalid_argument naming the offending member and its allowed range:
    stiffnesses and mass must be finite and > 0, rotary inertias finite and >= 0. `context`
    prefixes the message (e.g. "segment 2"). */
    void validate(const std::string& context = "BeamSection") const;
};

/** A length of beam with uniform section; a beam is a list of them (a tapered blade is a
staircase of segments). */
struct BeamSegment {
    double length = 0;  ///< [m], finite and > 0
    BeamSection section;
};

/** Structural damping of the elastic coordinates (docs/theory.md §6). */
struct BeamDamping {
    /** beta in D = beta K (stiffness proportional) [s], >= 0. */
    double stiffnessProportional = 0;
    /** zeta: each fixed-interface normal mode i gets 2 zeta omega_i (mass normalized), >= 0. */
    double modalDampingRatio = 0;
    void validate() const;
};

/** Which generalized deformations the beam has. */
enum class BeamVariant {
    Spatial,  ///< u, v, w, phi: 6 tip boundary coordinates
    Planar    ///< u, v in the b1-b2 plane: 3 tip boundary coordinates (axial, transverse, rotation)
};

/** How the beam's axial stretch is treated (docs/theory.md §9). */
enum class AxialModel {
    /** The paper's model: the axial stretch ubar is a coordinate with its own (stiff) dynamics;
    its vibration, near pi/2 sqrt(EA/m)/L, sets an explicit integrator's time step. */
    Dynamic,
    /** The same model on the subspace ubar = 0 (an inextensible axis): the axial boundary
    coordinate is held at zero and the normal modes have no axial content. The tip still
    moves along the axis by the field's foreshortening, and centrifugal stiffening is kept; only
    the axial strain (of order N/EA) is neglected. Its axial vibration leaves the state. */
    Inextensible
};

/** A fixed-interface mode's family: the part of the beam's deformation that carries most of
its kinetic energy (docs/theory.md §4.3). On a blade whose chord lies along b2, bending along
b3 is flap and bending along b2 is lag. */
enum class ModeFamily {
    Axial,      ///< u
    BendingB2,  ///< v, with its slope theta3: displacement along b2
    BendingB3,  ///< w, with its slope theta2: displacement along b3 (Spatial only)
    Torsion     ///< phi (Spatial only)
};

/** Which fixed-interface normal modes the reduction keeps. */
enum class ModeSelection {
    /** The `normalModes` lowest, whatever their family (the paper's choice). */
    Lowest,
    /** The lowest `modesPerFamily[f]` of each family f (ModeFamily order). On a flat blade the
    lowest modes are all bending along its thickness, so Lowest leaves torsion to the tip's
    boundary twist alone. */
    PerFamily,
    /** Every mode with a frequency below `frequencyCutoff`. */
    BelowFrequency
};

/** How the beam is discretized and reduced. */
struct ReductionOptions {
    /** The largest `elements`: the reduction is dense (its matrices grow as elements^2 and its
    eigensolution as elements^3), and the invariants converge long before (16-32 elements). */
    static constexpr int kMaxElements = 500;
    /** Finite elements along the beam being reduced, in [1, kMaxElements] (>= 1 per segment).
    A FlexibleBeamSeries reduces each piece with this many. */
    int elements = 8;
    int normalModes = 2;   ///< fixed-interface normal modes kept, >= 0 (ModeSelection::Lowest)
    BeamVariant variant = BeamVariant::Spatial;
    /** true: the paper's second-order field (eq. 14); false: the classical linear FFR model,
    the same equations with every second-order term of the field set to zero. */
    bool secondOrder = true;
    AxialModel axial = AxialModel::Dynamic;
    ModeSelection modeSelection = ModeSelection::Lowest;
    /** ModeSelection::PerFamily: modes of each ModeFamily, each >= 0 (axial modes are refused
    with AxialModel::Inextensible, which has none). ReducedBeam::getNumNormalModes() is their
    sum. */
    std::array<int, 4> modesPerFamily{};
    /** ModeSelection::BelowFrequency: the cut-off [rad/s], > 0. */
    double frequencyCutoff = 0;
};

/** Everything that defines a beam before reduction. */
struct BeamDefinition {
    std::vector<BeamSegment> segments;
    BeamDamping damping;

    /** A uniform beam of one segment. */
    static BeamDefinition uniform(double length, const BeamSection& section,
                                  const BeamDamping& damping = BeamDamping());
    double getLength() const;
    void validate() const;
    /** The most pieces splitIntoEqualPieces() makes (each becomes a beam: Simbody bodies and a
    reduction of its own). */
    static constexpr int kMaxPieces = 1000;
    /** `count` consecutive pieces of equal length whose segments are this beam's, cut where the
    pieces meet (for beams in series), count in [1, kMaxPieces]; damping is copied to every
    piece. */
    std::vector<BeamDefinition> splitIntoEqualPieces(int count) const;
};

}  // namespace flexbeam

#endif  // FLEXBEAM_BEAM_SECTION_H_
