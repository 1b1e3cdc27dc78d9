#include "ops/cell_flags.h"

#include "base/error.h"
#include "base/units.h"
#include "motion/forward_speed.h"
#include "ops/lar_statistics.h"
#include "seaway/moments.h"
#include "seaway/spectrum.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace davit {

namespace {

enum class Vessels { Ship, Boat, Both };

Vessels vesselsOf(LarParameter p)
{
    switch (p) {
    case LarParameter::CraneTipVerticalAcceleration:
    case LarParameter::CraneTipVerticalVelocityRelSurface:
    case LarParameter::ShipRoll: return Vessels::Ship;
    case LarParameter::BoatVerticalAcceleration:
    case LarParameter::BoatRoll: return Vessels::Boat;
    default: return Vessels::Both;
    }
}

std::uint16_t bit(CellFlag f)
{
    return static_cast<std::uint16_t>(f);
}

std::string percent(double share)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f %%", 100.0 * share);
    return buf;
}

/// The shares of m0 carried by the motion-flagged frequencies of one cell, and the
/// direction-summed |H|² for the tail estimate. Bit 3 (restraint) counts where any of the
/// `restraint` bits (the parameter's vessels: RestraintGoverned, RestraintGovernedBoat) is set.
struct CellSums {
    double m0 = 0.0;
    std::array<double, 5> flagged{}; ///< per MotionFlag bit 0..4
    std::vector<double> absH2;       ///< Σ_j w_j |H|² per ω
};

CellSums cellSums(const LarTransferFunctions& tf, const std::vector<double>& qs, int c, int p,
                  int s, const std::vector<int>& directions, const std::vector<double>& dirW,
                  std::uint8_t restraint)
{
    CellSums out;
    out.absH2.assign(tf.omegas.size(), 0.0);
    const std::vector<double>& h2 =
        tf.absH2[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
    const std::vector<std::uint8_t>& fl = tf.motionFlags[static_cast<std::size_t>(c)];
    for (std::size_t j = 0; j < directions.size(); ++j) {
        const std::size_t base = tf.cell(s, directions[j], 0);
        for (std::size_t i = 0; i < tf.omegas.size(); ++i) {
            const double a = h2[base + i];
            out.absH2[i] += dirW[j] * a;
            const double e = dirW[j] * qs[i] * a;
            out.m0 += e;
            std::uint8_t f = fl.empty() ? 0 : fl[base + i];
            f = static_cast<std::uint8_t>((f & ~MotionFlag::RestraintGoverned) |
                                          ((f & restraint) ? MotionFlag::RestraintGoverned : 0));
            for (int b = 0; b < 5; ++b)
                if (f & (1u << b))
                    out.flagged[static_cast<std::size_t>(b)] += e;
        }
    }
    return out;
}

/// Σ_j w_j |H|² at each frequency of `tf` for one cell (the probes' direction-summed |H|²).
std::vector<double> directionSummed(const LarTransferFunctions& tf, int c, int p, int s,
                                    const std::vector<int>& directions,
                                    const std::vector<double>& dirW)
{
    std::vector<double> out(tf.omegas.size(), 0.0);
    const std::vector<double>& h2 =
        tf.absH2[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
    for (std::size_t j = 0; j < directions.size(); ++j) {
        const std::size_t base = tf.cell(s, directions[j], 0);
        for (std::size_t i = 0; i < tf.omegas.size(); ++i)
            out[i] += dirW[j] * h2[base + i];
    }
    return out;
}

} // namespace

const std::array<CellFlagInfo, kCellFlagCount>& cellFlagInfos()
{
    static const std::array<CellFlagInfo, kCellFlagCount> infos = {{
        {CellFlag::OmegaEAboveGrid, "omega_e_above_grid",
         "encounter frequency above the solved grid (coefficients held)"},
        {CellFlag::OmegaEBelowGrid, "omega_e_below_grid",
         "encounter frequency below the first solved frequency (interpolated to ω → 0)"},
        {CellFlag::WaveFrequencyDiffraction, "wave_frequency_diffraction",
         "zero-speed diffraction at ω instead of the encounter-frequency scattering"},
        {CellFlag::RestraintGoverned, "restraint_governed",
         "sway or yaw held by its external restraints (autopilot, helm) more than by inertia"},
        {CellFlag::GapResonance, "gap_resonance",
         "response dominated by the gap-resonance band (potential-flow gap resonance)"},
        {CellFlag::FroudeAboveRange, "froude_above_range",
         "Froude number above the forward-speed method's range"},
        {CellFlag::LargeRoll, "large_roll", "roll amplitude beyond the linear range of the vessel"},
        {CellFlag::TruncatedSpectrum, "truncated_spectrum",
         "response spectrum truncated at the top of the frequency grid"},
        {CellFlag::StaticallyUnstable, "statically_unstable",
         "vessel statically (directionally) unstable at this speed: Munk moment beyond restoring"},
    }};
    return infos;
}

int CellDoubtGrid::flaggedCount() const
{
    return static_cast<int>(
        std::count_if(cells.begin(), cells.end(), [](const CellDoubt& d) { return d.flags; }));
}

namespace {

/// ∫_{ω0}^{R ω0} (ω/ω0)^a S(ω) dω = ω0 ∫_0^{ln R} e^{(a+1)u} S(ω0 e^u) du by Simpson's rule on
/// 400 intervals of u (a power law is smooth in u: the error is below 2e-7 relative for
/// a in [−12, 4] and R <= 6), the spectrum sampled once for every cell of a run.
class SpectrumTail {
public:
    SpectrumTail(double omegaTop, double ratio, const WaveSpectrum& spectrum) : m_top(omegaTop)
    {
        m_h = std::log(ratio) / kIntervals;
        m_u.resize(kIntervals + 1);
        m_density.resize(kIntervals + 1);
        for (int i = 0; i <= kIntervals; ++i) {
            const auto k = static_cast<std::size_t>(i);
            m_u[k] = i * m_h;
            m_density[k] = spectrum.density(omegaTop * std::exp(m_u[k]));
        }
    }
    double integral(double exponent) const
    {
        double sum = 0.0;
        for (int i = 0; i <= kIntervals; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const double w = i == 0 || i == kIntervals ? 1.0 : (i % 2 ? 4.0 : 2.0);
            sum += w * std::exp((exponent + 1.0) * m_u[k]) * m_density[k];
        }
        return sum * m_h / 3.0 * m_top;
    }

private:
    static constexpr int kIntervals = 400;
    double m_top, m_h = 0.0;
    std::vector<double> m_u, m_density;
};

/// The power-law exponent of |H|² over the last (up to) three frequencies (least squares of
/// log |H|² on log ω), clamped to [−12, 4]; 0 when fewer than two are positive.
double tailExponent(const std::vector<double>& omegas, const std::vector<double>& absH2)
{
    const std::size_t n = omegas.size();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (std::size_t i = n - std::min<std::size_t>(3, n); i < n; ++i) {
        if (!(absH2[i] > 0.0) || !std::isfinite(absH2[i]))
            continue;
        const double x = std::log(omegas[i]), y = std::log(absH2[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
        ++m;
    }
    double slope = 0.0;
    if (m >= 2 && m * sxx - sx * sx > 0.0)
        slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    return std::clamp(slope, -12.0, 4.0);
}

/// The probes reach 3 ω_N; the trend beyond them runs to 6 ω_N.
constexpr double kTailReach = 6.0;

/// Tail of one cell: without probes the grid's trend from ω_N to 6 ω_N (`fromTop`); with
/// probes the trapezoid over ω_N and the probes plus their trend to 6 ω_N (`fromProbes`).
struct TailRule {
    SpectrumTail fromTop, fromProbes;
    std::vector<double> probeDensity; ///< S at the probes
    TailRule(const std::vector<double>& omegas, const std::vector<double>& probes,
             const WaveSpectrum& spectrum)
        : fromTop(omegas.back(), kTailReach, spectrum),
          fromProbes(probes.empty() ? omegas.back() : probes.back(),
                     probes.empty() ? kTailReach : kTailReach * omegas.back() / probes.back(),
                     spectrum)
    {
        for (double w : probes)
            probeDensity.push_back(spectrum.density(w));
    }
};

double tailOf(const std::vector<double>& omegas, const std::vector<double>& absH2,
              const std::vector<double>& probes, const std::vector<double>& probeAbsH2,
              const WaveSpectrum& spectrum, const TailRule& rule)
{
    if (probes.empty()) {
        if (omegas.size() < 2 || !(absH2.back() > 0.0) || !std::isfinite(absH2.back()))
            return 0.0;
        return absH2.back() * rule.fromTop.integral(tailExponent(omegas, absH2));
    }
    double sum = 0.0, w0 = omegas.back(), f0 = absH2.back() * spectrum.density(w0);
    for (std::size_t k = 0; k < probes.size(); ++k) {
        const double f1 = probeAbsH2[k] * rule.probeDensity[k];
        sum += 0.5 * (f0 + f1) * (probes[k] - w0);
        w0 = probes[k];
        f0 = f1;
    }
    if (probeAbsH2.back() > 0.0 && std::isfinite(probeAbsH2.back()))
        sum += probeAbsH2.back() * rule.fromProbes.integral(tailExponent(probes, probeAbsH2));
    return sum;
}

} // namespace

std::vector<double> tailProbeFrequencies(double omegaTop)
{
    std::vector<double> p;
    for (int k = 1; k <= 8; ++k)
        p.push_back(omegaTop * (1.0 + 0.25 * k));
    return p;
}

double truncatedTail(const std::vector<double>& omegas, const std::vector<double>& absH2,
                     const WaveSpectrum& spectrum, const std::vector<double>& probeOmegas,
                     const std::vector<double>& probeAbsH2)
{
    DAVIT_REQUIRE(
        !omegas.empty() && omegas.size() == absH2.size() && probeOmegas.size() == probeAbsH2.size(),
        "the tail estimate needs |H|² at every frequency",
        std::to_string(absH2.size()) + " + " + std::to_string(probeAbsH2.size()) + " values",
        std::to_string(omegas.size()) + " + " + std::to_string(probeOmegas.size()),
        "pass one value per frequency");
    DAVIT_REQUIRE(probeOmegas.empty() || probeOmegas.front() > omegas.back(),
                  "tail probes must lie above the grid",
                  probeOmegas.empty() ? std::string() : std::to_string(probeOmegas.front()),
                  "> " + std::to_string(omegas.back()) + " rad/s", "use tailProbeFrequencies");
    return tailOf(omegas, absH2, probeOmegas, probeAbsH2, spectrum,
                  TailRule(omegas, probeOmegas, spectrum));
}

std::array<std::array<CellDoubtGrid, kLarParameterCount>, kConfigurationCount>
computeCellDoubts(const LarTransferFunctions& tf, const LarStatistics& st, const SeaCondition& sea,
                  const CellFlagInputs& in, const LarTransferFunctions* probes)
{
    const int ns = tf.nSpeeds(), nh = tf.nHeadings();
    DAVIT_REQUIRE(st.speeds.size() == tf.speeds.size() && st.headings.size() == tf.headings.size(),
                  "statistics and transfer functions are of different grids",
                  std::to_string(st.speeds.size()) + " x " + std::to_string(st.headings.size()),
                  std::to_string(ns) + " x " + std::to_string(nh), "compute them from one run");
    DAVIT_REQUIRE(in.shipFroude.size() == tf.speeds.size() &&
                      in.boatFroude.size() == tf.speeds.size(),
                  "Froude numbers are needed per speed", std::to_string(in.shipFroude.size()),
                  std::to_string(ns), "one per speed and vessel");
    for (const auto& u : in.instability)
        DAVIT_REQUIRE(u.empty() || u.size() == tf.speeds.size(),
                      "static instabilities are needed per speed (or none)",
                      std::to_string(u.size()), std::to_string(ns), "one per speed");
    const SpectralQuadrature quad(tf.omegas, sea.spectrum);
    const std::vector<double>& qs = quad.weights();
    const std::vector<std::vector<int>> map = spreadingHeadingMap(tf.headings, sea.spreading);
    if (probes)
        DAVIT_REQUIRE(probes->speeds == tf.speeds && probes->headings == tf.headings &&
                          !probes->omegas.empty() && probes->omegas.front() > tf.omegas.back(),
                      "tail probes of another grid",
                      std::to_string(probes->omegas.size()) + " probes",
                      "the speeds and headings of the grid, frequencies above its top",
                      "compute them from one run (tailProbeFrequencies)");
    const std::vector<double> noProbes;
    const std::vector<double>& probeOmegas = probes ? probes->omegas : noProbes;
    const TailRule tailRule(tf.omegas, probeOmegas, sea.spectrum);
    std::array<std::array<CellDoubtGrid, kLarParameterCount>, kConfigurationCount> out;
    for (int c = 0; c < kConfigurationCount; ++c)
        for (int p = 0; p < kLarParameterCount; ++p) {
            CellDoubtGrid& g = out[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
            g.nSpeeds = ns;
            g.nHeadings = nh;
            g.cells.resize(static_cast<std::size_t>(ns) * nh);
            const Vessels v = vesselsOf(static_cast<LarParameter>(p));
            const bool ship = v != Vessels::Boat, boat = v != Vessels::Ship;
            const auto restraintBits =
                static_cast<std::uint8_t>((ship ? MotionFlag::RestraintGoverned : 0) |
                                          (boat ? MotionFlag::RestraintGovernedBoat : 0));
            const Eigen::MatrixXd& shipRoll =
                st.rms[static_cast<std::size_t>(c)][index(LarParameter::ShipRoll)];
            const Eigen::MatrixXd& boatRoll =
                st.rms[static_cast<std::size_t>(c)][index(LarParameter::BoatRoll)];
            for (int s = 0; s < ns; ++s)
                for (int h = 0; h < nh; ++h) {
                    CellDoubt& d = g.at(s, h);
                    const CellSums sum = cellSums(tf, qs, c, p, s, map[static_cast<std::size_t>(h)],
                                                  sea.spreading.weights, restraintBits);
                    const double m0 = sum.m0;
                    auto share = [&](int b) { return m0 > 0.0 ? sum.flagged[b] / m0 : 0.0; };
                    d.shareAboveGrid = share(0);
                    d.shareBelowGrid = share(1);
                    d.shareWaveFrequencyDiffraction = share(2);
                    d.shareRestraint = share(3);
                    d.shareGapBand = share(4);
                    const std::vector<double> probeH2 =
                        probes ? directionSummed(*probes, c, p, s, map[static_cast<std::size_t>(h)],
                                                 sea.spreading.weights)
                               : noProbes;
                    const double tail =
                        tailOf(tf.omegas, sum.absH2, probeOmegas, probeH2, sea.spectrum, tailRule);
                    d.truncatedShare = m0 + tail > 0.0 ? tail / (m0 + tail) : 0.0;
                    // With interaction every motion is solved with both hulls' speed terms (the
                    // ship's roll at speed follows the boat's, docs/validation.md "The frigate's
                    // roll at speed with the boat alongside"): both vessels' Froude numbers count.
                    const bool coupled = c == index(Configuration::Interaction);
                    d.froude = std::max(
                        ship || coupled ? in.shipFroude[static_cast<std::size_t>(s)] : 0.0,
                        boat || coupled ? in.boatFroude[static_cast<std::size_t>(s)] : 0.0);
                    // The roll of the parameter's vessel nearest (or beyond) its limit.
                    double worst = -1.0;
                    auto roll = [&](bool use, const Eigen::MatrixXd& rms, double limit) {
                        if (!use || !(limit > 0.0))
                            return;
                        const double a = 2.0 * rms(s, h);
                        if (std::isfinite(a) && a / limit > worst) {
                            worst = a / limit;
                            d.rollAmplitude = a;
                            d.rollLimit = limit;
                        }
                    };
                    roll(ship, shipRoll, in.shipRollLimit);
                    roll(boat, boatRoll, in.boatRollLimit);
                    const auto& unstable = in.instability[static_cast<std::size_t>(c)];
                    if (static_cast<std::size_t>(s) < unstable.size()) {
                        const SpeedInstability& u = unstable[static_cast<std::size_t>(s)];
                        if (((u.reaches & 1u) && ship) || ((u.reaches & 2u) && boat))
                            d.staticEigenvalue = u.eigenvalue;
                    }
                    auto set = [&](CellFlag f, bool on) {
                        if (on)
                            d.flags |= bit(f);
                    };
                    set(CellFlag::OmegaEAboveGrid, d.shareAboveGrid > kShareThreshold);
                    set(CellFlag::OmegaEBelowGrid, d.shareBelowGrid > kShareThreshold);
                    set(CellFlag::WaveFrequencyDiffraction,
                        d.shareWaveFrequencyDiffraction > kShareThreshold);
                    set(CellFlag::RestraintGoverned, d.shareRestraint > kShareThreshold);
                    set(CellFlag::GapResonance, d.shareGapBand > kGapDominance);
                    set(CellFlag::FroudeAboveRange, d.froude > kMaxValidFroudeNumber);
                    set(CellFlag::LargeRoll, d.rollAmplitude > d.rollLimit);
                    set(CellFlag::TruncatedSpectrum, d.truncatedShare > kShareThreshold);
                    set(CellFlag::StaticallyUnstable, d.staticEigenvalue < 0.0);
                }
        }
    return out;
}

std::string cellFlagNames(std::uint16_t flags)
{
    std::string s;
    for (const CellFlagInfo& i : cellFlagInfos())
        if (flags & bit(i.flag)) {
            if (!s.empty())
                s += ';';
            s += i.name;
        }
    return s;
}

std::uint16_t cellFlagsFromNames(std::string_view names)
{
    std::uint16_t bits = 0;
    while (!names.empty()) {
        const std::size_t end = names.find(';');
        const std::string_view name = names.substr(0, end);
        names = end == std::string_view::npos ? std::string_view() : names.substr(end + 1);
        if (name.empty())
            continue;
        const auto& infos = cellFlagInfos();
        const auto it = std::find_if(infos.begin(), infos.end(),
                                     [&](const CellFlagInfo& i) { return name == i.name; });
        if (it == infos.end()) {
            std::string valid;
            for (const CellFlagInfo& i : infos)
                valid += (valid.empty() ? "" : ", ") + std::string(i.name);
            throw InputError("unknown cell flag", std::string(name), valid,
                             "use the names of docs/user-guide.md, joined by ';'");
        }
        bits |= bit(it->flag);
    }
    return bits;
}

std::vector<std::string> cellDoubtReasons(const CellDoubt& d)
{
    std::vector<std::string> r;
    char buf[200];
    if (d.has(CellFlag::OmegaEAboveGrid))
        r.push_back("ω_e above the solved grid for " + percent(d.shareAboveGrid) + " of m0");
    if (d.has(CellFlag::OmegaEBelowGrid))
        r.push_back("ω_e below the first solved frequency (interpolated) for " +
                    percent(d.shareBelowGrid) + " of m0");
    if (d.has(CellFlag::WaveFrequencyDiffraction))
        r.push_back("zero-speed diffraction at ω (no ω_e scattering) for " +
                    percent(d.shareWaveFrequencyDiffraction) + " of m0");
    if (d.has(CellFlag::RestraintGoverned))
        r.push_back("sway/yaw held by external restraints more than by inertia for " +
                    percent(d.shareRestraint) + " of m0");
    if (d.has(CellFlag::GapResonance))
        r.push_back(percent(d.shareGapBand) + " of m0 in the gap-resonance band (gap surface > " +
                    "2 x the wave)");
    if (d.has(CellFlag::FroudeAboveRange)) {
        std::snprintf(buf, sizeof buf, "Froude number %.2f above the method's range %.2f", d.froude,
                      kMaxValidFroudeNumber);
        r.push_back(buf);
    }
    if (d.has(CellFlag::LargeRoll)) {
        std::snprintf(buf, sizeof buf,
                      "roll 2σ = %.1f° beyond the linear range %.1f° (GZ 10 %% from GM·φ)",
                      radToDeg(d.rollAmplitude), radToDeg(d.rollLimit));
        r.push_back(buf);
    }
    if (d.has(CellFlag::TruncatedSpectrum))
        r.push_back("about " + percent(d.truncatedShare) +
                    " of m0 beyond the top of the frequency grid: extend omega_rad_s");
    if (d.has(CellFlag::StaticallyUnstable)) {
        std::snprintf(buf, sizeof buf,
                      "statically unstable at this speed (stiffness eigenvalue %.3g 1/s²: the "
                      "speed terms' Munk moment exceeds the restoring); the time domain refuses "
                      "it",
                      d.staticEigenvalue);
        r.push_back(buf);
    }
    return r;
}

} // namespace davit
