#include "timedomain/simulation.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/units.h"

#include <Eigen/Eigenvalues>

#include <chrono>

#include <cmath>
#include <cstdio>

namespace davit {

namespace {

double since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string num(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

struct Assembled {
    CumminsModel model;
    std::vector<std::string> warnings;
};

void checkMatrix(const Eigen::MatrixXd& m, int n, const char* what)
{
    DAVIT_REQUIRE(m.size() == 0 || (m.rows() == n && m.cols() == n && m.allFinite()),
                  std::string("time domain: ") + what + " of the wrong size or not finite",
                  std::to_string(m.rows()) + " x " + std::to_string(m.cols()),
                  std::to_string(n) + " x " + std::to_string(n));
}

/// Longest undamped natural period (s) of (M + A∞, C) among modes with positive stiffness.
double longestNaturalPeriod(const CumminsModel& m)
{
    Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> es(
        m.stiffness, m.mass + m.radiation.addedMassInfinity, false);
    double wMin = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < es.alphas().size(); ++k) {
        const std::complex<double> l = es.alphas()(k) / es.betas()(k);
        if (std::isfinite(l.real()) && l.real() > 1e-12)
            wMin = std::min(wMin, std::sqrt(l.real()));
    }
    return std::isfinite(wMin) ? 2.0 * kPi / wMin : 0.0;
}

/// M, B_lin, C and the nonlinear roll terms of the bodies and couplings (no memory yet).
CumminsModel assembleModel(const TimeDomainInput& in)
{
    const int n = in.nModes();
    CumminsModel model;
    model.mass = Eigen::MatrixXd::Zero(n, n);
    model.stiffness = Eigen::MatrixXd::Zero(n, n);
    model.damping = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t b = 0; b < in.bodies.size(); ++b) {
        const TimeDomainBody& body = in.bodies[b];
        const Eigen::Index o = 6 * Eigen::Index(b);
        model.mass.block<6, 6>(o, o) = body.mass;
        model.stiffness.block<6, 6>(o, o) = body.stiffness;
        model.damping.block<6, 6>(o, o) = body.externalDamping;
        model.damping(o + 3, o + 3) += body.linearRollDamping;
        if (body.quadraticRollDamping > 0.0 || body.cubicRollDamping > 0.0 || body.gz) {
            RollNonlinearity roll;
            roll.mode = int(o) + 3;
            roll.quadraticDamping = body.quadraticRollDamping;
            roll.cubicDamping = body.cubicRollDamping;
            roll.gz = body.gz;
            roll.weight = body.displacement * in.g;
            model.roll.push_back(roll);
        }
    }
    if (in.couplingStiffness.size())
        model.stiffness += in.couplingStiffness;
    if (in.couplingDamping.size())
        model.damping += in.couplingDamping;
    return model;
}

} // namespace

SeriesStatistics seriesStatistics(const double* x, int n, double dt, double limit)
{
    SeriesStatistics s;
    s.limit = limit;
    if (n <= 0)
        return s;
    double sum2 = 0.0;
    int zeroUp = 0;
    for (int k = 0; k < n; ++k) {
        sum2 += x[k] * x[k];
        s.maxAbs = std::max(s.maxAbs, std::abs(x[k]));
        if (k > 0) {
            zeroUp += (x[k - 1] < 0.0 && x[k] >= 0.0) ? 1 : 0;
            s.exceedances += (std::abs(x[k - 1]) <= limit && std::abs(x[k]) > limit) ? 1 : 0;
        }
    }
    s.rms = std::sqrt(sum2 / n);
    s.significant = 2.0 * s.rms;
    if (zeroUp > 0)
        s.zeroUpcrossingPeriod = (n - 1) * dt / zeroUp;
    return s;
}

TimeDomainResult simulate(const TimeDomainInput& in, Feedback& feedback)
{
    const int n = in.nModes();
    DAVIT_REQUIRE(n > 0, "time domain: no bodies");
    DAVIT_REQUIRE(in.radiation.nModes() == n, "time domain: radiation table for another model",
                  std::to_string(in.radiation.nModes()) + " modes", std::to_string(n) + " modes");
    DAVIT_REQUIRE(in.duration > 0.0 && in.timeStep > 0.0 && in.rampDuration >= 0.0,
                  "time domain: duration, step or ramp invalid",
                  "T " + num(in.duration) + " s, Δt " + num(in.timeStep) + " s");
    checkMatrix(in.couplingStiffness, n, "coupling stiffness");
    checkMatrix(in.couplingDamping, n, "coupling damping");
    DAVIT_REQUIRE(!in.spectrum || static_cast<bool>(in.excitation),
                  "time domain: a sea needs the excitation force RAO");
    DAVIT_REQUIRE(in.limits.size() == 0 || in.limits.size() == n,
                  "time domain: limits need one value per mode", std::to_string(in.limits.size()));
    TimeDomainResult r;
    const auto tStart = std::chrono::steady_clock::now();

    // Radiation: retardation (A∞, memory length) and the state-space fit.
    feedback.stage("time domain: retardation functions and state-space fit");
    r.retardation = computeRetardation(in.radiation, in.retardation);
    r.memory = fitRadiationStateSpace(in.radiation, r.retardation.addedMassInfinity, in.stateSpace);
    r.warnings = r.retardation.warnings;
    r.warnings.insert(r.warnings.end(), r.memory.warnings.begin(), r.memory.warnings.end());
    r.timings.memory = since(tStart);
    feedback.progress(0.05);
    feedback.checkCancelled();

    CumminsModel model = assembleModel(in);
    model.radiation = r.memory;
    model.validate();

    r.statisticsStart =
        in.transientDuration >= 0.0
            ? in.transientDuration
            : std::min(0.5 * in.duration, in.rampDuration + 3.0 * longestNaturalPeriod(model));
    DAVIT_REQUIRE(r.statisticsStart < in.duration, "time domain: transient longer than the run",
                  num(r.statisticsStart) + " s", "< " + num(in.duration) + " s");

    // Excitation and elevation, sampled at half steps (what RK4 asks for).
    const int nSteps = static_cast<int>(std::llround(in.duration / in.timeStep));
    const double h = 0.5 * in.timeStep;
    const int nHalf = 2 * nSteps + 1;
    const int nPts = static_cast<int>(in.elevationPoints.size());
    Eigen::MatrixXd sampled;
    const auto tSea = std::chrono::steady_clock::now();
    if (in.spectrum) {
        feedback.stage("time domain: irregular sea and excitation");
        const IrregularSea sea(*in.spectrum, in.sea);
        r.repeatPeriod = sea.repeatPeriod();
        Eigen::MatrixXcd transfer(n + nPts, Eigen::Index(sea.components().size()));
        transfer.topRows(n) = forceTransfer(sea, in.excitation, n);
        if (nPts)
            transfer.bottomRows(nPts) = sea.elevationTransfer(in.elevationPoints);
        SubFeedback sub(feedback, 0.05, 0.3);
        sampled = sea.realise(transfer, 0.0, h, nHalf, sub);
        if (in.rampDuration > 0.0)
            for (int k = 0; k < nHalf && k * h < in.rampDuration; ++k)
                sampled.col(k).head(n) *= 0.5 * (1.0 - std::cos(kPi * k * h / in.rampDuration));
    }

    r.timings.excitation = since(tSea);
    ForceFunction force;
    if (in.spectrum)
        force = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& f) {
            const long k = std::lround(t / h);
            f = sampled.col(std::min<long>(k, nHalf - 1)).head(n);
        };
    CumminsOptions co;
    co.timeStep = in.timeStep;
    co.duration = nSteps * in.timeStep;
    co.position = in.initialPosition;
    co.velocity = in.initialVelocity;
    feedback.stage("time domain: integrating Cummins' equation");
    SubFeedback sub(feedback, 0.3, 0.98);
    const auto tInt = std::chrono::steady_clock::now();
    CumminsResult c = integrateCummins(model, force, co, sub);
    r.timings.integration = since(tInt);
    r.time = std::move(c.time);
    r.position = std::move(c.position);
    r.velocity = std::move(c.velocity);
    r.acceleration = std::move(c.acceleration);
    const Eigen::Index nT = Eigen::Index(r.time.size());
    r.elevation = Eigen::MatrixXd::Zero(nT, nPts);
    if (in.spectrum && nPts)
        for (Eigen::Index k = 0; k < nT; ++k)
            r.elevation.row(k) = sampled.col(2 * k).tail(nPts).transpose();

    const int first = static_cast<int>(std::ceil(r.statisticsStart / in.timeStep - 1e-9));
    const int count = static_cast<int>(nT) - first;
    for (int m = 0; m < n; ++m) {
        const Eigen::VectorXd col = r.position.col(m).tail(count);
        const double lim =
            in.limits.size() ? in.limits(m) : std::numeric_limits<double>::infinity();
        r.modeStatistics.push_back(seriesStatistics(col.data(), count, in.timeStep, lim));
    }
    r.timings.total = since(tStart);
    feedback.progress(1.0);
    return r;
}

void writeTimeSeriesCsv(const std::filesystem::path& path, const TimeDomainResult& r,
                        const std::vector<std::string>& modeNames)
{
    const Eigen::Index n = r.position.cols();
    DAVIT_REQUIRE(Eigen::Index(modeNames.size()) == n, "time series CSV: one name per mode",
                  std::to_string(modeNames.size()), std::to_string(n));
    AtomicFile f(path);
    f.write("# Davit time-domain simulation: modes about each body's reference point, study axes "
            "(x forward, y port, z up); rotations in rad; wave elevation in m\n");
    f.write("time_s");
    for (const std::string& m : modeNames)
        f.write("," + m);
    for (Eigen::Index p = 0; p < r.elevation.cols(); ++p)
        f.write(",elevation_" + std::to_string(p) + "_m");
    f.write("\n");
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        f.print("%.4f", r.time[k]);
        for (Eigen::Index m = 0; m < n; ++m)
            f.print(",%.9g", r.position(Eigen::Index(k), m));
        for (Eigen::Index p = 0; p < r.elevation.cols(); ++p)
            f.print(",%.9g", r.elevation(Eigen::Index(k), p));
        f.write("\n");
    }
    f.commit();
}

} // namespace davit
