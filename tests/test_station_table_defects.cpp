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

#include "TestBeams.h"
#include "flexbeam/BeamStationTable.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

std::string tableErrorOf(const std::string& table) {
    std::istringstream in(table);
    try {
        readBeamStationTable(in, "blade.csv");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(no error)";
}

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
        expectNames(errorOf([&] { ReducedBeam(1.0, bad, ReductionOptions()); }),
                    {"segment 0", "centroidOffset2", "within +-1e+03 m", "beam's length 1 m"});
    }
    // A blade's offsets stay valid on its pieces in series (a tenth of its length here).
    s.centroidOffset2 = 0.5;
    const std::vector<BeamDefinition> pieces =
        BeamDefinition::fromStations({{0.0, s}, {1.0, s}}).splitIntoEqualPieces(10);
    EXPECT_NO_THROW(ReducedBeam(pieces[3], ReductionOptions()));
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
