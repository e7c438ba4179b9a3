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
