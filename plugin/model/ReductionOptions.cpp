#include "flexbeam/ReductionOptions.h"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "NumberText.h"

namespace flexbeam {
namespace {

const char* name(ReductionBasis b) {
    switch (b) {
        case ReductionBasis::Automatic: return "Automatic";
        case ReductionBasis::CraigBampton: return "CraigBampton";
        case ReductionBasis::FreeTipModes: return "FreeTipModes";
        case ReductionBasis::CantileverModes: return "CantileverModes";
    }
    return "?";
}

const char* name(ModeSelection s) {
    switch (s) {
        case ModeSelection::Automatic: return "Automatic";
        case ModeSelection::Lowest: return "Lowest";
        case ModeSelection::PerFamily: return "PerFamily";
        case ModeSelection::BelowFrequency: return "BelowFrequency";
    }
    return "?";
}

[[noreturn]] void refuse(const std::string& message) {
    throw std::invalid_argument("ReductionOptions." + message + " (docs/options.md)");
}

bool isAutomaticOr(int value, int minimum) {
    return value == ReductionOptions::kAutomatic || value >= minimum;
}

/** The enumerations hold one of their named values (a cast integer may not). */
void requireNamedValues(const ReductionOptions& o) {
    if (o.variant != BeamVariant::Spatial && o.variant != BeamVariant::Planar)
        refuse("variant must be BeamVariant::Spatial or Planar");
    if (o.axial != AxialModel::Dynamic && o.axial != AxialModel::Inextensible)
        refuse("axial must be AxialModel::Dynamic or Inextensible");
    if (o.tip != TipAttachment::None && o.tip != TipAttachment::Body)
        refuse("tip must be TipAttachment::None or Body");
    if (std::string(name(o.basis)) == "?")
        refuse("basis must be Automatic, CraigBampton, FreeTipModes or CantileverModes");
    if (std::string(name(o.modeSelection)) == "?")
        refuse("modeSelection must be Automatic, Lowest, PerFamily or BelowFrequency");
}

/** The fields a selection does not read must keep their defaults, so that no setting is
silently ignored. */
void requireSelectionFields(const ReductionOptions& o, ReductionBasis basis) {
    const bool perFamily = o.modeSelection == ModeSelection::PerFamily;
    const bool belowFrequency = o.modeSelection == ModeSelection::BelowFrequency;
    const int familySum = std::accumulate(o.modesPerFamily.begin(), o.modesPerFamily.end(), 0);
    for (int count : o.modesPerFamily)
        if (count < 0) refuse("modesPerFamily entries must be >= 0; got " + std::to_string(count));
    if (!perFamily && familySum != 0)
        refuse("modesPerFamily is read only with modeSelection = ModeSelection::PerFamily (it is " +
               std::string(name(o.modeSelection)) +
               "); set modeSelection = PerFamily or leave modesPerFamily zero");
    if (!belowFrequency && o.frequencyCutoff != 0)
        refuse("frequencyCutoff is read only with modeSelection = ModeSelection::BelowFrequency "
               "(it is " + std::string(name(o.modeSelection)) + "); got " + toText(o.frequencyCutoff) +
               ": set modeSelection = BelowFrequency or leave frequencyCutoff 0");
    if (basis == ReductionBasis::FreeTipModes && (perFamily || belowFrequency))
        refuse("modeSelection must be Lowest or Automatic with basis = "
               "ReductionBasis::FreeTipModes (its modes are the tip-free bending modes, lowest first); got " +
               std::string(name(o.modeSelection)) + ": use basis = CraigBampton or "
               "CantileverModes for that selection");
    if (perFamily) {
        if (o.normalModes != ReductionOptions::kAutomatic && o.normalModes != familySum)
            refuse("normalModes = " + std::to_string(o.normalModes) +
                   " is not read with modeSelection = PerFamily (the modes are modesPerFamily's, " +
                   std::to_string(familySum) + " in all): leave it kAutomatic");
        if (o.axial == AxialModel::Inextensible && o.modesPerFamily[int(ModeFamily::Axial)] > 0)
            refuse("modesPerFamily asks for " +
                   std::to_string(o.modesPerFamily[int(ModeFamily::Axial)]) +
                   " Axial modes, but an inextensible axis has no axial modes (axial = "
                   "AxialModel::Inextensible): set that count to 0 or axial = AxialModel::Dynamic");
        if (o.variant == BeamVariant::Planar &&
            (o.modesPerFamily[int(ModeFamily::BendingB3)] > 0 ||
             o.modesPerFamily[int(ModeFamily::Torsion)] > 0))
            refuse("modesPerFamily asks for BendingB3 or Torsion modes, which a planar beam "
                   "(variant = BeamVariant::Planar) does not have: set those counts to 0 or "
                   "variant = BeamVariant::Spatial");
        if (basis == ReductionBasis::CantileverModes && familySum == 0)
            refuse("modesPerFamily selects no mode; basis = CantileverModes needs at least one "
                   "(its modes are the beam's only coordinates)");
    }
    if (belowFrequency) {
        if (!(std::isfinite(o.frequencyCutoff) && o.frequencyCutoff > 0))
            refuse("frequencyCutoff must be finite and > 0 [rad/s] with modeSelection = "
                   "BelowFrequency; got " + toText(o.frequencyCutoff));
        if (o.normalModes != ReductionOptions::kAutomatic)
            refuse("normalModes = " + std::to_string(o.normalModes) +
                   " is not read with modeSelection = BelowFrequency (the modes are those below "
                   "frequencyCutoff): leave it kAutomatic");
    }
}

/** A field beyond second order is derived for one planar inextensible beam without tip
coordinates (docs/theory.md §14): name the first requirement missing. */
void requireHigherOrderField(const ReductionOptions& o, ReductionBasis basis, int beamsInSeries) {
    const char* missing =
        o.variant != BeamVariant::Planar ? "variant = BeamVariant::Planar"
        : o.axial != AxialModel::Inextensible ? "axial = AxialModel::Inextensible"
        : basis != ReductionBasis::CantileverModes
            ? "basis = ReductionBasis::CantileverModes (or Automatic with tip = "
              "TipAttachment::None: a beam with a tip body has a second-order tip map)"
        : beamsInSeries != 1 ? "a single beam (the inner beams of a FlexibleBeamSeries carry the "
                               "next beam on a tip body, whose map is second order)"
                             : nullptr;
    if (missing)
        refuse("fieldOrder = " + std::to_string(o.fieldOrder) + " needs " + missing +
               "; use fieldOrder = 2 (or kAutomatic) otherwise (docs/theory.md §14)");
}

}  // namespace

ReductionOptions ReductionOptions::paper(BeamVariant variant, int normalModes) {
    ReductionOptions o;
    o.variant = variant;
    o.basis = ReductionBasis::CraigBampton;
    o.axial = AxialModel::Dynamic;
    o.fieldOrder = 2;
    o.modeSelection = ModeSelection::Lowest;
    o.normalModes = normalModes;
    return o;
}

ReductionBasis ReductionOptions::resolvedBasis() const {
    if (basis != ReductionBasis::Automatic) return basis;
    return tip == TipAttachment::Body ? ReductionBasis::CraigBampton
                                      : ReductionBasis::CantileverModes;
}

int ReductionOptions::resolvedFieldOrder(int beamsInSeries) const {
    if (fieldOrder != kAutomatic) return fieldOrder;
    // The field beyond second order wins every planar band of the spin-up benchmark at order 3
    // (docs/options.md §2, docs/benchmark-spinup.txt): order 4 is more accurate but costs more
    // per evaluation.
    const bool higherOrderApplies = variant == BeamVariant::Planar &&
                                    axial == AxialModel::Inextensible &&
                                    resolvedBasis() == ReductionBasis::CantileverModes &&
                                    beamsInSeries == 1;
    return higherOrderApplies ? 3 : 2;
}

ReductionOptions ReductionOptions::resolved(int beamsInSeries) const {
    validate(beamsInSeries);
    ReductionOptions r = *this;
    r.basis = resolvedBasis();
    r.tip = hasTipBody() ? TipAttachment::Body : TipAttachment::None;
    r.fieldOrder = resolvedFieldOrder(beamsInSeries);
    if (r.modeSelection == ModeSelection::Automatic) {
        const bool spatialCantilever =
            r.basis == ReductionBasis::CantileverModes && r.variant == BeamVariant::Spatial;
        if (r.normalModes == kAutomatic)
            r.normalModes = r.basis == ReductionBasis::FreeTipModes ? 0
                            : spatialCantilever                      ? 3
                                                                     : 2;
        if (!spatialCantilever) r.modeSelection = ModeSelection::Lowest;
    }
    return r;
}

void ReductionOptions::validate(int beamsInSeries) const {
    if (elements < 1 || elements > kMaxElements)
        refuse("elements must be in [1, " + std::to_string(kMaxElements) + "]; got " +
               std::to_string(elements));
    if (beamsInSeries < 1)
        refuse("validate: beamsInSeries must be >= 1; got " + std::to_string(beamsInSeries));
    requireNamedValues(*this);
    if (!isAutomaticOr(fieldOrder, 1) || fieldOrder > kMaxFieldOrder)
        refuse("fieldOrder must be in [1, " + std::to_string(kMaxFieldOrder) +
               "] (1 the linear floating-frame model, 2 the paper's second-order field, 3-" +
               std::to_string(kMaxFieldOrder) + " beyond) or kAutomatic; got " +
               std::to_string(fieldOrder));
    if (!isAutomaticOr(normalModes, 0))
        refuse("normalModes must be >= 0 or kAutomatic; got " + std::to_string(normalModes));
    if (tip == TipAttachment::Body && basis == ReductionBasis::CantileverModes)
        refuse("tip = TipAttachment::Body needs tip coordinates, which basis = CantileverModes "
               "does not have: use basis = Automatic (Craig-Bampton for a tip body) or "
               "CraigBampton");
    const ReductionBasis resolved = resolvedBasis();
    requireSelectionFields(*this, resolved);
    if (fieldOrder > 2) requireHigherOrderField(*this, resolved, beamsInSeries);
}

std::string describe(const ReductionOptions& options) {
    const ReductionOptions o = options.resolved();
    std::string text = o.basis == ReductionBasis::CraigBampton   ? "Craig-Bampton"
                       : o.basis == ReductionBasis::FreeTipModes ? "free-tip modes"
                                                                 : "cantilever modes";
    text += o.variant == BeamVariant::Planar ? ", planar" : ", spatial";
    text += o.axial == AxialModel::Inextensible ? ", inextensible axis" : ", dynamic axial model";
    const int order = o.resolvedFieldOrder();
    text += order == 1 ? ", linear field" : ", field order " + std::to_string(order);
    switch (o.modeSelection) {
        case ModeSelection::PerFamily:
            text += ", modes per family (axial, b2, b3, torsion) " +
                    std::to_string(o.modesPerFamily[0]) + "/" +
                    std::to_string(o.modesPerFamily[1]) + "/" + std::to_string(o.modesPerFamily[2]) + "/" +
                    std::to_string(o.modesPerFamily[3]);
            break;
        case ModeSelection::BelowFrequency:
            text += ", modes below " + toText(o.frequencyCutoff) + " rad/s";
            break;
        case ModeSelection::Automatic:
            text += ", " + std::to_string(o.normalModes) +
                    " lowest bending modes and the tip torque's twist shape";
            break;
        case ModeSelection::Lowest:
            text += ", " + std::to_string(o.normalModes) + " lowest modes";
    }
    return text;
}

}  // namespace flexbeam
