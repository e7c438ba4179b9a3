#ifndef FLEXBEAM_EXAMPLES_MODEL_SIZE_H_
#define FLEXBEAM_EXAMPLES_MODEL_SIZE_H_

// What the examples refuse to build: a reduction that would take minutes (issue #29, item 11).

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace flexbeam {
namespace examples {

/** Throws std::invalid_argument, with the reason, when a beam of `elements` finite elements
reduced to `coordinates` (boundary plus normal modes, described by `breakdown`) would take more
than a few seconds to build. Its second-order inertia invariants cost about elements x
coordinates^4 operations and coordinates^4 memory (measured on one core: 66 coordinates take
1 GB, and 49 s at 100 elements; 36 coordinates at 50 elements, 2 s), and the examples build
each beam again at every spin point: `campbell --elements 200 --modes 20 --torsion-modes 20`
ran for more than a minute, and would have for twenty. */
inline void checkModelSize(int elements, int coordinates, const std::string& breakdown) {
    constexpr double kMaxCost = 1.5e8;  // about 4 s per beam on one core
    const double cost = double(elements) * std::pow(double(coordinates), 4);
    if (cost <= kMaxCost) return;
    std::ostringstream text;
    text << "elements (" << elements << ") with " << coordinates << " coordinates per beam ("
         << breakdown << ") make a model that takes minutes to build: its second-order inertia "
            "invariants cost about elements x coordinates^4 = "
         << cost << " (" << coordinates << " coordinates: about " << cost * 2.6e-8
         << " s per beam on one core, again at every spin point, and "
         << std::pow(coordinates / 66.0, 4) << " GB); the examples take at most " << kMaxCost
         << ": use fewer elements or fewer modes per beam (more beams in series, each with fewer "
            "modes, cost less)";
    throw std::invalid_argument(text.str());
}

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_MODEL_SIZE_H_
