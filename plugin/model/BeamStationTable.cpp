#include "flexbeam/BeamStationTable.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "NumberText.h"

namespace flexbeam {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

struct Column {
    const char* name;
    bool required;
};

// The columns a table may have, in the order they are documented.
const Column kColumns[] = {
    {"x", true},                  {"axialStiffness", true},   {"torsionalStiffness", true},
    {"bendingStiffness2", true},  {"bendingStiffness3", true}, {"massPerLength", true},
    {"rotaryInertia2", false},    {"rotaryInertia3", false},   {"twist", false},
    {"twistDegrees", false},      {"centroidOffset2", false},  {"centroidOffset3", false}};

std::string trim(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos) return "";
    const auto last = text.find_last_not_of(" \t\r");
    return text.substr(first, last - first + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(trim(field));
    if (!line.empty() && line.back() == ',') fields.push_back("");
    return fields;
}

/** `text` with every byte outside printable ASCII written as \xNN: a NUL, a byte-order mark
or a control character in a field must show in the message, not vanish from it. */
std::string visible(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const unsigned char byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            out += c;
        } else {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02X", unsigned(byte));
            out += escaped;
        }
    }
    return out;
}

/** The UTF-8 byte-order mark some editors put at the start of a file: not part of the table. */
const std::string kUtf8Bom = "\xEF\xBB\xBF";

/** A twistDegrees value within BeamSection::kMaxTwist once converted, checked here so that
the error names the column and the value as the table gives them (in degrees). */
void checkTwistDegrees(const std::string& context, double degrees, const std::string& typed) {
    if (!(std::isfinite(degrees) && std::abs(degrees * kDegree) <= BeamSection::kMaxTwist))
        throw std::invalid_argument(context + ": column twistDegrees must be finite, within +-" +
                                    toText(BeamSection::kMaxTwist / kDegree) + " deg (" +
                                    toText(BeamSection::kMaxTwist) + " rad); got " +
                                    visible(typed) + " deg");
}

bool isSkipped(const std::string& line) {
    const std::string t = trim(line);
    return t.empty() || t[0] == '#';
}

void set(BeamStation& station, const std::string& column, double value) {
    BeamSection& s = station.section;
    if (column == "x") station.x = value;
    else if (column == "axialStiffness") s.axialStiffness = value;
    else if (column == "torsionalStiffness") s.torsionalStiffness = value;
    else if (column == "bendingStiffness2") s.bendingStiffness2 = value;
    else if (column == "bendingStiffness3") s.bendingStiffness3 = value;
    else if (column == "massPerLength") s.massPerLength = value;
    else if (column == "rotaryInertia2") s.rotaryInertia2 = value;
    else if (column == "rotaryInertia3") s.rotaryInertia3 = value;
    else if (column == "twist") s.twist = value;
    else if (column == "twistDegrees") s.twist = value * kDegree;
    else if (column == "centroidOffset2") s.centroidOffset2 = value;
    else if (column == "centroidOffset3") s.centroidOffset3 = value;
}

}  // namespace

std::vector<BeamStation> readBeamStationTable(std::istream& in, const std::string& source) {
    std::string line;
    int lineNumber = 0;
    const auto where = [&] { return source + " line " + std::to_string(lineNumber) + ": "; };

    std::vector<std::string> header;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (lineNumber == 1 && line.compare(0, kUtf8Bom.size(), kUtf8Bom) == 0)
            line.erase(0, kUtf8Bom.size());
        if (isSkipped(line)) continue;
        header = splitFields(line);
        break;
    }
    if (header.empty())
        throw std::invalid_argument(source + ": no header line (the station table is empty)");
    std::map<std::string, int> present;
    for (const std::string& name : header) {
        bool known = false;
        for (const Column& c : kColumns) known = known || name == c.name;
        if (!known) {
            std::string list;
            for (const Column& c : kColumns) list += std::string(list.empty() ? "" : ", ") + c.name;
            throw std::invalid_argument(where() + "unknown column \"" + visible(name) +
                                        "\"; the columns are " + list);
        }
        if (present.count(name))
            throw std::invalid_argument(where() + "column " + visible(name) + " appears twice");
        present[name] = 1;
    }
    for (const Column& c : kColumns)
        if (c.required && !present.count(c.name))
            throw std::invalid_argument(where() + "the required column " + std::string(c.name) +
                                        " is missing");
    if (present.count("twist") && present.count("twistDegrees"))
        throw std::invalid_argument(where() + "give twist [rad] or twistDegrees [deg], not both");

    std::vector<BeamStation> stations;
    std::vector<int> stationLines;  // for the errors found once the length is known
    while (std::getline(in, line)) {
        ++lineNumber;
        if (isSkipped(line)) continue;
        const std::vector<std::string> fields = splitFields(line);
        if (fields.size() != header.size())
            throw std::invalid_argument(where() + "expected " + std::to_string(header.size()) +
                                        " fields (as the header), got " +
                                        std::to_string(fields.size()));
        BeamStation station;
        const std::string context = where() + "station " + std::to_string(stations.size());
        for (std::size_t i = 0; i < fields.size(); ++i) {
            char* end = nullptr;
            const double value = std::strtod(fields[i].c_str(), &end);
            // The whole field must be read: strtod stops at an embedded NUL as at the end.
            if (fields[i].empty() || end != fields[i].c_str() + fields[i].size())
                throw std::invalid_argument(where() + "column " + std::to_string(i + 1) + " (" +
                                            header[i] + "): \"" + visible(fields[i]) +
                                            "\" is not a number");
            if (header[i] == "twistDegrees") checkTwistDegrees(context, value, fields[i]);
            set(station, header[i], value);
        }
        station.section.validate(context);
        if (stations.empty() && station.x != 0)
            throw std::invalid_argument(context + ": column x: the first station must be the "
                                        "root, x = 0; got " + toText(station.x));
        if (!stations.empty() && !(std::isfinite(station.x) && station.x > stations.back().x))
            throw std::invalid_argument(context + ": column x must increase from station to "
                                        "station; got " + toText(station.x) + " after " +
                                        toText(stations.back().x));
        stations.push_back(station);
        stationLines.push_back(lineNumber);
    }
    if (stations.size() < 2)
        throw std::invalid_argument(source + ": a beam needs at least two stations (root and "
                                    "tip); got " + std::to_string(stations.size()));
    for (std::size_t i = 0; i < stations.size(); ++i)
        stations[i].section.validateCentroidOffsets(
            source + " line " + std::to_string(stationLines[i]) + ": station " +
                std::to_string(i),
            stations.back().x);
    return stations;
}

std::vector<BeamStation> readBeamStationTable(const std::string& path) {
    // A directory opens as a stream on some systems and then reads as empty: name it.
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
        throw std::invalid_argument("readBeamStationTable: \"" + path + "\" is a directory, "
                                    "not a regular readable file; give the station table's file");
    std::ifstream file(path);
    if (!file)
        throw std::invalid_argument("readBeamStationTable: cannot open \"" + path +
                                    "\" for reading");
    std::vector<BeamStation> stations = readBeamStationTable(file, path);
    if (file.bad())
        throw std::invalid_argument("readBeamStationTable: reading \"" + path + "\" failed");
    return stations;
}

BeamDefinition BeamDefinition::fromStationTable(const std::string& path,
                                                const BeamDamping& damping) {
    return fromStations(readBeamStationTable(path), damping);
}

}  // namespace flexbeam
