#include "RigidChainSpinUp.h"

#include <limits>
#include <stdexcept>

namespace flexbeam {
namespace benchmarks {
namespace {

using namespace SimTK;

// Classic benchmark data, shared with the flexible beam (SpinUp.h).
const double kLength = examples::kSpinUpLength, kArea = examples::kSpinUpArea,
             kSecondMoment = examples::kSpinUpSecondMoment, kDensity = examples::kSpinUpDensity;

}  // namespace

RigidChain addRigidChain(GeneralForceSubsystem& forces, MobilizedBody& hub, int segments,
                         double youngsModulus, double stiffnessDamping) {
    if (segments < 1)
        throw std::invalid_argument("segments must be at least 1; got " +
                                    std::to_string(segments));
    if (!(youngsModulus > 0))
        throw std::invalid_argument("youngsModulus must be positive");
    if (!(stiffnessDamping >= 0))
        throw std::invalid_argument("stiffnessDamping must be >= 0");
    const double h = kLength / segments, EI = youngsModulus * kSecondMoment;
    const double mass = kDensity * kArea * h;
    // Body frame at the segment's root end, segment along +x. A thin rod: m h^2/12 about y and z
    // through the midpoint (exact for the planar motion), 0 about its own axis (valid, and
    // irrelevant since the pins only turn about z).
    const Vec3 p_BC(h / 2, 0, 0);
    const Body::Rigid body(
        MassProperties(mass, p_BC, UnitInertia(0, h * h / 12, h * h / 12).shiftFromCentroid(p_BC)));

    RigidChain chain;
    chain.segmentLength = h;
    chain.tipStation = Vec3(h, 0, 0);
    chain.segments.reserve(segments);  // `parent` may refer to the last element
    for (int j = 0; j < segments; ++j) {
        MobilizedBody& parent = j == 0 ? hub : chain.segments.back();
        const Transform X_PF(Vec3(j == 0 ? 0 : h, 0, 0));  // hub origin, or the previous tip
        chain.segments.emplace_back(parent, X_PF, body, Transform());
        // Trapezoidal rule for 1/2 int EI kappa^2 dx (file comment of the header): the root
        // node has half the weight but its joint angle is only half the curvature times h.
        const double stiffness = (j == 0 ? 2 : 1) * EI / h;
        if (j == 0) chain.rootStiffness = stiffness;
        Force::MobilityLinearSpring(forces, chain.segments.back(), 0, stiffness, 0);
        if (stiffnessDamping > 0)
            Force::MobilityLinearDamper(forces, chain.segments.back(), 0, stiffnessDamping * stiffness);
    }
    return chain;
}

double RigidChain::calcRootMoment(const State& state) const {
    return rootStiffness * segments.front().getOneQ(state, 0);
}

RigidChainResult runRigidChainSpinUp(
    const RigidChainOptions& o, const std::function<void(const examples::SpinUpSample&)>& onSample) {
    if (o.segments < 1)
        throw std::invalid_argument("segments must be at least 1; got " +
                                    std::to_string(o.segments));

    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    // The hub's motion is prescribed, so its mass properties only need to be valid.
    MobilizedBody::Pin hub(matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1, Vec3(0), UnitInertia(1))), Transform());
    examples::prescribeSpinUp(hub, o.manoeuvre);
    const RigidChain chain =
        addRigidChain(forces, hub, o.segments, o.youngsModulus, o.stiffnessDamping);
    const MobilizedBody& tip = chain.segments.back();

    examples::SpinUpRun run = o.run;
    run.divergenceLimit = std::numeric_limits<double>::infinity();
    return examples::integrateSpinUp(
        system, run,
        [&](const State& s) {
            // Tip point in the hub (root) frame, which rotates with the prescribed angle.
            const Vec3 tipInHub = tip.findStationLocationInAnotherBody(s, chain.tipStation, hub);
            return examples::SpinUpSample{s.getTime(), tipInHub[1], tipInHub[0] - kLength,
                                          hub.getOneQ(s, 0), chain.calcRootMoment(s)};
        },
        onSample,
        [&](const State& s) {
            return examples::TipTransverseMotion{
                tip.findStationLocationInAnotherBody(s, chain.tipStation, hub)[1],
                tip.findStationVelocityInAnotherBody(s, chain.tipStation, hub)[1]};
        });
}

}  // namespace benchmarks
}  // namespace flexbeam
