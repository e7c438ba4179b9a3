// A flexible arm composed with rigid joints: a rigid hub on a free pin, a flexible link clamped
// to it, an elbow pin at the link's tip body, and a rigid forearm with a payload, all under
// gravity. Undamped, so the printed total energy stays constant while the arm swings and
// vibrates. Flags: --duration S, --out PATH (CSV), --visualize.

#include <Simbody.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "flexbeam/FlexibleBeam.h"

int main(int argc, char** argv) {
    using namespace SimTK;
    double duration = 3;
    bool visualize = false;
    std::string out = "flexible_arm.csv";
    const char* usage =
        "usage: flexible_arm [--duration S] [--out PATH] [--visualize]\n";
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        if (flag == "--help") { std::cout << usage; return 0; }
        else if (flag == "--visualize") visualize = true;
        else if ((flag == "--duration" || flag == "--out") && i + 1 < argc) {
            const std::string v = argv[++i];
            if (flag == "--out") { out = v; continue; }
            char* end = nullptr;
            duration = std::strtod(v.c_str(), &end);
            if (v.empty() || *end != '\0' || !(duration > 0) || !std::isfinite(duration)) {
                std::cerr << "flexible_arm: --duration needs a positive number; got '" << v << "'\n" << usage;
                return 2;
            }
        } else {
            std::cerr << "flexible_arm: bad option '" << flag << "'\n" << usage;
            return 2;
        }
    }
    const std::string partial = out + ".partial";
    std::ofstream csv(partial);
    if (!csv) {
        std::cerr << "flexible_arm: cannot write '" << out << "' (use --out PATH)\n";
        return 1;
    }

    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::Gravity(forces, matter, -YAxis, 9.81);
    flexbeam::FlexibleBeamSubsystem beams(system);

    // Aluminium strip 1.2 m long, 40 mm wide in the plane of motion (x-y), 8 mm thick.
    const flexbeam::BeamSection strip =
        flexbeam::BeamSection::rectangle(7.0e10, 2.6e10, 2700, /*width*/ 0.04, /*height*/ 0.008);
    flexbeam::ReductionOptions options;
    options.normalModes = 3, options.variant = flexbeam::BeamVariant::Planar;
    options.axial = flexbeam::AxialModel::Inextensible;  // the examples' default
    const flexbeam::ReducedBeam link(1.2, strip, options);

    MobilizedBody::Pin hub(matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(2.0, Vec3(0), Inertia(0.02))), Transform());
    flexbeam::FlexibleBeam upperArm(beams, hub, Transform(), link);
    const double payload = 0.5;
    MobilizedBody::Pin elbow(upperArm.updTipBody(), Transform(),
                             Body::Rigid(MassProperties(0.3 + payload, Vec3(0.4 * payload / 0.8, 0, 0),
                                                        Inertia(0.001, 0.06, 0.06))),
                             Transform());
    std::unique_ptr<Visualizer> viz;
    if (visualize) {
        viz.reset(new Visualizer(system));
        system.addEventReporter(new Visualizer::Reporter(*viz, 1.0 / 30));
    }
    State state = system.realizeTopology();
    hub.setOneQ(state, 0, 0.3);
    elbow.setOneQ(state, 0, -0.6);

    RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(1e-7);
    integrator.initialize(state);
    csv << "t,hub_rad,elbow_rad,tip_x_m,tip_y_m,energy_J\n";
    csv.precision(10);
    system.realize(integrator.getState(), Stage::Dynamics);
    const double e0 = beams.calcEnergy(integrator.getState());
    double maxDrift = 0;
    for (int i = 0; i <= int(std::lround(duration / 0.01)); ++i) {
        const double t = 0.01 * i;
        while (integrator.getTime() < t) integrator.stepTo(t);
        const State& s = integrator.getState();
        system.realize(s, Stage::Report);  // the accepted state: the validity check runs here
        const Vec3 tip = elbow.findStationLocationInGround(s, Vec3(0.8, 0, 0));
        const double energy = beams.calcEnergy(s);
        maxDrift = std::max(maxDrift, std::abs(energy - e0));
        csv << t << ',' << hub.getOneQ(s, 0) << ',' << elbow.getOneQ(s, 0) << ',' << tip[0] << ','
            << tip[1] << ',' << energy << '\n';
        if (i % 10 == 0)
            std::printf("t=%5.2f s  hub %8.4f rad  elbow %8.4f rad  tip (%7.4f, %7.4f) m  "
                        "link bend %.2e rad  energy %.9f J\n",
                        t, hub.getOneQ(s, 0), elbow.getOneQ(s, 0), tip[0], tip[1],
                        upperArm.calcTipRotation(s), energy);
    }
    csv.close();
    if (!csv || std::rename(partial.c_str(), out.c_str()) != 0) {
        std::cerr << "flexible_arm: could not finish writing '" << out << "'\n";
        std::remove(partial.c_str());
        return 1;
    }
    std::printf("largest energy change %.3g J of %.6f J; wrote %s\n", maxDrift, e0, out.c_str());
    return 0;
}
