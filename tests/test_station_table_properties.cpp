// Properties of station tables on random blades (fixed seeds, so deterministic):
//  - resampling: a table whose properties vary linearly between coarse stations, given again
//    with extra stations inside those linear segments (every grid point, one random point, or
//    a point 1e-9 m past a station), is the same beam. On a grid of dyadic spacing that is
//    also every table's element size, every table gets the same elements (no node moves, and
//    the near station is folded into its node), so the clamped frequencies agree to round-off;
//  - coarsening: a smooth blade given at every grid point or at every fourth one differs only
//    by the interpolation error of its properties, and the finite-element eigenvalues obey
//    the Courant-Fischer bound that error implies: if at every quadrature point the stiffnesses
//    of one are within [kmin, kmax] times the other's and the inertias within [mmin, mmax],
//    each eigenvalue omega^2 is within [kmin / mmax, kmax / mmin] times the other's.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "FiniteElementMesh.h"
#include "GaussQuadrature.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

// The grid: 16 cells of 1/8 m (exact in binary), a 2 m blade, one element per cell.
constexpr double kCell = 0.125;
constexpr int kCells = 16;

double uniform(std::mt19937& gen, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen);
}

BeamSection randomSection(std::mt19937& gen, bool twisted) {
    BeamSection s;
    s.axialStiffness = uniform(gen, 1e6, 1e7);
    s.torsionalStiffness = uniform(gen, 1e2, 1e3);
    s.bendingStiffness2 = uniform(gen, 1e3, 5e3);
    s.bendingStiffness3 = uniform(gen, 2e3, 2e4);
    s.massPerLength = uniform(gen, 1, 5);
    s.rotaryInertia2 = uniform(gen, 1e-4, 1e-3);
    s.rotaryInertia3 = uniform(gen, 1e-4, 5e-3);
    s.twist = twisted ? uniform(gen, -0.6, 0.6) : 0;
    s.centroidOffset2 = uniform(gen, -0.02, 0.02);
    s.centroidOffset3 = uniform(gen, -0.02, 0.02);
    return s;
}

/** Stations at the root, 2 or 3 random interior grid points and the tip. */
std::vector<BeamStation> randomCoarseTable(std::mt19937& gen, bool twisted) {
    std::vector<int> cells{0, kCells};
    const int interior = 2 + int(gen() % 2);
    while (int(cells.size()) < interior + 2) {
        const int c = 1 + int(gen() % (kCells - 1));
        if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
    }
    std::sort(cells.begin(), cells.end());
    std::vector<BeamStation> stations;
    for (int c : cells) stations.push_back({c * kCell, randomSection(gen, twisted)});
    return stations;
}

/** `stations` with a station added at each x of `extra` (inside the beam), its section the
linear interpolation the table means there. */
std::vector<BeamStation> withStationsAt(std::vector<BeamStation> stations,
                                        const std::vector<double>& extra) {
    for (double x : extra) {
        const auto next = std::upper_bound(
            stations.begin(), stations.end(), x,
            [](double value, const BeamStation& s) { return value < s.x; });
        const BeamStation& a = *(next - 1);
        const BeamStation& b = *next;
        const BeamStation added{x, BeamSection::interpolate(a.section, b.section,
                                                            (x - a.x) / (b.x - a.x))};
        stations.insert(next, added);
    }
    return stations;
}

bool isStation(const std::vector<BeamStation>& stations, double x) {
    for (const BeamStation& s : stations)
        if (s.x == x) return true;
    return false;
}

void expectSameBeam(const std::vector<BeamStation>& coarse, const std::vector<BeamStation>& fine,
                    const ReductionOptions& o) {
    const ReducedBeam a(BeamDefinition::fromStations(coarse), o);
    const ReducedBeam b(BeamDefinition::fromStations(fine), o);
    ASSERT_EQ(a.getNumClampedFrequencies(), b.getNumClampedFrequencies());
    const int n = a.getNumClampedFrequencies();
    const Eigen::VectorXd fa = a.calcClampedFrequencies(n), fb = b.calcClampedFrequencies(n);
    // Round-off only: the sections at the quadrature points differ in their last bits (the
    // interpolation is done once or twice), and the eigensolution amplifies that by its
    // conditioning (the Craig-Bampton top frequencies are 1e3 times the lowest).
    for (int i = 0; i < n; ++i) EXPECT_NEAR(fb(i), fa(i), 1e-10 * fa(i)) << "frequency " << i;
    EXPECT_NEAR(b.getMass(), a.getMass(), 1e-14 * a.getMass());
}

TEST(StationTableProperties, StationsInsideALinearSegmentChangeNothing) {
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
        std::mt19937 gen(seed);
        const bool planar = seed > 4;  // a planar beam cannot be twisted
        ReductionOptions o = ReductionOptions::paper();
        o.elements = kCells;
        o.variant = planar ? BeamVariant::Planar : BeamVariant::Spatial;
        const std::vector<BeamStation> coarse = randomCoarseTable(gen, !planar);
        SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(coarse.size()) +
                     " coarse stations");
        // Every grid point: a station per element.
        std::vector<double> grid;
        for (int c = 1; c < kCells; ++c)
            if (!isStation(coarse, c * kCell)) grid.push_back(c * kCell);
        expectSameBeam(coarse, withStationsAt(coarse, grid), o);
        // One grid point.
        expectSameBeam(coarse, withStationsAt(coarse, {grid[gen() % grid.size()]}), o);
        // 1e-9 m past an interior coarse station: folded into its node.
        const double near = coarse[1 + gen() % (coarse.size() - 2)].x + 1e-9;
        expectSameBeam(coarse, withStationsAt(coarse, {near}), o);
    }
}

// --- coarsening -----------------------------------------------------------------------------

/** A smooth blade: every stiffness and inertia a positive random wave along x, the twist
linear in x (so that every table of it has the same twist everywhere), offsets zero (so that
the section's inertia is a positive scaling in its principal axes). */
struct SmoothBlade {
    struct Wave {
        double mean, amplitude, rate, phase;
        double at(double x) const { return mean * (1 + amplitude * std::sin(rate * x + phase)); }
    };
    std::vector<Wave> waves;  // EA, GJ, EI2, EI3, m, I2, I3
    double twistAtRoot, twistRate;

    explicit SmoothBlade(std::mt19937& gen) {
        const double means[] = {5e6, 5e2, 3e3, 1e4, 3, 5e-4, 2e-3};
        for (double mean : means)
            waves.push_back({mean, uniform(gen, 0.1, 0.4), uniform(gen, 0.5, 2.0),
                             uniform(gen, 0, 6.28)});
        twistAtRoot = uniform(gen, -0.5, 0.5), twistRate = uniform(gen, -0.3, 0.3);
    }
    BeamSection at(double x) const {
        BeamSection s;
        double* properties[] = {&s.axialStiffness, &s.torsionalStiffness, &s.bendingStiffness2,
                                &s.bendingStiffness3, &s.massPerLength, &s.rotaryInertia2,
                                &s.rotaryInertia3};
        for (std::size_t i = 0; i < waves.size(); ++i) *properties[i] = waves[i].at(x);
        s.twist = twistAtRoot + twistRate * x;
        return s;
    }
    std::vector<BeamStation> table(int cellsPerStation) const {
        std::vector<BeamStation> stations;
        for (int c = 0; c <= kCells; c += cellsPerStation) stations.push_back({c * kCell, at(c * kCell)});
        return stations;
    }
};

Eigen::VectorXd eigenvalues(const model::FiniteElementMesh& mesh) {
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
        mesh.getStiffnessMatrix(), mesh.getMassMatrix());
    return solver.eigenvalues();
}

TEST(StationTableProperties, CoarserStationsChangeTheEigenvaluesWithinTheirInterpolationError) {
    for (unsigned seed : {11u, 12u, 13u}) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        std::mt19937 gen(seed);
        const SmoothBlade blade(gen);
        const BeamDefinition fine = BeamDefinition::fromStations(blade.table(1));
        const BeamDefinition coarse = BeamDefinition::fromStations(blade.table(4));
        const model::FiniteElementMesh a(fine, kCells, BeamVariant::Spatial);
        const model::FiniteElementMesh b(coarse, kCells, BeamVariant::Spatial);
        // The ratios fine / coarse of the stiffnesses and of the inertias at the quadrature
        // points (the same points: both meshes have an element per cell).
        double kmin = 1e300, kmax = 0, mmin = 1e300, mmax = 0;
        for (int e = 0; e < kCells; ++e) {
            ASSERT_EQ(a.getElementStart(e), b.getElementStart(e));
            const auto pa = a.sectionQuadrature(e, model::gaussLegendre5());
            const auto pb = b.sectionQuadrature(e, model::gaussLegendre5());
            for (std::size_t k = 0; k < pa.size(); ++k) {
                ASSERT_EQ(pa[k].x, pb[k].x);
                const BeamSection sa = a.sectionAt(pa[k]), sb = b.sectionAt(pb[k]);
                ASSERT_NEAR(sa.twist, sb.twist, 1e-15);
                for (double r : {sa.axialStiffness / sb.axialStiffness,
                                 sa.torsionalStiffness / sb.torsionalStiffness,
                                 sa.bendingStiffness2 / sb.bendingStiffness2,
                                 sa.bendingStiffness3 / sb.bendingStiffness3})
                    kmin = std::min(kmin, r), kmax = std::max(kmax, r);
                for (double r : {sa.massPerLength / sb.massPerLength,
                                 sa.rotaryInertia2 / sb.rotaryInertia2,
                                 sa.rotaryInertia3 / sb.rotaryInertia3})
                    mmin = std::min(mmin, r), mmax = std::max(mmax, r);
            }
        }
        // The interpolation error is what a wave sampled every half metre leaves: a few %.
        EXPECT_GT(kmax / mmin - kmin / mmax, 1e-3);
        EXPECT_LT(kmax / mmin - kmin / mmax, 0.2);
        const Eigen::VectorXd la = eigenvalues(a), lb = eigenvalues(b);
        for (int i = 0; i < int(la.size()); ++i) {
            EXPECT_GE(la(i), lb(i) * kmin / mmax * (1 - 1e-12)) << "eigenvalue " << i;
            EXPECT_LE(la(i), lb(i) * kmax / mmin * (1 + 1e-12)) << "eigenvalue " << i;
        }
    }
}

}  // namespace
}  // namespace flexbeam
