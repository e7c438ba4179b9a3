#include "flexbeam/BeamSection.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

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

}  // namespace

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
    requireNonNegative(context, "rotaryInertia2 (∫rho z^2 dA)", rotaryInertia2);
    requireNonNegative(context, "rotaryInertia3 (∫rho y^2 dA)", rotaryInertia3);
}

void BeamDamping::validate() const {
    requireNonNegative("BeamDamping", "stiffnessProportional", stiffnessProportional);
    requireNonNegative("BeamDamping", "modalDampingRatio", modalDampingRatio);
}

BeamDefinition BeamDefinition::uniform(double length, const BeamSection& section,
                                       const BeamDamping& damping) {
    BeamDefinition d;
    d.segments.push_back({length, section});
    d.damping = damping;
    return d;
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
            if (b - a > 1e-12 * length) pieces[i].segments.push_back({b - a, segment.section});
            x += segment.length;
        }
    }
    return pieces;
}

}  // namespace flexbeam
