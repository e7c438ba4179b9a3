#ifndef FLEXBEAM_TESTS_TEST_BEAMS_H_
#define FLEXBEAM_TESTS_TEST_BEAMS_H_

// Beams shared by the tests. Property values are deliberately all different so that a swapped
// stiffness or inertia shows up in some test.

#include <Eigen/Dense>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flexbeam/BeamSection.h"
#include "flexbeam/BeamStationTable.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace test {

inline BeamSection distinctSection(bool rotaryInertia = true) {
    BeamSection s;
    s.axialStiffness = 3.0e6;
    s.torsionalStiffness = 2.0e2;
    s.bendingStiffness2 = 1.5e3;
    s.bendingStiffness3 = 4.0e3;
    s.massPerLength = 2.5;
    s.rotaryInertia2 = rotaryInertia ? 2.0e-4 : 0;
    s.rotaryInertia3 = rotaryInertia ? 5.0e-4 : 0;
    return s;
}

/** Two segments of distinct sections, the tip one softer and lighter: 1.3 m. */
inline BeamDefinition steppedBeam() {
    BeamDefinition beam;
    BeamSection tip = distinctSection();
    tip.bendingStiffness2 *= 0.4, tip.bendingStiffness3 *= 0.5, tip.massPerLength *= 0.6;
    beam.segments = {{0.7, distinctSection()}, {0.6, tip}};
    return beam;
}

inline Eigen::VectorXd randomVector(int n, double scale, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> dist(-1, 1);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = scale * dist(gen);
    return v;
}

/** The message of the std::invalid_argument that reading `table` as a station table named
"blade.csv" throws, or "(no error)". */
inline std::string stationTableError(const std::string& table) {
    std::istringstream in(table);
    try {
        readBeamStationTable(in, "blade.csv");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(no error)";
}

/** The paper's model (ReductionOptions::paper) with `elements` elements, `normalModes` modes
and the field of `fieldOrder` (1: the linear floating-frame model). */
inline ReductionOptions paperOptions(int elements, int normalModes, BeamVariant variant,
                                     int fieldOrder = 2) {
    ReductionOptions o = ReductionOptions::paper(variant, normalModes);
    o.elements = elements;
    o.fieldOrder = fieldOrder;
    return o;
}

/** The message of the std::invalid_argument that reducing a 1 m beam of distinctSection()
with `o` throws, or "no exception". */
inline std::string reductionError(const ReductionOptions& o) {
    try {
        ReducedBeam(1.0, distinctSection(), o);
    } catch (const std::invalid_argument& e) {
        return std::string(e.what());
    }
    return std::string("no exception");
}

}  // namespace test
}  // namespace flexbeam

#endif  // FLEXBEAM_TESTS_TEST_BEAMS_H_
