#ifndef FLEXBEAM_BEAM_SECTION_H_
#define FLEXBEAM_BEAM_SECTION_H_

/** @file
Cross-section and beam data of the reduced beam (docs/theory.md §1, §10).

The beam axis is the material x axis b1 of the beam frame; b2 and b3 (y and z) are the
reference axes of the cross-section. A section's principal axes p2, p3 are b2, b3 turned by its
structural twist about b1; its mass centroid may sit off the axis. The shear centre and the
tension centre lie on the axis. Shear deformation is not modelled (Euler-Bernoulli kinematics,
paper §2). */

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flexbeam/BuildCheck.h"

namespace flexbeam {

/** Stiffness and inertia of a cross-section, all per unit length, in SI units. */
struct BeamSection {
    double axialStiffness = 0;      ///< EA [N]
    double torsionalStiffness = 0;  ///< GJ [N m^2]
    double bendingStiffness2 = 0;   ///< EI2, bending about p2 (deflection along p3) [N m^2]
    double bendingStiffness3 = 0;   ///< EI3, bending about p3 (deflection along p2) [N m^2]
    double massPerLength = 0;       ///< rho A [kg/m]
    /** ∫rho zeta^2 dA: inertia about p2 through the mass centroid [kg m]; may be 0. */
    double rotaryInertia2 = 0;
    /** ∫rho eta^2 dA: inertia about p3 through the mass centroid [kg m]; may be 0. */
    double rotaryInertia3 = 0;
    /** Structural twist: the angle from b2 to p2 about b1 [rad], within +-kMaxTwist. With 0
    (the default) the principal axes are b2, b3. */
    double twist = 0;
    /** The mass centroid's offset from the axis along p2 and p3 [m] (0: on the axis). */
    double centroidOffset2 = 0;
    double centroidOffset3 = 0;

    static constexpr double kMaxTwist = 100;  ///< [rad]: beyond it a value is a unit mistake

    /** Homogeneous solid rectangle: `width` along p2 (y), `height` along p3 (z). The torsion
    constant is Saint-Venant's series for a rectangle. */
    static BeamSection rectangle(double youngsModulus, double shearModulus, double density,
                                 double width, double height);

    /** Torsional mass moment per unit length about the centroid, ∫rho (eta^2 + zeta^2) dA. */
    double getPolarRotaryInertia() const { return rotaryInertia2 + rotaryInertia3; }

    /** Throws std::invalid_argument naming the offending member and its allowed range:
    stiffnesses and mass must be finite and > 0, rotary inertias finite and >= 0, twist and
    offsets finite. `context` prefixes the message (e.g. "segment 2"). */
    void validate(const std::string& context = "BeamSection") const;
    /** Throws std::invalid_argument unless both centroid offsets are within +-beamLength: a
    mass centroid farther off the axis than the beam is long is a unit mistake (the
    frequencies collapse as 1/offset). fromStations and the station table apply it;
    BeamDefinition::validate, whose definition may be a piece of a beam in series, allows
    BeamDefinition::kMaxPieces times its length. */
    void validateCentroidOffsets(const std::string& context, double beamLength) const;

    /** Every property (stiffnesses, inertias, twist, offsets) of a + t (b - a). */
    static BeamSection interpolate(const BeamSection& a, const BeamSection& b, double t);
};

/** A length of beam whose properties are uniform (`section`) or vary linearly from `section`
at its start to `endSection` at its end (taper, pretwist; every property, twist and offsets
included). */
struct BeamSegment {
    double length = 0;  ///< [m], finite and > 0
    BeamSection section;
    std::optional<BeamSection> endSection = std::nullopt;

    /** The section at distance s in [0, length] from the segment's start. */
    BeamSection sectionAt(double s) const;
    /** d/dx of every property (zero for a uniform segment), as a BeamSection of rates. */
    BeamSection sectionRate() const;
};

/** A blade station: the section at distance x from the root. */
struct BeamStation {
    double x = 0;  ///< [m]
    BeamSection section;
};

/** Structural damping of the elastic coordinates (docs/theory.md §6). */
struct BeamDamping {
    /** beta in D = beta K (stiffness proportional) [s], >= 0. */
    double stiffnessProportional = 0;
    /** zeta: each normal coordinate i gets 2 zeta omega_i (mass normalized), >= 0: Craig-Bampton's
    fixed-interface modes, or the free-tip basis's (which then depends on that basis, docs/theory.md
    §11.2). */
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

/** The subspace the beam's deformation is reduced to (docs/theory.md §4, §11, §12). The first
two keep the tip node's coordinates as the first reduced coordinates, so the tip body, the tip
map and every interface work the same way; they differ in what the remaining `normalModes`
span. The third has no tip coordinates, and a FlexibleBeam reduced in it has no tip body. */
enum class ReductionBasis {
    /** The paper's: static constraint modes of the tip coordinates plus the lowest
    fixed-interface modes (tip clamped). Tip forces and moments are represented exactly, which
    beams in series and anything joined to the tip need; its highest frequency lies well above
    the beam's (the constraint modes are stiff), and an explicit integrator's step follows it. */
    CraigBampton,
    /** The lowest bending modes of the beam with its tip free (cantilever modes), the axial
    and torsional tip coordinates by their static shapes; `normalModes` bending modes beyond the
    two per bending plane that the tip's displacement and slope take. Its bending frequencies
    are the beam's own: on the inextensible spin-up beam the highest is 0.46-0.53 of
    Craig-Bampton's with 1-3 normal modes (0.63 with none), and RK Merson takes fewer steps
    (with 2 modes a median 825 against 1899 over 31 accuracies around 1e-6). Where the axial
    (AxialModel::Dynamic) or torsional vibration is the fastest, that static shape's is the
    same in both bases. A tip moment is not represented exactly (its
    rotation is about 10 % short: a free tip has no curvature): for a beam whose tip carries no
    joint, body or load that bends it (a FlexibleBeam warns once, at realizeTopology, when a
    body is mobilized from its tip body or a Constraint acts on it). FlexibleBeamSeries uses it
    on the last beam only.
    ModeSelection::Lowest only. */
    FreeTipModes,
    /** The `normalModes` (>= 1) lowest modes of the beam with its tip free, of every family, or
    as ModeSelection chooses them, and nothing else: the classical floating-frame model of a
    free appendage. No coordinate is the tip's, so a FlexibleBeam reduced in it has no tip
    body: nothing can be joined to its tip, and in a FlexibleBeamSeries it can be the last beam
    only. Its fastest vibration is its highest mode kept, which the tip bases cannot go below
    (they hold two bending shapes per plane; on a flat blade the stiff plane's second is far
    above the soft plane's first ones). Planar and inextensible, `normalModes` = m spans the
    same subspace as FreeTipModes with m - 2, so the dynamics are the same. */
    CantileverModes
};

/** How the beam is discretized and reduced. */
struct ReductionOptions {
    /** The largest `elements`: the reduction is dense (its matrices grow as elements^2 and its
    eigensolution as elements^3), and the invariants converge long before (16-32 elements). */
    static constexpr int kMaxElements = 500;
    /** Finite elements along the beam being reduced, in [1, kMaxElements] (>= 1 per segment).
    A FlexibleBeamSeries reduces each piece with this many. */
    int elements = 8;
    /** Normal modes kept beyond the tip's coordinates, >= 0 (ModeSelection::Lowest): fixed-
    interface modes, or with ReductionBasis::FreeTipModes the further bending modes; with
    ReductionBasis::CantileverModes the beam's only coordinates, >= 1. */
    int normalModes = 2;
    BeamVariant variant = BeamVariant::Spatial;
    /** true: the paper's second-order field (eq. 14); false: the classical linear FFR model,
    the same equations with every second-order term of the field set to zero. */
    bool secondOrder = true;
    /** The largest fieldOrder. */
    static constexpr int kMaxFieldOrder = 5;
    /** The field's order in the section angle, in [2, kMaxFieldOrder]: 2 is the paper's
    second-order field. Orders 3 to 5 carry the planar inextensible beam's exact kinematics
    (r_a' = (cos theta, sin theta), theta = v') to that order (docs/theory.md §14), so that
    one beam stays accurate at larger rotations: on the spin-up benchmark one beam's error
    falls from 0.49 % to about 0.03 % (order 3) and 0.005 % (order 4). Above 2 it needs
    BeamVariant::Planar, AxialModel::Inextensible, ReductionBasis::CantileverModes and
    secondOrder, and a FlexibleBeamSeries of one beam. The evaluation's inertia products grow
    with the monomials of that degree (for 3 modes 10, 20, 35 and 56 at orders 2 to 5). */
    int fieldOrder = 2;
    AxialModel axial = AxialModel::Dynamic;
    ModeSelection modeSelection = ModeSelection::Lowest;
    ReductionBasis basis = ReductionBasis::CraigBampton;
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
    /** A blade from stations: x strictly increasing from 0 (the root) to the tip, at least two,
    properties varying linearly between consecutive stations, centroid offsets within +-the
    length (the last x). Throws std::invalid_argument naming the station and the property.
    A station closer than a tenth of an element's length to the previous one (or to the tip)
    gets no node of the reduction's mesh: the element across it integrates both sides. */
    static BeamDefinition fromStations(const std::vector<BeamStation>& stations,
                                       const BeamDamping& damping = BeamDamping());
    /** Stations from a plain CSV table (flexbeam/BeamStationTable.h). */
    static BeamDefinition fromStationTable(const std::string& path,
                                           const BeamDamping& damping = BeamDamping());
    double getLength() const;
    /** The section at x in [0, getLength()] (at a segment boundary, the next segment's). */
    BeamSection sectionAt(double x) const;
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
