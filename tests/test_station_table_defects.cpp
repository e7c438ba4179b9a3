// Defects of issue #29 in the station table, the stations and the mesh placement, each with
// the input that used to be accepted (or misreported) and what it gets now:
//  - stations a sliver apart (1e-6 m) gave an element on the sliver and garbage frequencies:
//    the mesh now folds such a segment into its neighbour's element, integrated piecewise;
//  - centroid offsets were bounded only by 1e100 m: now by the beam's length;
//  - a field with an embedded NUL read as its prefix; a directory read as an empty table; a
//    UTF-8 byte-order mark was an invisible part of the first column's name; a twistDegrees
//    out of range was reported in radians under the name "twist".

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "FiniteElementMesh.h"
#include "TestBeams.h"
#include "flexbeam/BeamStationTable.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

std::string tableErrorOf(const std::string& table) { return test::stationTableError(table); }

template <class F>
std::string errorOf(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(no error)";
}

void expectNames(const std::string& message, const std::vector<std::string>& parts) {
    for (const std::string& part : parts)
        EXPECT_NE(message.find(part), std::string::npos)
            << "\"" << message << "\" should name \"" << part << "\"";
}

const std::string kHeader =
    "x,axialStiffness,torsionalStiffness,bendingStiffness2,bendingStiffness3,massPerLength";

// --- 1: a sliver between stations ---------------------------------------------------------

/** The clamped frequencies of `beam` and of the plain uniform beam of the same length and
section agree: the sliver is the same section, so it is the same beam. */
void expectSameAsUniform(const BeamDefinition& beam, const BeamSection& section,
                         const ReductionOptions& o, double tolerance) {
    const ReducedBeam sliver(beam, o), plain(beam.getLength(), section, o);
    ASSERT_EQ(sliver.getNumClampedFrequencies(), plain.getNumClampedFrequencies());
    const int n = plain.getNumClampedFrequencies();
    const Eigen::VectorXd a = sliver.calcClampedFrequencies(n), b = plain.calcClampedFrequencies(n);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(a(i), b(i), tolerance * b(i)) << "frequency " << i;
    EXPECT_NEAR(sliver.getMass(), plain.getMass(), 1e-14 * plain.getMass());
}

TEST(StationTableDefects, StationsASliverApartGiveThePlainBeam) {
    const BeamSection s = test::distinctSection();
    ReductionOptions o = ReductionOptions::paper();
    for (double gap : {1e-6, 1e-9, 1e-12}) {
        // At the tip, at the root, and in the middle of the beam.
        for (const std::vector<double>& xs :
             {std::vector<double>{0, 1, 1 + gap}, std::vector<double>{0, gap, 1 + gap},
              std::vector<double>{0, 0.5, 0.5 + gap, 1 + gap}}) {
            std::vector<BeamStation> stations;
            for (double x : xs) stations.push_back({x, s});
            SCOPED_TRACE("gap " + std::to_string(gap) + ", stations " + std::to_string(xs.size()));
            // The meshes differ by the sliver's share of an element (the elements' lengths by
            // up to gap / L relative): the mesh-dependent frequencies (the highest Ritz
            // values) move by a small fraction of that, the lowest by round-off.
            expectSameAsUniform(BeamDefinition::fromStations(stations), s, o, 1e-9 + 1e-2 * gap);
        }
    }
    // The case: all 8 frequencies available (not 2 said to be 8), the lowest that of
    // a plain 1 m beam lowered by 2e-6 relative (omega ~ 1/L^2), not 1e-6 rad/s.
    const ReducedBeam beam(BeamDefinition::fromStations({{0.0, s}, {1.0, s}, {1 + 1e-6, s}}), o);
    EXPECT_EQ(beam.getNumClampedFrequencies(), 8);
    EXPECT_NO_THROW(beam.calcClampedFrequencies(8));
    const double f1 = ReducedBeam(1.0, s, o).calcClampedFrequencies(1)(0);
    EXPECT_NEAR(beam.calcClampedFrequencies(1)(0) / f1 - 1, -2e-6, 1e-8);
}

TEST(StationTableDefects, ShortSegmentsOfAnyLengthKeepTheLowestFrequencyConverged) {
    // A short segment at the tip, from a third of an element down to 1e-6 of one: with an
    // element of its own (down to a tenth of an element) or folded into its neighbour's, the
    // lowest frequency is as close to a converged one (64 elements: 2e-10 off) as the plain
    // beam's on the same number of elements, up to the coarser mesh of the rest (7 of 8
    // elements on it: (8/7)^4 = 1.7). Elements down to 1.6e-3 of the others gave 1.5e-4 (16
    // elements), kSliverFraction = 1e-3 fails here.
    const BeamSection s = test::distinctSection();
    ReductionOptions converged = ReductionOptions::paper();
    converged.elements = 64;
    for (double gap : {3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6}) {
        const double reference = ReducedBeam(1 + gap, s, converged).calcClampedFrequencies(1)(0);
        for (int elements : {8, 16}) {
            ReductionOptions o = ReductionOptions::paper();
            o.elements = elements;
            const double plain = ReducedBeam(1 + gap, s, o).calcClampedFrequencies(1)(0);
            const double f1 =
                ReducedBeam(BeamDefinition::fromStations({{0.0, s}, {1.0, s}, {1 + gap, s}}), o)
                    .calcClampedFrequencies(1)(0);
            EXPECT_LE(std::abs(f1 / reference - 1), 2 * std::abs(plain / reference - 1))
                << elements << " elements, gap " << gap;
        }
    }
}

TEST(StationTableDefects, NoElementIsASliver) {
    const BeamSection s = test::distinctSection();
    const BeamDefinition beam = BeamDefinition::fromStations(
        {{0.0, s}, {1e-7, s}, {0.5, s}, {0.5 + 1e-7, s}, {0.5 + 2e-7, s}, {1.0, s}});
    for (int elements : {5, 8, 32}) {
        const model::FiniteElementMesh mesh(beam, elements, BeamVariant::Spatial);
        EXPECT_EQ(mesh.getNumElements(), elements);
        double x = 0;
        for (int e = 0; e < mesh.getNumElements(); ++e) {
            EXPECT_NEAR(mesh.getElementStart(e), x, 1e-15);  // contiguous
            EXPECT_GE(mesh.getElementLength(e), model::FiniteElementMesh::kSliverFraction / elements)
                << "element " << e;
            x += mesh.getElementLength(e);
        }
        EXPECT_NEAR(x, 1.0, 1e-15);
    }
}

TEST(StationTableDefects, ASliverOfAnotherSectionIsIntegratedExactly) {
    // A stiff, heavy sliver at the tip of a plain beam (segments given directly: the sections
    // jump). The element that takes it integrates both sections over their own lengths: the
    // mass and the mass matrix's total translational mass are exact.
    const BeamSection a = test::distinctSection();
    BeamSection b = a;
    b.massPerLength *= 50, b.bendingStiffness2 *= 10, b.bendingStiffness3 *= 10;
    BeamDefinition beam;
    const double gap = 1e-6;
    beam.segments = {{1.0, a}, {gap, b}};
    const double mass = 1.0 * a.massPerLength + gap * b.massPerLength;
    ReductionOptions o = ReductionOptions::paper();
    const ReducedBeam reduced(beam, o);
    EXPECT_NEAR(reduced.getMass(), mass, 1e-14 * mass);
    // Its lowest frequencies are the plain 1 m beam's lowered by the sliver's mass at the tip,
    // 5e-5 of the beam's: by Rayleigh's quotient, -1/2 (dm / m) phi(L)^2 = -1e-4 for the
    // first bending mode of each plane (phi(L) = 2 with mean phi^2 = 1); the sliver's
    // stiffness and length change them by O(1e-6 / L) of that.
    const ReducedBeam plain(1.0, a, o);
    const Eigen::VectorXd f = reduced.calcClampedFrequencies(4), g = plain.calcClampedFrequencies(4);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(f(i) / g(i) - 1, -1e-4, 2e-6) << "frequency " << i;
    for (int i = 2; i < 4; ++i) EXPECT_LT(f(i), g(i)) << "frequency " << i;
}

// --- 5: centroid offsets -------------------------------------------------------------------

TEST(StationTableDefects, CentroidOffsetsAreBoundedByTheBeamLength) {
    BeamSection s = test::distinctSection();
    // Stations (the whole beam): within +-the beam's length.
    for (double offset : {1e60, 1e6, 1.5, -2.0}) {
        SCOPED_TRACE(offset);
        BeamSection bad = s;
        bad.centroidOffset3 = offset;
        expectNames(errorOf([&] { BeamDefinition::fromStations({{0.0, s}, {1.0, bad}}); }),
                    {"station 1", "centroidOffset3", "within +-1 m", "the beam's length"});
        expectNames(errorOf([&] { BeamDefinition::fromStations({{0.0, bad}, {1.0, s}}); }),
                    {"station 0", "centroidOffset3", "within +-1 m"});
    }
    s.centroidOffset2 = 1.0, s.centroidOffset3 = -1.0;  // up to the length is accepted
    EXPECT_NO_THROW(BeamDefinition::fromStations({{0.0, s}, {1.0, s}}).validate());
    s = test::distinctSection();
    // Any definition (it may be a piece of a series): within kMaxPieces times its length.
    for (double offset : {1e60, 1e6, -1000.5}) {
        SCOPED_TRACE(offset);
        BeamSection bad = s;
        bad.centroidOffset2 = offset;
        expectNames(errorOf([&] { ReducedBeam(1.0, bad, ReductionOptions::paper()); }),
                    {"segment 0", "centroidOffset2", "within +-1e+03 m", "beam's length 1 m"});
    }
    // A blade's offsets stay valid on its pieces in series (a tenth of its length here).
    s.centroidOffset2 = 0.5;
    const std::vector<BeamDefinition> pieces =
        BeamDefinition::fromStations({{0.0, s}, {1.0, s}}).splitIntoEqualPieces(10);
    EXPECT_NO_THROW(ReducedBeam(pieces[3], ReductionOptions::paper()));
    // The table names the line, the station and the column.
    const std::string rows = "0,1,1,1,1,1,0\n2,1,1,1,1,1,0.5\n4,1,1,1,1,1,4.5\n";
    expectNames(tableErrorOf(kHeader + ",centroidOffset2\n" + rows),
                {"blade.csv", "line 4", "station 2", "centroidOffset2", "4.5", "within +-4 m"});
}

// --- 6, 15: the table's text ----------------------------------------------------------------

TEST(StationTableDefects, AFieldWithAnEmbeddedNulIsNotANumber) {
    // Line 3, column 4 (bendingStiffness2) is "1", NUL, "5": not the number 1.
    const std::string table =
        kHeader + "\n0,1,1,1,1,1\n1,1,1," + std::string("1\0" "5", 3) + ",1,1\n";
    expectNames(tableErrorOf(table), {"blade.csv", "line 3", "column 4", "bendingStiffness2",
                                      "\"1\\x005\"", "not a number"});
}

TEST(StationTableDefects, ADirectoryIsNamedAsSuch) {
    const std::string dir = std::filesystem::temp_directory_path().string();
    expectNames(errorOf([&] { readBeamStationTable(dir); }),
                {dir, "is a directory", "not a regular readable file"});
}

TEST(StationTableDefects, AUtf8ByteOrderMarkIsSkipped) {
    const std::string rows = "\n0,1,1,1,1,1\n1.5,1,1,1,1,1\n";
    std::istringstream in("\xEF\xBB\xBF" + kHeader + rows);
    const std::vector<BeamStation> stations = readBeamStationTable(in, "blade.csv");
    ASSERT_EQ(stations.size(), 2u);
    EXPECT_EQ(stations[1].x, 1.5);
    // One elsewhere is an unknown column, shown as bytes rather than invisibly.
    expectNames(tableErrorOf(kHeader + ",\xEF\xBB\xBFtwist" + rows.substr(0, 1) +
                             "0,1,1,1,1,1,0\n1,1,1,1,1,1,0\n"),
                {"line 1", "unknown column \"\\xEF\\xBB\\xBFtwist\""});
}

TEST(StationTableDefects, TwistDegreesOutOfRangeIsReportedInDegrees) {
    const std::string message =
        tableErrorOf(kHeader + ",twistDegrees\n0,1,1,1,1,1,0\n1,1,1,1,1,1,100000\n");
    expectNames(message, {"blade.csv", "line 3", "station 1", "twistDegrees", "100000", "deg"});
    EXPECT_EQ(message.find("1745"), std::string::npos) << message;
    EXPECT_EQ(message.find("[rad]"), std::string::npos) << message;
    // Just inside the limit is accepted: 100 rad = 5729.577... deg.
    EXPECT_EQ(tableErrorOf(kHeader + ",twistDegrees\n0,1,1,1,1,1,0\n1,1,1,1,1,1,-5729.5\n"),
              "(no error)");
}

}  // namespace
}  // namespace flexbeam
