// Campbell diagram of a uniform rotating cantilever (root on a hub spinning at constant Omega
// about b3, normal to the beam; zero hub radius): natural frequencies of the reduced model
// linearized about the steady spinning state, for dimensionless spin
// delta = Omega / sqrt(EI / (rho A L^4)) from 0 to 12. Flap is the motion out of the rotation
// plane (w, along b3), lag the motion in it (v, with the axial u it couples to by Coriolis).
// lambda = omega / sqrt(EI / (rho A L^4)). Known: lambda(0) = 3.5160, 22.0345; flap
// omega^2 ~ omega_0^2 + 1.193 Omega^2 at small delta; lag softer (0.193).
//
// The steady state q* solves K_eff q* = f_q(0) exactly (f_q is affine in q at qdot = 0);
// K_eff = -df_q/dq and the Coriolis matrix G = df_q/dqdot are read from
// ReducedBeam::calcDynamics by central differences (exact: f_q is affine in q and quadratic in
// qdot), and the frequencies come from the state-space form of M qddot - G qdot + K_eff q = 0.
// Flap uses the spatial beam, lag the planar one (the same EI), so that the two families never
// mix through the Omega = 0 degeneracy.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "flexbeam/ReducedBeam.h"

namespace {

using flexbeam::ReducedBeam;

Eigen::VectorXd elasticForce(const ReducedBeam& beam, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qdot, double spin) {
    flexbeam::FrameMotion frame;
    frame.angularVelocity = Eigen::Vector3d(0, 0, spin);
    return beam.calcDynamics(q, qdot, frame).force.tail(beam.getNumCoordinates());
}

/** Lowest circular frequencies about the steady state, ascending. */
std::vector<double> frequencies(const ReducedBeam& beam, double spin) {
    const int n = beam.getNumCoordinates();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd K(n, n), G(n, n);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {  // K_eff does not depend on q (f_q affine): linearize at 0
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j) * h;
        K.col(j) = -(elasticForce(beam, e, zero, spin) - elasticForce(beam, -e, zero, spin)) / (2 * h);
    }
    const Eigen::VectorXd steady = K.ldlt().solve(elasticForce(beam, zero, zero, spin));
    for (int j = 0; j < n; ++j) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j) * h;
        G.col(j) = (elasticForce(beam, steady, e, spin) - elasticForce(beam, steady, -e, spin)) / (2 * h);
    }
    const Eigen::MatrixXd Minv = beam.calcMassMatrix(steady).bottomRightCorner(n, n).inverse();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Minv * K;
    A.bottomRightCorner(n, n) = Minv * G;
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    std::vector<double> omegas;
    for (int i = 0; i < lambda.size(); ++i)
        if (lambda(i).imag() > 1e-9) omegas.push_back(lambda(i).imag());
    std::sort(omegas.begin(), omegas.end());
    if (omegas.size() < 2) throw std::runtime_error("campbell: fewer than two vibration modes found");
    return omegas;
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = "campbell.csv";
    int modes = 4, elements = 16;
    const char* usage =
        "usage: campbell [--modes K] [--elements N] [--out PATH]\n"
        "  --modes K      normal modes of the reduced beam (default 4)\n"
        "  --elements N   finite elements used to build it (default 16)\n"
        "  --out PATH     CSV output (default campbell.csv in the working directory)\n";
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string flag = argv[i];
            const auto count = [&](int lo, int hi) {
                if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
                const std::string v = argv[++i];
                char* end = nullptr;
                const long x = std::strtol(v.c_str(), &end, 10);
                if (v.empty() || *end != '\0' || x < lo || x > hi)
                    throw std::invalid_argument(flag + " needs a whole number in [" +
                                                std::to_string(lo) + ", " + std::to_string(hi) +
                                                "]; got '" + v + "'");
                return int(x);
            };
            if (flag == "--help") { std::cout << usage; return 0; }
            else if (flag == "--modes") modes = count(2, 20);
            else if (flag == "--elements") elements = count(2, 200);
            else if (flag == "--out") {
                if (i + 1 >= argc) throw std::invalid_argument("--out needs a value");
                out = argv[++i];
            } else throw std::invalid_argument("unknown option '" + flag + "'");
        }
    } catch (const std::exception& e) {
        std::cerr << "campbell: " << e.what() << "\n" << usage;
        return 2;
    }
    const std::string partial = out + ".partial";
    std::ofstream csv(partial);
    if (!csv) {
        std::cerr << "campbell: cannot write the output file '" << out
                  << "' (use --out PATH with a writable location)\n";
        return 1;
    }
    // Unit beam: EI = rho A = L = 1, so lambda = omega and delta = Omega.
    flexbeam::BeamSection s;
    s.axialStiffness = 1e5, s.torsionalStiffness = 1.0;
    // A trace of rotary inertia (1e-6 of rho A L^2) gives the twist its mass; it moves the
    // bending frequencies by ~1e-6.
    s.massPerLength = 1.0, s.rotaryInertia2 = s.rotaryInertia3 = 1e-6;
    flexbeam::BeamSection flapSection = s, lagSection = s;
    // The spatial (flap) beam is made stiff in the plane (EI3 = 1e4) so that its lowest
    // frequencies are the flap family over the whole diagram.
    flapSection.bendingStiffness2 = 1.0, flapSection.bendingStiffness3 = 1e4;
    lagSection.bendingStiffness3 = 1.0, lagSection.bendingStiffness2 = 1e4;
    flexbeam::ReductionOptions o;
    o.elements = elements, o.normalModes = modes;
    const ReducedBeam flap(1.0, flapSection, o);
    o.variant = flexbeam::BeamVariant::Planar;
    const ReducedBeam lag(1.0, lagSection, o);

    csv << "spin_rad_s,delta,mode,direction,frequency_rad_s,lambda\n";
    csv.precision(10);
    std::printf("%6s %10s %10s %10s %10s\n", "delta", "flap1", "flap2", "lag1", "lag2");
    try {
    for (int step = 0; step <= 24; ++step) {
        const double delta = 0.5 * step;
        // Flap: the spatial beam's bending out of the plane is its softest family (EI2 = 1).
        const std::vector<double> f = frequencies(flap, delta), l = frequencies(lag, delta);
        for (int mode = 0; mode < 2; ++mode) {
            csv << delta << ',' << delta << ',' << mode + 1 << ",flap," << f[mode] << ',' << f[mode] << '\n';
            csv << delta << ',' << delta << ',' << mode + 1 << ",lag," << l[mode] << ',' << l[mode] << '\n';
        }
        std::printf("%6.1f %10.4f %10.4f %10.4f %10.4f\n", delta, f[0], f[1], l[0], l[1]);
    }
    } catch (const std::exception& e) {
        csv.close();
        std::remove(partial.c_str());
        std::cerr << e.what() << "\n";
        return 1;
    }
    csv.close();
    if (!csv || std::rename(partial.c_str(), out.c_str()) != 0) {
        std::cerr << "campbell: could not finish writing '" << out << "'\n";
        std::remove(partial.c_str());
        return 1;
    }
    std::cout << "wrote " << out << "\n";
    return 0;
}
