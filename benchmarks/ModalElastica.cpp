#include "ModalElastica.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "StepPeak.h"
#include "flexbeam/SpinUpMotion.h"

namespace flexbeam {
namespace benchmarks {
namespace {

void require(bool ok, const std::string& member, const std::string& range) {
    if (!ok)
        throw std::invalid_argument("ModalElasticaOptions::" + member + " must be " + range);
}

/** Gauss-Legendre nodes and weights on [-1, 1] (Golub-Welsch: the eigenvalues of the Jacobi
matrix of the Legendre recurrence, the weights from the eigenvectors' first components). */
void gaussLegendre(int n, Eigen::VectorXd& nodes, Eigen::VectorXd& weights) {
    Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
    for (int k = 1; k < n; ++k)
        jacobi(k, k - 1) = jacobi(k - 1, k) = k / std::sqrt(4.0 * k * k - 1);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(jacobi);
    nodes = solver.eigenvalues();
    weights = 2 * solver.eigenvectors().row(0).transpose().array().square();
}

/** On [-1, 1] with nodes t_j: S_jk = int_-1^t_j l_k(t) dt for the Lagrange basis l_k of the
nodes, so S f is the running integral of the polynomial through the node values f. */
Eigen::MatrixXd runningIntegralMatrix(const Eigen::VectorXd& t) {
    const int n = static_cast<int>(t.size());
    Eigen::MatrixXd vandermonde(n, n), integrated(n, n);
    for (int j = 0; j < n; ++j)
        for (int m = 0; m < n; ++m) {
            vandermonde(j, m) = std::pow(t(j), m);
            integrated(j, m) = (std::pow(t(j), m + 1) - std::pow(-1.0, m + 1)) / (m + 1);
        }
    // S V = W: the polynomial's coefficients are V^-1 f.
    return vandermonde.transpose().fullPivLu().solve(integrated.transpose()).transpose();
}

/** beta_i L, the i-th root (i >= 1) of cos x cosh x = -1, by Newton on cos x + 1 / cosh x. */
double clampedFreeRoot(int i) {
    const double pi = std::acos(-1.0);
    double x = i == 1 ? 1.8751 : (2 * i - 1) * pi / 2;
    for (int k = 0; k < 50; ++k) {
        const double g = std::cos(x) + 1 / std::cosh(x);
        const double dg = -std::sin(x) - std::tanh(x) / std::cosh(x);
        const double step = g / dg;
        x -= step;
        if (std::abs(step) < 1e-15 * x) break;
    }
    return x;
}

/** The clamped-free mode of root betaL on [0, L] (phi(s) = cosh - cos - sigma (sinh - sin) of
beta s), its slope and curvature, written so that no large exponentials cancel. */
struct ClampedFreeMode {
    double beta, sigma, oneMinusSigma;
    ClampedFreeMode(double betaL, double length) : beta(betaL / length) {
        const double denominator = std::sinh(betaL) + std::sin(betaL);
        oneMinusSigma = (-std::exp(-betaL) + std::sin(betaL) - std::cos(betaL)) / denominator;
        sigma = 1 - oneMinusSigma;
    }
    // cosh u - sigma sinh u and sinh u - sigma cosh u.
    double a(double u) const {
        return 0.5 * (oneMinusSigma * std::exp(u) + (1 + sigma) * std::exp(-u));
    }
    double aPrime(double u) const {
        return 0.5 * (oneMinusSigma * std::exp(u) - (1 + sigma) * std::exp(-u));
    }
    double slope(double s) const {
        const double u = beta * s;
        return beta * (aPrime(u) + std::sin(u) + sigma * std::cos(u));
    }
    double curvature(double s) const {
        const double u = beta * s;
        return beta * beta * (a(u) + std::cos(u) - sigma * std::sin(u));
    }
};

/** c(theta), sigma(theta) (the axis' X and Y integrands less 1 and 0) and their first two
derivatives, for each field (ModalElastica.h). */
struct FieldFunctions {
    double c, dc, ddc, s, ds, dds;
};

FieldFunctions evaluateField(ElasticaField field, double theta) {
    if (field == ElasticaField::Exact) {
        const double cos = std::cos(theta), sin = std::sin(theta);
        return {cos - 1, -sin, -cos, sin, cos, -sin};
    }
    const double t2 = theta * theta;
    FieldFunctions f{-t2 / 2, -theta, -1, theta, 1, 0};
    if (field != ElasticaField::SecondOrder) {  // sin theta to theta^3
        f.s -= t2 * theta / 6;
        f.ds -= t2 / 2;
        f.dds -= theta;
    }
    if (field == ElasticaField::FourthOrder) {  // cos theta to theta^4
        f.c += t2 * t2 / 24;
        f.dc += t2 * theta / 6;
        f.ddc += t2 / 2;
    }
    return f;
}

}  // namespace

const char* describeElasticaField(ElasticaField field) {
    switch (field) {
        case ElasticaField::SecondOrder: return "second order";
        case ElasticaField::ThirdOrder: return "third order";
        case ElasticaField::FourthOrder: return "fourth order";
        case ElasticaField::Exact: return "exact";
    }
    return "?";
}

void ModalElasticaOptions::validate() const {
    require(modes >= 1 && modes <= 8, "modes", "in [1, 8] (got " + std::to_string(modes) + ")");
    require(std::isfinite(youngsModulus) && youngsModulus > 0, "youngsModulus",
            "finite and > 0");
    require(segments >= 1 && segments <= 1000, "segments", "in [1, 1000]");
    require(nodesPerSegment >= 2 && nodesPerSegment <= 12, "nodesPerSegment", "in [2, 12]");
    require(std::isfinite(timeStep) && timeStep > 0, "timeStep", "finite and > 0");
    require(std::isfinite(duration) && duration > 0, "duration", "finite and > 0");
    require(std::isfinite(manoeuvre.omega), "manoeuvre.omega", "finite");
    require(std::isfinite(manoeuvre.spinUpTime) && manoeuvre.spinUpTime > 0,
            "manoeuvre.spinUpTime", "finite and > 0");
}

struct ModalElastica::Axis {
    Eigen::VectorXd x, y;                // r at the nodes, hub frame
    Eigen::MatrixXd jacobianX, jacobianY;  // dr/dq at the nodes
    Eigen::VectorXd biasX, biasY;        // h = Jdot qdot (with qdot)
    Eigen::VectorXd rateX, rateY;        // rdot = J qdot (with qdot)
};

ModalElastica::ModalElastica(const ModalElasticaOptions& options) : field_(options.field) {
    options.validate();
    length_ = examples::kSpinUpLength;
    massPerLength_ = examples::kSpinUpDensity * examples::kSpinUpArea;
    const double bendingStiffness = options.youngsModulus * examples::kSpinUpSecondMoment;

    Eigen::VectorXd t, w;
    gaussLegendre(options.nodesPerSegment, t, w);
    runningIntegral_ = runningIntegralMatrix(t);
    nodesPerSegment_ = options.nodesPerSegment;
    const double half = length_ / options.segments / 2;
    const int n = options.segments * options.nodesPerSegment;
    nodes_.resize(n);
    weights_.resize(n);
    for (int e = 0; e < options.segments; ++e)
        for (int j = 0; j < nodesPerSegment_; ++j) {
            nodes_(e * nodesPerSegment_ + j) = (2 * e + 1 + t(j)) * half;
            weights_(e * nodesPerSegment_ + j) = w(j) * half;
        }

    slope_.resize(n, options.modes);
    Eigen::MatrixXd curvature(n, options.modes);
    frequencies_.resize(options.modes);
    for (int i = 0; i < options.modes; ++i) {
        const ClampedFreeMode mode(clampedFreeRoot(i + 1), length_);
        for (int k = 0; k < n; ++k) {
            slope_(k, i) = mode.slope(nodes_(k));
            curvature(k, i) = mode.curvature(nodes_(k));
        }
        frequencies_(i) = mode.beta * mode.beta * std::sqrt(bendingStiffness / massPerLength_);
    }
    stiffness_ = bendingStiffness * curvature.transpose() * weights_.asDiagonal() * curvature;
}

Eigen::VectorXd ModalElastica::integrateFromRoot(const Eigen::VectorXd& f) const {
    Eigen::VectorXd out(f.size());
    double start = 0;
    for (Eigen::Index first = 0; first < f.size(); first += nodesPerSegment_) {
        const auto segment = f.segment(first, nodesPerSegment_);
        const double half = weights_.segment(first, nodesPerSegment_).sum() / 2;  // its length / 2
        out.segment(first, nodesPerSegment_) =
            (start + half * (runningIntegral_ * segment).array()).matrix();
        start += weights_.segment(first, nodesPerSegment_).dot(segment);
    }
    return out;
}

ModalElastica::Axis ModalElastica::calcAxis(const Eigen::VectorXd& q,
                                            const Eigen::VectorXd* qdot) const {
    const Eigen::Index n = nodes_.size(), m = q.size();
    const Eigen::VectorXd theta = slope_ * q;
    Eigen::VectorXd c(n), s(n), dc(n), ds(n), ddc(n), dds(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const FieldFunctions f = evaluateField(field_, theta(k));
        c(k) = f.c, s(k) = f.s, dc(k) = f.dc, ds(k) = f.ds, ddc(k) = f.ddc, dds(k) = f.dds;
    }
    Axis axis;
    axis.x = nodes_ + integrateFromRoot(c);
    axis.y = integrateFromRoot(s);
    axis.jacobianX.resize(n, m);
    axis.jacobianY.resize(n, m);
    for (Eigen::Index i = 0; i < m; ++i) {
        axis.jacobianX.col(i) = integrateFromRoot(dc.cwiseProduct(slope_.col(i)));
        axis.jacobianY.col(i) = integrateFromRoot(ds.cwiseProduct(slope_.col(i)));
    }
    if (qdot) {
        const Eigen::VectorXd thetaRate2 = (slope_ * *qdot).array().square();
        axis.biasX = integrateFromRoot(ddc.cwiseProduct(thetaRate2));
        axis.biasY = integrateFromRoot(dds.cwiseProduct(thetaRate2));
        axis.rateX = axis.jacobianX * *qdot;
        axis.rateY = axis.jacobianY * *qdot;
    }
    return axis;
}

Eigen::VectorXd ModalElastica::calcAccelerations(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qdot, double rate,
                                                 double acceleration) const {
    const Axis axis = calcAxis(q, &qdot);
    const Eigen::VectorXd mu = massPerLength_ * weights_;
    const Eigen::MatrixXd mass = axis.jacobianX.transpose() * mu.asDiagonal() * axis.jacobianX +
                                 axis.jacobianY.transpose() * mu.asDiagonal() * axis.jacobianY;
    // The material points' acceleration in the hub frame less J qddot; k x (x, y) = (-y, x).
    const Eigen::VectorXd ax = axis.biasX - 2 * rate * axis.rateY - acceleration * axis.y -
                               rate * rate * axis.x;
    const Eigen::VectorXd ay = axis.biasY + 2 * rate * axis.rateX + acceleration * axis.x -
                               rate * rate * axis.y;
    const Eigen::VectorXd force = -axis.jacobianX.transpose() * mu.cwiseProduct(ax) -
                                  axis.jacobianY.transpose() * mu.cwiseProduct(ay) -
                                  stiffness_ * q;
    return mass.ldlt().solve(force);
}

double ModalElastica::calcTipDeflection(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd theta = slope_ * q;
    double y = 0;
    for (Eigen::Index k = 0; k < theta.size(); ++k)
        y += weights_(k) * evaluateField(field_, theta(k)).s;
    return y;
}

double ModalElastica::calcTipDeflectionRate(const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& qdot) const {
    const Eigen::VectorXd theta = slope_ * q, thetaRate = slope_ * qdot;
    double rate = 0;
    for (Eigen::Index k = 0; k < theta.size(); ++k)
        rate += weights_(k) * evaluateField(field_, theta(k)).ds * thetaRate(k);
    return rate;
}

double ModalElastica::calcJacobiIntegral(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                         double rate) const {
    const Axis axis = calcAxis(q, &qdot);
    const Eigen::VectorXd mu = massPerLength_ * weights_;
    const double relativeKinetic =
        0.5 * (mu.dot(axis.rateX.cwiseAbs2()) + mu.dot(axis.rateY.cwiseAbs2()));
    const double elastic = 0.5 * q.dot(stiffness_ * q);
    const double centrifugal =
        -0.5 * rate * rate * (mu.dot(axis.x.cwiseAbs2()) + mu.dot(axis.y.cwiseAbs2()));
    return relativeKinetic + elastic + centrifugal;
}

ModalElasticaResult runModalElasticaSpinUp(const ModalElasticaOptions& options) {
    const ModalElastica beam(options);
    const SpinUpLaw law{options.manoeuvre.omega, options.manoeuvre.spinUpTime};
    law.validate();
    const int m = beam.getNumModes();
    using State = Eigen::VectorXd;  // (q, qdot)
    const auto derivative = [&](double t, const State& y) {
        double angle, rate, acceleration;
        law.evaluate(t, angle, rate, acceleration);
        State dy(2 * m);
        dy << y.tail(m), beam.calcAccelerations(y.head(m), y.tail(m), rate, acceleration);
        return dy;
    };
    const auto observe = [&](double t, const State& y) {
        return examples::SignalPoint{t, beam.calcTipDeflection(y.head(m)),
                                     beam.calcTipDeflectionRate(y.head(m), y.tail(m))};
    };

    ModalElasticaResult result;
    result.fastestFrequency = beam.getFrequencies().maxCoeff();
    State y = State::Zero(2 * m);
    double t = 0;
    examples::SignalPoint previous = observe(t, y);
    examples::SignalPeak peak{0, 0};
    const int steps = static_cast<int>(std::ceil(options.duration / options.timeStep - 1e-9));
    const double h = options.duration / steps;
    for (int k = 0; k < steps; ++k) {
        const State k1 = derivative(t, y);
        const State k2 = derivative(t + h / 2, y + h / 2 * k1);
        const State k3 = derivative(t + h / 2, y + h / 2 * k2);
        const State k4 = derivative(t + h, y + h * k3);
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        t = (k + 1) * h;
        if (!y.allFinite())
            throw std::runtime_error("runModalElasticaSpinUp: the state is not finite at t = " +
                                     std::to_string(t) +
                                     " s; reduce timeStep below about 2.8 / " +
                                     std::to_string(result.fastestFrequency) + " s");
        const examples::SignalPoint now = observe(t, y);
        const examples::SignalPeak onStep = examples::largestOnStep(previous, now);
        if (std::abs(onStep.y) > std::abs(peak.y)) peak = onStep;
        previous = now;
    }
    result.maxDeflection = peak.y;
    result.atTime = peak.t;
    result.steps = steps;
    return result;
}

}  // namespace benchmarks
}  // namespace flexbeam
