#include "timedomain/irregular_sea.h"

#include "base/error.h"
#include "base/units.h"
#include "motion/coefficients.h"
#include "seaway/moments.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace davit {

using cd = std::complex<double>;

namespace {

std::string num(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

/// Uniform [0, 1) from the top 53 bits (portable, unlike std::uniform_real_distribution).
double uniform(std::mt19937_64& rng)
{
    return double(rng() >> 11) * 0x1.0p-53;
}

double simpson(const WaveSpectrum& s, double a, double b)
{
    const int n = 8;
    const double h = (b - a) / n;
    double sum = s.density(a) + s.density(b);
    for (int i = 1; i < n; ++i)
        sum += (i % 2 ? 4.0 : 2.0) * s.density(a + i * h);
    return sum * h / 3.0;
}

/// ω where the cumulative spectrum reaches `fraction` of m0 (fine trapezoid on 0 .. 12 ωp).
double spectrumQuantile(const WaveSpectrum& s, double fraction)
{
    const double top = 12.0 * s.peakFrequency();
    const int n = 24000;
    const double h = top / n;
    double cum = 0.0, total = 0.0;
    for (int i = 0; i < n; ++i)
        total += 0.5 * h * (s.density(i * h) + s.density((i + 1) * h));
    for (int i = 0; i < n; ++i) {
        cum += 0.5 * h * (s.density(i * h) + s.density((i + 1) * h));
        if (cum >= fraction * total)
            return (i + 1) * h;
    }
    return top;
}

} // namespace

IrregularSea::IrregularSea(const WaveSpectrum& spectrum, const IrregularSeaOptions& o)
    : m_options(o)
{
    DAVIT_REQUIRE(o.nFrequencies >= 1 && o.nFrequencies <= 100000,
                  "irregular sea: number of frequencies out of range",
                  std::to_string(o.nFrequencies), "1 .. 100000");
    DAVIT_REQUIRE(o.speed >= 0.0 && std::isfinite(o.speed), "irregular sea: speed must be >= 0",
                  num(o.speed) + " m/s");
    DAVIT_REQUIRE(!o.spreading.offsets.empty() &&
                      o.spreading.offsets.size() == o.spreading.weights.size(),
                  "irregular sea: spreading has no directions or mismatched weights");
    double lo = o.omegaMin, hi = o.omegaMax;
    if (spectrum.significantWaveHeight() > 0.0) {
        if (lo <= 0.0)
            lo = spectrumQuantile(spectrum, 0.001);
        if (hi <= 0.0)
            hi = spectrumQuantile(spectrum, 0.999);
    }
    DAVIT_REQUIRE(lo > 0.0 && hi > lo, "irregular sea: frequency band invalid",
                  num(lo) + " .. " + num(hi) + " rad/s", "0 < ω_min < ω_max",
                  "give the band or a spectrum with Hs > 0");
    m_options.omegaMin = lo;
    m_options.omegaMax = hi;
    m_binWidth = (hi - lo) / o.nFrequencies;
    std::mt19937_64 rng(o.seed);
    for (std::size_t j = 0; j < o.spreading.offsets.size(); ++j) {
        const double mu = o.meanHeading + o.spreading.offsets[j];
        for (int i = 0; i < o.nFrequencies; ++i) {
            const double a = lo + i * m_binWidth, b = a + m_binWidth;
            WaveComponent c;
            c.omega = o.randomFrequencies ? a + m_binWidth * uniform(rng) : 0.5 * (a + b);
            c.phase = 2.0 * kPi * uniform(rng);
            c.heading = mu;
            c.wavenumber = waveNumber(c.omega, o.g, o.depth);
            c.omegaE = encounterFrequency(c.omega, c.wavenumber, o.speed, mu);
            c.amplitude = std::sqrt(2.0 * o.spreading.weights[j] * simpson(spectrum, a, b));
            m_components.push_back(c);
        }
    }
}

double IrregularSea::variance() const
{
    double v = 0.0;
    for (const WaveComponent& c : m_components)
        v += 0.5 * c.amplitude * c.amplitude;
    return v;
}

double IrregularSea::repeatPeriod() const
{
    return m_options.randomFrequencies ? std::numeric_limits<double>::infinity()
                                       : 2.0 * kPi / m_binWidth;
}

double IrregularSea::elevation(double t, double x, double y) const
{
    double eta = 0.0;
    for (const WaveComponent& c : m_components)
        eta +=
            c.amplitude *
            std::cos(c.omegaE * t -
                     c.wavenumber * (x * std::cos(c.heading) + y * std::sin(c.heading)) + c.phase);
    return eta;
}

Eigen::MatrixXcd IrregularSea::elevationTransfer(const std::vector<Eigen::Vector2d>& points) const
{
    Eigen::MatrixXcd h(Eigen::Index(points.size()), Eigen::Index(m_components.size()));
    for (std::size_t p = 0; p < points.size(); ++p)
        for (std::size_t c = 0; c < m_components.size(); ++c) {
            const WaveComponent& w = m_components[c];
            const double arg = -w.wavenumber * (points[p].x() * std::cos(w.heading) +
                                                points[p].y() * std::sin(w.heading));
            h(Eigen::Index(p), Eigen::Index(c)) = std::polar(1.0, arg);
        }
    return h;
}

Eigen::MatrixXd IrregularSea::realise(const Eigen::MatrixXcd& transfer, double t0, double dt, int n,
                                      Feedback& feedback) const
{
    const Eigen::Index nc = Eigen::Index(m_components.size());
    DAVIT_REQUIRE(transfer.cols() == nc, "irregular sea: transfer matrix has the wrong columns",
                  std::to_string(transfer.cols()), std::to_string(nc));
    DAVIT_REQUIRE(n >= 1 && dt > 0.0, "irregular sea: sample count or step invalid",
                  std::to_string(n) + " samples, Δt " + num(dt) + " s");
    // Complex amplitudes P = H a e^{iε}; y(t) = Re P e^{iω_e t} = Pr cos − Pi sin.
    Eigen::MatrixXd pr(transfer.rows(), nc), pi(transfer.rows(), nc);
    Eigen::VectorXcd rot(nc), ph(nc);
    for (Eigen::Index c = 0; c < nc; ++c) {
        const WaveComponent& w = m_components[std::size_t(c)];
        const cd s = w.amplitude * std::polar(1.0, w.phase);
        pr.col(c) = (transfer.col(c) * s).real();
        pi.col(c) = (transfer.col(c) * s).imag();
        rot(c) = std::polar(1.0, w.omegaE * dt);
    }
    Eigen::MatrixXd out(transfer.rows(), n);
    const int block = 256;
    Eigen::MatrixXd er(nc, block), ei(nc, block);
    for (int k0 = 0; k0 < n; k0 += block) {
        const int m = std::min(block, n - k0);
        for (Eigen::Index c = 0; c < nc; ++c)
            ph(c) = std::polar(1.0, m_components[std::size_t(c)].omegaE * (t0 + k0 * dt));
        for (int k = 0; k < m; ++k) {
            er.col(k) = ph.real();
            ei.col(k) = ph.imag();
            ph = ph.cwiseProduct(rot);
        }
        out.middleCols(k0, m).noalias() = pr * er.leftCols(m) - pi * ei.leftCols(m);
        feedback.checkCancelled();
        feedback.progress(double(k0 + m) / n);
    }
    return out;
}

Eigen::MatrixXcd forceTransfer(const IrregularSea& sea, const ForceRao& rao, int nModes)
{
    DAVIT_REQUIRE(static_cast<bool>(rao), "irregular sea: no force RAO given");
    const auto& cs = sea.components();
    Eigen::MatrixXcd h(nModes, Eigen::Index(cs.size()));
    for (std::size_t c = 0; c < cs.size(); ++c) {
        const Eigen::VectorXcd f = rao(cs[c].omega, cs[c].heading);
        DAVIT_REQUIRE(f.size() == nModes && f.allFinite(),
                      "force RAO returned the wrong size or a non-finite value",
                      "at ω = " + num(cs[c].omega) + " rad/s, μ = " + num(radToDeg(cs[c].heading)) +
                          "°",
                      std::to_string(nModes) + " finite values");
        h.col(Eigen::Index(c)) = f;
    }
    return h;
}

} // namespace davit
