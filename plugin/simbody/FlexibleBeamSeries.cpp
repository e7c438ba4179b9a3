#include "flexbeam/FlexibleBeamSeries.h"

#include <array>
#include <stdexcept>
#include <string>

#include "EigenSimTK.h"
#include "ModeFamilyEnergies.h"

namespace flexbeam {
namespace {

/** Piece i of `count`'s reduction: every piece but the last carries the next one on its tip,
which a free-tip basis cannot bend (ReductionBasis::FreeTipModes) and a cantilever-mode one
cannot carry (CantileverModes has no tip body), so those use Craig-Bampton; the field's order
is the series' (a field beyond second order is for one beam, ReductionOptions::validate). */
ReductionOptions pieceOptions(const ReductionOptions& options, std::size_t i, std::size_t count) {
    options.validate(int(count));
    ReductionOptions piece = options;
    piece.fieldOrder = options.resolvedFieldOrder(int(count));
    if (i + 1 < count) {
        piece.basis = ReductionBasis::CraigBampton;
        piece.tip = TipAttachment::Body;
        if (piece.modeSelection == ModeSelection::Automatic &&
            options.resolvedBasis() == ReductionBasis::CantileverModes)
            piece.normalModes = ReductionOptions::kAutomatic;  // Craig-Bampton's own default
    }
    return piece;
}

}  // namespace

FlexibleBeamSeries::FlexibleBeamSeries(FlexibleBeamSubsystem& beams, SimTK::MobilizedBody& frameBody,
                                       const SimTK::Transform& X_FB, const BeamDefinition& beam,
                                       int count, const ReductionOptions& options,
                                       const FlexibleBeamOptions& bodyOptions) {
    const std::vector<BeamDefinition> pieces = beam.splitIntoEqualPieces(count);
    beams_.emplace_back(beams, frameBody, X_FB, ReducedBeam(pieces[0], pieceOptions(options, 0, pieces.size())),
                        bodyOptions);
    appendRest(beams, pieces, options, bodyOptions);
}

FlexibleBeamSeries::FlexibleBeamSeries(
    FlexibleBeamSubsystem& beams, const BeamDefinition& beam, int count,
    const ReductionOptions& options,
    const std::function<SimTK::MobilizedBody(const SimTK::Body&)>& makeMobilizer,
    const FlexibleBeamOptions& bodyOptions) {
    const std::vector<BeamDefinition> pieces = beam.splitIntoEqualPieces(count);
    beams_.emplace_back(beams, ReducedBeam(pieces[0], pieceOptions(options, 0, pieces.size())),
                        makeMobilizer, bodyOptions);
    appendRest(beams, pieces, options, bodyOptions);
}

void FlexibleBeamSeries::appendRest(FlexibleBeamSubsystem& beams,
                                    const std::vector<BeamDefinition>& pieces,
                                    const ReductionOptions& options,
                                    const FlexibleBeamOptions& bodyOptions) {
    beams_.reserve(pieces.size());
    for (std::size_t i = 1; i < pieces.size(); ++i)
        beams_.emplace_back(beams, beams_.back().updTipBody(), SimTK::Transform(),
                            ReducedBeam(pieces[i], pieceOptions(options, i, pieces.size())),
                            bodyOptions);
}

const FlexibleBeam& FlexibleBeamSeries::getBeam(int i) const {
    if (i < 0 || i >= size())
        throw std::invalid_argument("FlexibleBeamSeries::getBeam: i must be in [0, " +
                                    std::to_string(size()) + "); got " + std::to_string(i));
    return beams_[std::size_t(i)];
}

SimTK::Transform FlexibleBeamSeries::calcTipTransformInRootFrame(const SimTK::State& state) const {
    // Through the last beam's frame, which works whether or not that beam has a tip body.
    const FlexibleBeam& last = beams_.back();
    return ~beams_.front().calcBeamFrameInGround(state) * last.calcBeamFrameInGround(state) *
           last.calcTipTransformInBeamFrame(state);
}

SimTK::Vec3 FlexibleBeamSeries::calcTipRotationVectorInRootFrame(const SimTK::State& state) const {
    return internal::toRotationVector(calcTipTransformInRootFrame(state).R());
}

SimTK::Real FlexibleBeamSeries::calcTipTwist(const SimTK::State& state) const {
    return calcTipRotationVectorInRootFrame(state)[0];
}

std::vector<ModeFamily> FlexibleBeamSeries::classifyModes(
    const SystemLinearization& linearization, const std::vector<SystemMode>& modes) const {
    std::vector<std::array<double, 4>> total(modes.size(), std::array<double, 4>{});
    // Each beam's sections measured from the series' root frame: an outer beam's own deflection
    // leaves out the motion the inner beams' tips carry it through, and a mode's label would
    // change with the number of beams.
    for (const FlexibleBeam& beam : beams_) {
        const std::vector<std::array<double, 4>> e = internal::calcModeFamilyEnergiesInFrame(
            beam, &beams_.front(), linearization, modes);
        for (std::size_t m = 0; m < modes.size(); ++m)
            for (int f = 0; f < 4; ++f) total[m][f] += e[m][f];
    }
    std::vector<ModeFamily> families;
    for (const std::array<double, 4>& e : total) families.push_back(dominantFamily(e));
    return families;
}

}  // namespace flexbeam
