// A flexible arm composed with rigid joints: a rigid hub on a free pin, a flexible link clamped
// to it, an elbow pin at the link's tip body, and a rigid forearm with a payload, all under
// gravity. Undamped, so the printed total energy stays constant while the arm swings and
// vibrates. Run with --help for the flags; exit status as CommandLine.h.

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "AtomicOutputFile.h"
#include "CommandLine.h"
#include "ReportLoop.h"
#include "Visualization.h"
#include "flexbeam/FlexibleBeam.h"

int main(int argc, char** argv) {
    using namespace SimTK;
    using namespace flexbeam::examples;
    double duration = 3;
    bool visualize = false;
    std::string out = "flexible_arm.csv";
    CommandLine command("flexible_arm",
                        "A swinging arm: rigid hub, flexible link, elbow pin, rigid forearm.");
    command.addNumber("--duration", duration, NumberRange::positive(1e5), "simulated time [s]");
    command.addOutputPath("--out", out, "CSV output");
    command.addSwitch("--visualize", visualize, "show the run in simbody-visualizer");

    return runExample(command, argc, argv, [&] {
        AtomicOutputFile csv(out, "--out");  // fails here, before simulating, if unwritable
        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        Force::Gravity(forces, matter, -YAxis, 9.81);
        flexbeam::FlexibleBeamSubsystem beams(system);

        // Aluminium strip 1.2 m long, 40 mm wide in the plane of motion (x-y), 8 mm thick.
        const flexbeam::BeamSection strip = flexbeam::BeamSection::rectangle(
            7.0e10, 2.6e10, 2700, /*width*/ 0.04, /*height*/ 0.008);
        flexbeam::ReductionOptions options;  // the library's recommended model...
        options.normalModes = 3, options.variant = flexbeam::BeamVariant::Planar;
        options.tip = flexbeam::TipAttachment::Body;  // ...for a tip that carries the elbow
        const flexbeam::ReducedBeam link(1.2, strip, options);

        MobilizedBody::Pin hub(matter.Ground(), Transform(),
                               Body::Rigid(MassProperties(2.0, Vec3(0), Inertia(0.02))),
                               Transform());
        flexbeam::FlexibleBeam upperArm(beams, hub, Transform(), link);
        const double payload = 0.5;
        MobilizedBody::Pin elbow(
            upperArm.updTipBody(), Transform(),
            Body::Rigid(MassProperties(0.3 + payload, Vec3(0.4 * payload / 0.8, 0, 0),
                                       Inertia(0.001, 0.06, 0.06))),
            Transform());
        std::unique_ptr<Visualizer> viz;
        if (visualize) viz = startVisualizer(system);
        State state = system.realizeTopology();
        hub.setOneQ(state, 0, 0.3);
        elbow.setOneQ(state, 0, -0.6);

        RungeKuttaMersonIntegrator integrator(system);
        integrator.setAccuracy(1e-7);
        integrator.initialize(state);
        csv.stream() << "t,hub_rad,elbow_rad,tip_x_m,tip_y_m,energy_J\n";
        csv.stream().precision(10);
        system.realize(integrator.getState(), Stage::Dynamics);
        const double e0 = beams.calcEnergy(integrator.getState());
        double maxDrift = 0;
        long long report = 0;
        integrateWithReports(system, integrator, duration, 0.01, [&](const State& s) {
            if (viz) viz->report(s);
            const Vec3 tip = elbow.findStationLocationInGround(s, Vec3(0.8, 0, 0));
            const double energy = beams.calcEnergy(s);
            maxDrift = std::max(maxDrift, std::abs(energy - e0));
            csv.stream() << s.getTime() << ',' << hub.getOneQ(s, 0) << ',' << elbow.getOneQ(s, 0)
                         << ',' << tip[0] << ',' << tip[1] << ',' << energy << '\n';
            if (report++ % 10 == 0)
                std::printf("t=%5.2f s  hub %8.4f rad  elbow %8.4f rad  tip (%7.4f, %7.4f) m  "
                            "link bend %.2e rad  energy %.9f J\n",
                            s.getTime(), hub.getOneQ(s, 0), elbow.getOneQ(s, 0), tip[0], tip[1],
                            upperArm.calcTipRotation(s), energy);
            return true;
        });
        csv.commit();
        std::printf("largest energy change %.3g J of %.6f J; wrote %s\n", maxDrift, e0,
                    out.c_str());
        return int(kExitSuccess);
    });
}
