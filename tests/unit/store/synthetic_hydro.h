#pragma once
// Deterministic stand-in results for the store tests: the numbers are arbitrary smooth functions
// of ω and the indices (not physics). What the tests check is that the cache gives back exactly
// (bit for bit) what was computed, whichever process computed it and however often it was killed.

#include "hydro/hydro_result.h"
#include "store/serialize.h"

#include <cmath>
#include <complex>
#include <cstring>
#include <string>
#include <vector>

namespace davit::storetest {

inline HydroDatabase syntheticRun(int nBodies, int nHeadings, int nPoints)
{
    HydroDatabase db;
    for (int b = 0; b < nBodies; ++b) {
        HydroBodyInfo info;
        info.name = b == 0 ? "frigate" : "rhib-" + std::to_string(b);
        info.referencePoint = Eigen::Vector3d(0.0, 25.0 * b, 0.0);
        info.yaw = 0.1 * b;
        info.nWetPanels = 1200 + b;
        info.nLidPanels = 100 + b;
        db.bodies.push_back(info);
    }
    for (int h = 0; h < nHeadings; ++h)
        db.headings.push_back(2.0 * 3.141592653589793 * h / nHeadings);
    for (int p = 0; p < nPoints; ++p)
        db.fieldPoints.emplace_back(1.0 * p, -0.5 * p, 0.0);
    const int n = 6 * nBodies;
    db.addedMassZero = Eigen::MatrixXd::Constant(n, n, 1.5e6);
    db.addedMassInfinity = Eigen::MatrixXd::Identity(n, n) * 2.5e6;
    db.checks.addedMassAsymmetry = 1e-9;
    db.checks.haskindMaxRelError = 0.012;
    db.checks.warnings = {"panel size vs wavelength: 6 panels per wavelength at 2.0 rad/s"};
    return db;
}

inline HydroFrequencyResult syntheticFrequency(const HydroDatabase& run, double omega)
{
    const int n = run.nModes();
    const int nh = static_cast<int>(run.headings.size());
    const int np = static_cast<int>(run.fieldPoints.size());
    HydroFrequencyResult f;
    f.omega = omega;
    f.reciprocalCondition = 1e-3 / (1.0 + omega);
    f.addedMass.resize(n, n);
    f.damping.resize(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            f.addedMass(i, j) = 1e5 * (1 + i + j) / (1 + omega * omega) + std::sin(omega * (i + 1));
            f.damping(i, j) = 1e4 * omega * std::exp(-omega * (1 + (i * j) % 5));
        }
    f.froudeKrylov.resize(n, nh);
    f.diffraction.resize(n, nh);
    for (int i = 0; i < n; ++i)
        for (int h = 0; h < nh; ++h) {
            f.froudeKrylov(i, h) = std::polar(1e6 / (1 + omega), omega * h + i);
            f.diffraction(i, h) = std::polar(3e5 * omega, -omega * i + 0.3 * h);
        }
    f.radiatedElevation.resize(np, n);
    for (int p = 0; p < np; ++p)
        for (int m = 0; m < n; ++m)
            f.radiatedElevation(p, m) = {std::cos(omega * p + m), std::sin(omega * m - p)};
    f.diffractedElevation.resize(np, nh);
    for (int p = 0; p < np; ++p)
        for (int h = 0; h < nh; ++h)
            f.diffractedElevation(p, h) = {0.1 * std::cos(omega + p * h), 0.2 * omega};
    return f;
}

/// ω_i = 0.05 (i + 1) rad/s, i = 0..n-1.
inline std::vector<double> syntheticOmegas(int n)
{
    std::vector<double> w;
    for (int i = 0; i < n; ++i)
        w.push_back(0.05 * (i + 1));
    return w;
}

/// Key of the helper's motion blob of frequency index i of run `key`, and of its polar blob.
inline std::string motionKey(const std::string& key, std::size_t i)
{
    return key + "-motion-" + std::to_string(i);
}
inline std::string polarKey(const std::string& key)
{
    return key + "-polar";
}

/// A small but real motion result (decodable), different for every frequency.
inline store::Bytes motionBlob(double omega)
{
    store::MotionCells m;
    m.speeds = {0.0, 2.5};
    m.headings = {0.0, 3.141592653589793};
    m.omegas = {omega};
    m.nModes = 12;
    for (std::size_t c = 0; c < m.nCells(); ++c) {
        Eigen::VectorXcd xi(12);
        for (int k = 0; k < 12; ++k)
            xi(k) = {omega * (k + 1), -0.5 * static_cast<double>(c)};
        m.xi.push_back(xi);
        m.elevation.emplace_back(omega, static_cast<double>(c));
    }
    return store::encodeMotionCells(m);
}

/// Polar grids named as Davit names them, so that a damaged name can be looked for.
inline store::Bytes polarBlob()
{
    std::vector<PolarGrid> grids;
    for (const char* configuration : {"alone", "interaction"}) {
        PolarGrid g;
        g.parameter = "relative_lateral_displacement";
        g.label = "Relative lateral displacement";
        g.unit = "m";
        g.statistic = "significant";
        g.configuration = configuration;
        g.seaState = "helper sea";
        g.speeds = {0.0, 2.5};
        g.headings = {0.0, 1.5707963267948966, 3.141592653589793};
        g.values = Eigen::MatrixXd::Constant(2, 3, 0.25);
        g.limit = 0.5;
        grids.push_back(g);
    }
    return store::encodePolarGrids(grids);
}

template <typename M> bool sameBits(const M& a, const M& b)
{
    // memcmp on the null data() of empty matrices is undefined even for size 0 (UBSan).
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           (a.size() == 0 ||
            std::memcmp(a.data(), b.data(), sizeof(typename M::Scalar) * a.size()) == 0);
}

inline bool sameBits(const HydroFrequencyResult& a, const HydroFrequencyResult& b)
{
    return std::memcmp(&a.omega, &b.omega, sizeof(double)) == 0 &&
           std::memcmp(&a.reciprocalCondition, &b.reciprocalCondition, sizeof(double)) == 0 &&
           a.ok == b.ok && a.failure == b.failure && sameBits(a.addedMass, b.addedMass) &&
           sameBits(a.damping, b.damping) && sameBits(a.froudeKrylov, b.froudeKrylov) &&
           sameBits(a.diffraction, b.diffraction) &&
           sameBits(a.radiatedElevation, b.radiatedElevation) &&
           sameBits(a.diffractedElevation, b.diffractedElevation);
}

} // namespace davit::storetest
