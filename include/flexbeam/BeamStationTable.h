#ifndef FLEXBEAM_BEAM_STATION_TABLE_H_
#define FLEXBEAM_BEAM_STATION_TABLE_H_

/** @file
Blade stations from a plain CSV table (docs/theory.md §10): a header line naming the columns,
then one station per line, x increasing from 0 (the root). Lines that are empty or start with
'#' are skipped; fields may be padded with spaces. SI units; the columns are BeamSection's
members:

    x                   required  [m]
    axialStiffness      required  EA [N]
    torsionalStiffness  required  GJ [N m^2]
    bendingStiffness2   required  EI about p2 [N m^2]
    bendingStiffness3   required  EI about p3 [N m^2]
    massPerLength       required  [kg/m]
    rotaryInertia2      optional  [kg m], about p2 through the centroid (default 0)
    rotaryInertia3      optional  [kg m], about p3 through the centroid (default 0)
    twist               optional  [rad] (or twistDegrees [deg], not both; default 0)
    centroidOffset2     optional  [m] (default 0)
    centroidOffset3     optional  [m] (default 0)

A leading UTF-8 byte-order mark is skipped. Any other column, a missing required one, a row
with the wrong number of fields, a field that is not a number in full (an embedded NUL
included), x not increasing, a property out of its range (BeamSection::validate; twistDegrees
in degrees), or a centroid offset beyond the beam's length (the last x) throws
std::invalid_argument naming the source, the line and the column; bytes that do not print
are shown as \\xNN. */

#include <istream>
#include <string>
#include <vector>

#include "flexbeam/BeamSection.h"

namespace flexbeam {

/** The stations of the table read from `in`; `source` names it in error messages. */
std::vector<BeamStation> readBeamStationTable(std::istream& in, const std::string& source);
/** The stations of the file at `path` (throws std::invalid_argument if it is a directory or
cannot be read). */
std::vector<BeamStation> readBeamStationTable(const std::string& path);

}  // namespace flexbeam

#endif  // FLEXBEAM_BEAM_STATION_TABLE_H_
