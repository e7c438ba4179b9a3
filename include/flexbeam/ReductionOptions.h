#ifndef FLEXBEAM_REDUCTION_OPTIONS_H_
#define FLEXBEAM_REDUCTION_OPTIONS_H_

/** @file
How a beam is discretized and reduced (docs/options.md): one struct, ReductionOptions, whose
defaults are the recommended model, and one place, ReductionOptions::validate(), that holds
every rule of which options combine.

A default-constructed ReductionOptions gives the fastest model that keeps the documented
accuracy for the way the beam is attached (docs/options.md §2):

  | what the tip carries (`tip`)  | basis            | field order      | normal modes            |
  |-------------------------------|------------------|------------------|-------------------------|
  | None, Planar                  | CantileverModes  | 3                | 2 lowest                |
  | None, Spatial                 | CantileverModes  | 2                | 3 lowest bending + the  |
  |                               |                  |                  | tip torque's twist shape|
  | Body (anything joined to it)  | CraigBampton     | 2                | 2 lowest                |

always with an inextensible axis. A FlexibleBeamSeries of more than one beam uses field order
2 and Craig-Bampton on every beam but the last. ReducedBeam::getOptions() returns the options
with every Automatic choice replaced by what it resolved to.

The legal combinations (validate() refuses the others, naming the fields and the fix):

  | basis           | tip body | fieldOrder           | modeSelection          | axial      |
  |-----------------|----------|----------------------|------------------------|------------|
  | CraigBampton    | yes      | 1, 2                 | any                    | any        |
  | FreeTipModes    | yes      | 1, 2                 | Lowest (or Automatic)  | any        |
  | CantileverModes | no       | 1, 2; 3-5 if Planar, | any                    | any; 3-5   |
  |                 |          | Inextensible, 1 beam |                        | need Inext.|

plus: `modesPerFamily` only with PerFamily (no Axial count with an inextensible axis, no
BendingB3 or Torsion count on a planar beam), `frequencyCutoff` only with BelowFrequency,
`normalModes` with PerFamily or BelowFrequency only if Automatic (or, for PerFamily, equal to
the counts' sum), `tip = Body` never with CantileverModes. How many modes a given mesh holds is
checked by the reduction itself, which names the count available.

The paper's model (Craig-Bampton, dynamic axis, second order, the 2 lowest modes) is
ReductionOptions::paper(); the classical linear floating-frame model is paper() with
fieldOrder = 1. */

#include <array>
#include <string>

namespace flexbeam {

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
    the axial strain (of order N/EA) is neglected. Its axial vibration leaves the state. The
    default. */
    Inextensible
};

/** A mode's family: the part of the beam's deformation that carries most of its kinetic energy
(docs/theory.md §4.3). On a blade whose chord lies along b2, bending along b3 is flap and
bending along b2 is lag. */
enum class ModeFamily {
    Axial,      ///< u
    BendingB2,  ///< v, with its slope theta3: displacement along b2
    BendingB3,  ///< w, with its slope theta2: displacement along b3 (Spatial only)
    Torsion     ///< phi (Spatial only)
};

/** Which normal modes the reduction keeps. */
enum class ModeSelection {
    /** The recommended set (the default): the `normalModes` lowest, except for a spatial beam
    in cantilever modes, which keeps the `normalModes` lowest bending modes (either plane) and,
    for its torsion, the static twist shape of a torque at its tip (the tip coordinate's shape in
    the tip bases). That shape gives the tip the exact quasi-static twist of the discretized beam
    under any distributed torque (Maxwell-Betti, docs/options.md §2), where a cantilever torsion
    mode misses it; its frequency is about 10 % above the first torsion mode's. A section without
    polar inertia gets no torsion shape. */
    Automatic,
    /** The `normalModes` lowest, whatever their family (the paper's choice). */
    Lowest,
    /** The lowest `modesPerFamily[f]` of each family f (ModeFamily order). On a flat blade the
    lowest modes are all bending along its thickness, so Lowest leaves torsion to the tip's
    boundary twist alone. */
    PerFamily,
    /** Every mode with a frequency below `frequencyCutoff`. */
    BelowFrequency
};

/** The subspace the beam's deformation is reduced to (docs/theory.md §4, §11, §12). The two
tip bases keep the tip node's coordinates as the first reduced coordinates, so the beam has a
tip body and every interface works the same way; they differ in what the remaining
`normalModes` span. CantileverModes has no tip coordinates and no tip body. */
enum class ReductionBasis {
    /** The default: CantileverModes when nothing is joined to the tip (`tip` = None),
    CraigBampton when the tip carries a body (`tip` = Body). */
    Automatic,
    /** The paper's: static constraint modes of the tip coordinates plus the lowest
    fixed-interface modes (tip clamped). Tip forces and moments are represented exactly, which
    beams in series and anything joined to the tip need; its highest frequency lies well above
    the beam's (the constraint modes are stiff), and an explicit integrator's step follows it. */
    CraigBampton,
    /** The lowest bending modes of the beam with its tip free (cantilever modes), the axial
    and torsional tip coordinates by their static shapes; `normalModes` bending modes beyond the
    two per bending plane that the tip's displacement and slope take. Its bending frequencies
    are the beam's own (about half Craig-Bampton's highest on the spin-up beam). A tip moment is
    not represented exactly (its rotation is about 10 % short: a free tip has no curvature): for
    a beam whose tip body carries no joint, body or load that bends it (a FlexibleBeam warns
    once, at realizeTopology, when a body is mobilized from its tip body or a Constraint acts on
    it). ModeSelection::Lowest (or Automatic) only. */
    FreeTipModes,
    /** The lowest modes of the beam with its tip free, chosen by `modeSelection`, and nothing
    else: the classical floating-frame model of a free appendage. No coordinate is the tip's,
    so the beam has no tip body: nothing can be joined to its tip, and in a FlexibleBeamSeries it
    can be the last beam only. Its fastest vibration is its highest mode kept. Planar and
    inextensible, `normalModes` = m spans the same subspace as FreeTipModes with m - 2. */
    CantileverModes
};

/** What the beam's tip carries: with ReductionBasis::Automatic it chooses the basis. */
enum class TipAttachment {
    /** Nothing is joined to the tip (a blade, a free appendage): no tip body is needed. The
    default. */
    None,
    /** The tip is a body that joints, rigid bodies, constraints, forces and further beams attach
    to (FlexibleBeam::getTipBody()). */
    Body
};

/** How the beam is discretized and reduced. The defaults are the recommended model (file
comment); set `tip` = TipAttachment::Body to join anything to the tip. */
struct ReductionOptions {
    /** The value of `fieldOrder` and `normalModes` that lets the library choose (file
    comment). */
    static constexpr int kAutomatic = -1;
    /** The largest `elements`: the reduction is dense (its matrices grow as elements^2 and its
    eigensolution as elements^3), and the invariants converge long before (16-32 elements). */
    static constexpr int kMaxElements = 500;
    /** The largest fieldOrder. */
    static constexpr int kMaxFieldOrder = 5;

    /** Finite elements along the beam being reduced, in [1, kMaxElements] (>= 1 per segment
    not shorter than a tenth of an element, BeamDefinition: shorter ones share a neighbour's).
    A FlexibleBeamSeries reduces each piece with this many. */
    int elements = 8;
    BeamVariant variant = BeamVariant::Spatial;
    /** Whether anything is joined to the tip; decides ReductionBasis::Automatic. */
    TipAttachment tip = TipAttachment::None;
    ReductionBasis basis = ReductionBasis::Automatic;
    AxialModel axial = AxialModel::Inextensible;
    /** The order of the deformation field in the generalized deformations (docs/theory.md §2,
    §14): 1 the classical linear floating-frame model (every second-order term of the field
    dropped: no centrifugal stiffening), 2 the paper's second-order field (eq. 14), 3 to
    kMaxFieldOrder the planar inextensible beam's exact kinematics carried to that order in the
    section angle (planar, inextensible, cantilever modes, one beam), so that one beam stays
    accurate at larger rotations. kAutomatic: 3 where that applies, 2 elsewhere. */
    int fieldOrder = kAutomatic;
    ModeSelection modeSelection = ModeSelection::Automatic;
    /** With ModeSelection::Automatic or Lowest: the number of modal coordinates beyond the tip's
    boundary coordinates (ReducedBeam::getNumNormalModes(); in cantilever modes the beam's only
    coordinates, >= 1), >= 0; for a spatial beam in cantilever modes with Automatic, the bending
    modes kept besides the torsion shape. kAutomatic: 2 (Craig-Bampton, planar cantilever
    modes), 0 (free-tip: its tip already takes two bending shapes per plane), 3 (spatial
    cantilever modes). Not read by the other selections (leave it kAutomatic). */
    int normalModes = kAutomatic;
    /** ModeSelection::PerFamily: modes of each ModeFamily, each >= 0. */
    std::array<int, 4> modesPerFamily{};
    /** ModeSelection::BelowFrequency: the cut-off [rad/s], finite and > 0. */
    double frequencyCutoff = 0;

    /** The paper's model (Invernizzi et al. §3.2): Craig-Bampton (tip boundary coordinates and
    fixed-interface modes), the dynamic axial model, the second-order field, the `normalModes`
    lowest modes. Every published result of the paper's 5-dof model uses it. */
    static ReductionOptions paper(BeamVariant variant = BeamVariant::Spatial, int normalModes = 2);

    /** Throws std::invalid_argument naming the offending fields, their values and the fix if
    the options do not combine (file comment). `beamsInSeries` is the number of beams a
    FlexibleBeamSeries cuts the beam into (a field beyond second order is for one beam). */
    void validate(int beamsInSeries = 1) const;

    /** Validated (validate(beamsInSeries)), with every Automatic choice made as the file
    comment says, for the last beam of a series of `beamsInSeries`; the one choice left to the
    reduction is which modes are a spatial cantilever-mode beam's lowest bending modes (its
    Automatic mode set keeps ModeSelection::Automatic, with `normalModes` of them). */
    ReductionOptions resolved(int beamsInSeries = 1) const;
    /** The basis `basis` resolves to (Automatic: by `tip`). */
    ReductionBasis resolvedBasis() const;
    /** Whether a beam reduced with these options has a tip body. */
    bool hasTipBody() const { return resolvedBasis() != ReductionBasis::CantileverModes; }
    /** The field order `fieldOrder` resolves to for a series of `beamsInSeries` beams. */
    int resolvedFieldOrder(int beamsInSeries = 1) const;
};

/** A short description of what `options` resolve to (ReductionOptions::resolved), for messages
and logs, e.g. "cantilever modes, planar, inextensible axis, field order 3, 2 lowest modes". */
std::string describe(const ReductionOptions& options);

}  // namespace flexbeam

#endif  // FLEXBEAM_REDUCTION_OPTIONS_H_
