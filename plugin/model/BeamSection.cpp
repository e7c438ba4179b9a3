#include "flexbeam/BeamSection.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "NumberText.h"

namespace flexbeam {
namespace {

const double kPi = 3.14159265358979323846;

// Inputs are refused outside [kSmallest, kLargest]: beyond them the reduction's products (EI/h^3,
// rho A h^3, their ratios) leave double precision, and such a value is a unit mistake.
constexpr double kSmallest = 1e-100, kLargest = 1e100;

void requirePositive(const std::string& context, const char* name, double value) {
    if (!(std::isfinite(value) && value >= kSmallest && value <= kLargest))
        throw std::invalid_argument(context + ": " + name + " must be > 0, within [" +
                                    toText(kSmallest) + ", " + toText(kLargest) +
                                    "] (check the units); got " + toText(value));
}

void requireNonNegative(const std::string& context, const char* name, double value) {
    if (!(std::isfinite(value) && (value == 0 || (value >= kSmallest && value <= kLargest))))
        throw std::invalid_argument(context + ": " + name + " must be 0 or within [" +
                                    toText(kSmallest) + ", " + toText(kLargest) +
                                    "] (check the units); got " + toText(value));
}

/** Saint-Venant torsion constant of a solid a x b rectangle (a >= b), series solution. */
double rectangleTorsionConstant(double a, double b) {
    if (a < b) std::swap(a, b);
    double sum = 0;
    for (int n = 1; n <= 99; n += 2)
        sum += std::tanh(n * kPi * a / (2 * b)) / std::pow(n, 5);
    return a * b * b * b / 3 * (1 - 192 / std::pow(kPi, 5) * (b / a) * sum);
}

void requireFinite(const std::string& context, const char* name, double value, double bound) {
    if (!(std::isfinite(value) && std::abs(value) <= bound))
        throw std::invalid_argument(context + ": " + name + " must be finite, within +-" +
                                    toText(bound) + "; got " + toText(value));
}

/** Every property of a section, for the operations that treat them alike (interpolation). */
constexpr double BeamSection::*kProperties[] = {
    &BeamSection::axialStiffness, &BeamSection::torsionalStiffness,
    &BeamSection::bendingStiffness2, &BeamSection::bendingStiffness3,
    &BeamSection::massPerLength, &BeamSection::rotaryInertia2, &BeamSection::rotaryInertia3,
    &BeamSection::twist, &BeamSection::centroidOffset2, &BeamSection::centroidOffset3};

/** Both centroid offsets within +-bound (`boundIs` says what the bound is). A mass centroid
farther off the axis than the beam is long is a unit mistake: the torsional and bending
frequencies collapse as 1/offset (1e60 m gave 4e-59 rad/s). */
void requireOffsetsWithin(const BeamSection& s, const std::string& context, double bound,
                          const std::string& boundIs) {
    const std::pair<const char*, double> offsets[] = {{"centroidOffset2", s.centroidOffset2},
                                                      {"centroidOffset3", s.centroidOffset3}};
    for (const auto& [name, offset] : offsets)
        if (!(std::abs(offset) <= bound))
            throw std::invalid_argument(context + ": " + name + " [m] must be within +-" +
                                        toText(bound) + " m (" + boundIs +
                                        "; a centroid farther off the axis is a unit mistake); "
                                        "got " + toText(offset));
}

}  // namespace

BeamSection BeamSection::interpolate(const BeamSection& a, const BeamSection& b, double t) {
    BeamSection s;
    for (double BeamSection::*p : kProperties) s.*p = a.*p + t * (b.*p - a.*p);
    return s;
}

BeamSection BeamSegment::sectionAt(double s) const {
    if (!endSection) return section;
    return BeamSection::interpolate(section, *endSection, std::min(1.0, std::max(0.0, s / length)));
}

BeamSection BeamSegment::sectionRate() const {
    BeamSection rate;
    if (endSection)
        for (double BeamSection::*p : kProperties) rate.*p = ((*endSection).*p - section.*p) / length;
    return rate;
}

BeamSection BeamSection::rectangle(double youngsModulus, double shearModulus, double density,
                                   double width, double height) {
    const std::string context = "BeamSection::rectangle";
    requirePositive(context, "youngsModulus", youngsModulus);
    requirePositive(context, "shearModulus", shearModulus);
    requirePositive(context, "density", density);
    requirePositive(context, "width", width);
    requirePositive(context, "height", height);
    const double area = width * height;
    const double secondMoment2 = width * height * height * height / 12;  // ∫z^2 dA
    const double secondMoment3 = height * width * width * width / 12;    // ∫y^2 dA
    BeamSection s;
    s.axialStiffness = youngsModulus * area;
    s.torsionalStiffness = shearModulus * rectangleTorsionConstant(width, height);
    s.bendingStiffness2 = youngsModulus * secondMoment2;
    s.bendingStiffness3 = youngsModulus * secondMoment3;
    s.massPerLength = density * area;
    s.rotaryInertia2 = density * secondMoment2;
    s.rotaryInertia3 = density * secondMoment3;
    return s;
}

void BeamSection::validate(const std::string& context) const {
    requirePositive(context, "axialStiffness (EA)", axialStiffness);
    requirePositive(context, "torsionalStiffness (GJ)", torsionalStiffness);
    requirePositive(context, "bendingStiffness2 (EI2)", bendingStiffness2);
    requirePositive(context, "bendingStiffness3 (EI3)", bendingStiffness3);
    requirePositive(context, "massPerLength (rho A)", massPerLength);
    requireNonNegative(context, "rotaryInertia2 (∫rho zeta^2 dA)", rotaryInertia2);
    requireNonNegative(context, "rotaryInertia3 (∫rho eta^2 dA)", rotaryInertia3);
    requireFinite(context, "twist [rad]", twist, kMaxTwist);
    requireFinite(context, "centroidOffset2 [m]", centroidOffset2, kLargest);
    requireFinite(context, "centroidOffset3 [m]", centroidOffset3, kLargest);
}

void BeamSection::validateCentroidOffsets(const std::string& context, double beamLength) const {
    requireOffsetsWithin(*this, context, beamLength,
                         toText(beamLength) + " m, the beam's length");
}

void BeamDamping::validate() const {
    requireNonNegative("BeamDamping", "stiffnessProportional", stiffnessProportional);
    requireNonNegative("BeamDamping", "modalDampingRatio", modalDampingRatio);
}

BeamDefinition BeamDefinition::uniform(double length, const BeamSection& section,
                                       const BeamDamping& damping) {
    BeamDefinition d;
    BeamSegment segment;
    segment.length = length, segment.section = section;
    d.segments.push_back(segment);
    d.damping = damping;
    return d;
}

BeamDefinition BeamDefinition::fromStations(const std::vector<BeamStation>& stations,
                                           const BeamDamping& damping) {
    if (stations.size() < 2)
        throw std::invalid_argument("BeamDefinition::fromStations: give at least two stations "
                                    "(the root at x = 0 and the tip); got " +
                                    std::to_string(stations.size()));
    if (stations.front().x != 0)
        throw std::invalid_argument("BeamDefinition::fromStations: station 0 must be the root, "
                                    "x = 0; got x = " + toText(stations.front().x));
    BeamDefinition d;
    d.damping = damping;
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const std::string context = "BeamDefinition::fromStations: station " + std::to_string(i);
        stations[i].section.validate(context);
        if (i == 0) continue;
        if (!(std::isfinite(stations[i].x) && stations[i].x > stations[i - 1].x))
            throw std::invalid_argument(context + ": x must increase from station to station; "
                                        "got " + toText(stations[i].x) + " after " +
                                        toText(stations[i - 1].x));
        BeamSegment segment;
        segment.length = stations[i].x - stations[i - 1].x;
        segment.section = stations[i - 1].section;
        segment.endSection = stations[i].section;
        d.segments.push_back(segment);
    }
    // Offsets are bounded by the beam's length, known once every x is.
    for (std::size_t i = 0; i < stations.size(); ++i)
        stations[i].section.validateCentroidOffsets(
            "BeamDefinition::fromStations: station " + std::to_string(i), stations.back().x);
    d.validate();
    return d;
}

BeamSection BeamDefinition::sectionAt(double x) const {
    double start = 0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const double end = start + segments[i].length;
        if (x < end || i + 1 == segments.size()) return segments[i].sectionAt(x - start);
        start = end;
    }
    throw std::invalid_argument("BeamDefinition::sectionAt: the definition has no segments");
}

double BeamDefinition::getLength() const {
    double length = 0;
    for (const BeamSegment& s : segments) length += s.length;
    return length;
}

void BeamDefinition::validate() const {
    if (segments.empty())
        throw std::invalid_argument(
            "BeamDefinition: segments is empty; give at least one segment (length > 0)");
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const std::string context = "BeamDefinition segment " + std::to_string(i);
        requirePositive(context, "length", segments[i].length);
        segments[i].section.validate(context + " section");
        if (segments[i].endSection) segments[i].endSection->validate(context + " endSection");
    }
    // A definition may be a piece of a longer beam (splitIntoEqualPieces: at least
    // 1/kMaxPieces of it), whose offsets are bounded by that beam's length: here the bound is
    // kMaxPieces times this one's. fromStations and the station table, which have the whole
    // beam, hold offsets to its length.
    const double length = getLength(), bound = kMaxPieces * length;
    const std::string boundIs = std::to_string(kMaxPieces) + " times the beam's length " +
                                toText(length) + " m, which bounds a piece of a beam in series";
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const std::string context = "BeamDefinition segment " + std::to_string(i);
        requireOffsetsWithin(segments[i].section, context + " section", bound, boundIs);
        if (segments[i].endSection)
            requireOffsetsWithin(*segments[i].endSection, context + " endSection", bound, boundIs);
    }
    damping.validate();
}

std::vector<BeamDefinition> BeamDefinition::splitIntoEqualPieces(int count) const {
    validate();
    if (count < 1 || count > kMaxPieces)
        throw std::invalid_argument("splitIntoEqualPieces: count must be in [1, " +
                                    std::to_string(kMaxPieces) + "]; got " +
                                    std::to_string(count));
    const double length = getLength(), piece = length / count;
    std::vector<BeamDefinition> pieces(count);
    for (int i = 0; i < count; ++i) {
        pieces[i].damping = damping;
        const double begin = i * piece, end = i + 1 == count ? length : (i + 1) * piece;
        double x = 0;
        for (const BeamSegment& segment : segments) {
            const double a = std::max(x, begin), b = std::min(x + segment.length, end);
            if (b - a > 1e-12 * length) {
                BeamSegment cut;
                cut.length = b - a;
                cut.section = segment.sectionAt(a - x);
                if (segment.endSection) cut.endSection = segment.sectionAt(b - x);
                pieces[i].segments.push_back(cut);
            }
            x += segment.length;
        }
    }
    return pieces;
}

}  // namespace flexbeam
