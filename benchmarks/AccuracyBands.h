#ifndef FLEXBEAM_BENCHMARKS_ACCURACY_BANDS_H_
#define FLEXBEAM_BENCHMARKS_ACCURACY_BANDS_H_

/** @file
The benchmark's rows and how a band's cheapest row is chosen (docs/simbody.md §8.1): by its own
error against the reference, and, for the headline, only if its refinements are in the band too,
so that a cancellation of errors cannot win a band.

A row may also hold runs of the same model at accuracies a few per cent either side of its own
(`nearby`). An integrator's step count is chaotic where its step-size control sits at a
stability bound or a tolerance threshold: on the spin-up, two beams in CPodes take 205 steps at
accuracy 1e-4 and 1485 and 1312 at 0.95e-4 and 1.05e-4. One run then measures luck, not the
cost of the setting. With nearby runs, a row's cost is the median of its runs' times
(typicalSeconds) and its error the worst of their errors (worstError): a setting counts for a
band only if it stays in it at every accuracy tried, at the cost it typically has there. */

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace flexbeam {
namespace benchmarks {

/** A run of a row's model at a nearby accuracy (Row::nearby). */
struct NearbyRun {
    double accuracyFactor = 1;  ///< its accuracy over the row's
    int steps = 0;
    double seconds = 0, maxDeflection = 0;
    bool diverged = false;
    double givenError = 0;  ///< as Row::givenError, when the row's errorGiven
    double requiredError = 0;  ///< as Row::requiredError
};

/** One measured spin-up. */
struct Row {
    std::string model, configuration;
    int states = 0, steps = 0, runs = 0;
    double seconds = 0, maxDeflection = 0, timeOfMax = 0;
    bool diverged = false;
    /** The discretization, for finding a row's refinements (refinementsOf): FlexBeam's
    beams and modes per beam (segments 0), or the chain's segments (beams 0). */
    int beams = 0, modes = 0, segments = 0;
    /** FlexBeam's ReductionOptions::fieldOrder. A row beyond second order is one beam (its
    field is built for one beam, not a series), so its field's next order and twice its
    elements stand for twice the beams among its refinements (refinementsOf). */
    int fieldOrder = 2;
    int elements = 0;  ///< FlexBeam's finite elements per beam (0 for the chain)
    double accuracy = 1e-6;
    /** What is refined: rows refine each other only within one family (e.g. FlexBeam's
    second-order inextensible beam built from 12 elements, or the rigid chain). */
    std::string family = "";
    /** Set when the row has no single deflection to compare: its error, already measured
    against its own references (the spatial blade's larger of the flap and lag errors). It then
    stands for |maxDeflection - reference| / |reference| everywhere below. */
    bool errorGiven = false;
    double givenError = 0;
    /** The same model at nearby accuracies (file comment); empty: the row's own run alone
    decides. */
    std::vector<NearbyRun> nearby = {};
    /** A second error that every band requires besides its own, at one fixed tolerance: the
    row passes a band only if the worst of its own run's and its nearby runs' requiredError is
    within requiredTolerance (meetsRequirement; the spatial blade's slow tip-twist RMS error,
    within 3 %). Its refinements are not held to it. Infinity: nothing required. */
    double requiredError = 0;
    double requiredTolerance = std::numeric_limits<double>::infinity();
    /** Runs the case again at its accuracy times the factor (for timing only): the speed
    ratios re-time a band's two rows alternately (Timing.h, timeAlternately), each at the
    accuracy of its typical run (typicalAccuracyFactor). */
    std::function<void(double accuracyFactor)> rerun = nullptr;
};

/** |maxDeflection - reference| / |reference|, or the row's givenError: its own run's. */
double relativeError(const Row& row, double reference);

/** The largest relative error of the row's own run and its nearby runs: infinity if one
diverged, NaN if one is NaN (NaN wins over infinity; neither passes a band). */
double worstError(const Row& row, double reference);

/** The largest requiredError of the row's own run and its nearby runs (NaN if one is NaN). */
double worstRequiredError(const Row& row);

/** Whether worstRequiredError is within requiredTolerance (always, with an infinite one). */
bool meetsRequirement(const Row& row);

/** The median of the times of the row's own run and its nearby runs: its own with none. */
double typicalSeconds(const Row& row);

/** The accuracy factor of the run whose time is typicalSeconds (1: the row's own run); with an
even number of runs, where the median falls between two, of the run nearest it (the row's own
on a tie). The benchmark always has one or three. */
double typicalAccuracyFactor(const Row& row);

/** The step counts of the nearby runs, e.g. "1485,1312", or "-" without any. */
std::string describeNearbySteps(const Row& row);

/** The rows that refine `r`'s discretization once, each as a user without a reference would
check convergence: for FlexBeam the same beams with one more mode and twice the beams with the
same modes; for the chain twice the segments; and for a row at a looser integrator accuracy the
same model at the default 1e-6. A FlexBeam row whose field is beyond second order (one beam)
is refined by the field's next order and by twice its finite elements in place of twice the
beams, which refines both the field's geometric truncation and the mesh; the next order
refines the truncation, which is what one beam's error is (docs/theory.md §13), and the
elements the mesh. Each is, among the rows of
`r`'s family measured at accuracy 1e-6 in any integrator setting, the worst against the
reference (a diverged row, else the largest error: the strictest check), or nullptr when none
was measured. */
std::vector<const Row*> refinementsOf(const Row& r, const std::vector<Row>& rows,
                                      double reference);

/** Whether `r` and each of its refinements are within `tolerance` of the reference, each by
its worstError, and `r` meetsRequirement: a row that is accurate only by a cancellation of errors (one beam without
normal modes is, see docs/simbody.md §8.1) does not pass, since a refinement leaves the band;
nor does one that is in the band at its own accuracy only. */
bool convergedWithin(const Row& r, const std::vector<Row>& rows, double reference,
                     double tolerance);

/** The row of `candidates` with the least typicalSeconds that is convergedWithin the band
(refinements looked up in `all`), or nullptr. */
const Row* cheapestConvergedWithin(const std::vector<Row>& candidates, const std::vector<Row>& all,
                                   double reference, double tolerance);

/** The refinements of `r` and their errors, for the printout. */
std::string describeRefinements(const Row& r, const std::vector<Row>& rows, double reference);

/** The row with the least typicalSeconds whose worstError is within `tolerance` and that
meetsRequirement, or nullptr. */
const Row* cheapestWithin(const std::vector<Row>& rows, double reference, double tolerance);

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_ACCURACY_BANDS_H_
