#ifndef FLEXBEAM_FLEXIBLE_BEAM_SERIES_H_
#define FLEXBEAM_FLEXIBLE_BEAM_SERIES_H_

/** @file
Beams in series: one beam substructured into N FlexibleBeams, each clamped to the tip body of
the one before (docs/simbody.md §3). */

#include <Simbody.h>

#include <functional>
#include <vector>

#include "flexbeam/FlexibleBeam.h"

namespace flexbeam {

/** N beams in series, a substructured beam (paper §3.2): the beam's properties are split into
N equal lengths, each reduced with the same options, beam i+1 clamped to the tip body of beam
i. The first beam is placed like a single FlexibleBeam. The options' basis (ReductionBasis,
Automatic included) applies to the last beam only; the others carry the next beam on their tips
and use CraigBampton, with `normalModes` fixed-interface modes each (its default, 2, when
`normalModes` is kAutomatic). With more than one beam the field is of second order
(ReductionOptions::fieldOrder kAutomatic; a higher order is refused). With CantileverModes
(the default when `tip` is TipAttachment::None) the last beam has no tip body (getTipBody
throws). */
class FlexibleBeamSeries {
public:
    FlexibleBeamSeries(FlexibleBeamSubsystem& beams, SimTK::MobilizedBody& frameBody,
                       const SimTK::Transform& X_FB, const BeamDefinition& beam, int count,
                       const ReductionOptions& options,
                       const FlexibleBeamOptions& bodyOptions = FlexibleBeamOptions());
    FlexibleBeamSeries(FlexibleBeamSubsystem& beams, const BeamDefinition& beam, int count,
                       const ReductionOptions& options,
                       const std::function<SimTK::MobilizedBody(const SimTK::Body&)>& makeMobilizer,
                       const FlexibleBeamOptions& bodyOptions = FlexibleBeamOptions());

    int size() const { return int(beams_.size()); }
    /** Beam i, 0 at the root; throws std::invalid_argument unless 0 <= i < size(). */
    const FlexibleBeam& getBeam(int i) const;
    const SimTK::MobilizedBody& getTipBody() const { return beams_.back().getTipBody(); }
    SimTK::MobilizedBody& updTipBody() { return beams_.back().updTipBody(); }

    /** The last tip's pose in the first beam's frame (the root section's; Position stage): the
    whole series' deflection, as FlexibleBeam::calcTipTransformInBeamFrame is one beam's. */
    SimTK::Transform calcTipTransformInRootFrame(const SimTK::State& state) const;
    /** The last tip section's rotation relative to the root as a rotation vector (angle times
    unit axis) in the first beam's frame (Position stage). */
    SimTK::Vec3 calcTipRotationVectorInRootFrame(const SimTK::State& state) const;
    /** Its component along the root's axis b1: the series' tip twist [rad]. */
    SimTK::Real calcTipTwist(const SimTK::State& state) const;

    /** The family of each mode of `linearization` over the whole series: every beam's family
    energies (as FlexibleBeam::calcModeFamilyEnergies) of its sections' motion relative to the
    root frame, resolved in the root frame's axes (an outer beam's include the rigid motion the
    inner beams carry it through), summed, then the largest (dominantFamily). A mode has the
    same label whatever the number of beams. */
    std::vector<ModeFamily> classifyModes(const SystemLinearization& linearization,
                                          const std::vector<SystemMode>& modes) const;

private:
    void appendRest(FlexibleBeamSubsystem& beams, const std::vector<BeamDefinition>& pieces,
                    const ReductionOptions& options, const FlexibleBeamOptions& bodyOptions);
    std::vector<FlexibleBeam> beams_;
};

}  // namespace flexbeam

#endif  // FLEXBEAM_FLEXIBLE_BEAM_SERIES_H_
