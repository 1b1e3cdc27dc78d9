#include "ops/lar_statistics.h"

#include "base/error.h"
#include "base/log.h"
#include "base/units.h"
#include "ops/limits.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace davit {

std::string SeaCondition::describe() const
{
    std::string s = name.empty() ? "" : name + ", ";
    return s + spectrum.describe() + ", " + spreading.describe();
}

double uniformHeadingStep(const std::vector<double>& headings)
{
    if (headings.size() < 2)
        return 0.0;
    const double step = headings[1] - headings[0];
    if (!(step > 0.0))
        return 0.0;
    for (std::size_t i = 2; i < headings.size(); ++i)
        if (std::abs(headings[i] - headings[i - 1] - step) > 1e-9)
            return 0.0;
    return step;
}

SeaCondition makeSeaCondition(std::string name, std::string_view spectrum, double hs, double tp,
                              double gamma, double spreadingS, const std::vector<double>& headings)
{
    SeaCondition sea;
    sea.name = std::move(name);
    if (spectrum == "jonswap")
        sea.spectrum = WaveSpectrum::jonswap(hs, tp, gamma);
    else if (spectrum == "bretschneider")
        sea.spectrum = WaveSpectrum::bretschneider(hs, tp);
    else
        throw InputError("unknown wave spectrum", std::string(spectrum),
                         "\"jonswap\" or \"bretschneider\"", "name one of the two spectra");
    DAVIT_REQUIRE(std::isfinite(spreadingS) && spreadingS >= 0.0,
                  "spreading exponent s must be >= 0", std::to_string(spreadingS),
                  "0 (long-crested) or > 0", "use 0 or e.g. 1 (cos²)");
    if (spreadingS > 0.0) {
        const double step = uniformHeadingStep(headings);
        DAVIT_REQUIRE(step > 0.0, "a short-crested sea needs uniformly spaced headings",
                      std::to_string(headings.size()) + " headings, not equally spaced",
                      "equal steps", "give headings as from/to/step over the full circle");
        sea.spreading = DirectionalSpreading::cosine2s(spreadingS, step);
    }
    return sea;
}

std::vector<std::vector<int>> spreadingHeadingMap(const std::vector<double>& headings,
                                                  const DirectionalSpreading& spreading)
{
    const int nh = static_cast<int>(headings.size());
    std::vector<std::vector<int>> map(nh, std::vector<int>(spreading.offsets.size(), -1));
    for (int h = 0; h < nh; ++h) {
        for (std::size_t j = 0; j < spreading.offsets.size(); ++j) {
            const double target = headings[h] + spreading.offsets[j];
            for (int k = 0; k < nh; ++k) {
                if (std::abs(std::remainder(headings[k] - target, 2.0 * kPi)) < 1e-6) {
                    map[h][j] = k;
                    break;
                }
            }
            DAVIT_REQUIRE(map[h][j] >= 0,
                          "short-crested sea needs a wave direction the heading grid lacks",
                          std::to_string(radToDeg(target)) + "° (mean " +
                              std::to_string(radToDeg(headings[h])) + "° + offset " +
                              std::to_string(radToDeg(spreading.offsets[j])) + "°)",
                          "every mean heading + spreading offset on the heading grid",
                          "use a full-circle heading grid with the spreading step equal to "
                          "the heading step, or a long-crested sea");
        }
    }
    return map;
}

LarStatistics computeLarStatistics(const LarTransferFunctions& tf, const SeaCondition& sea,
                                   QuadratureRule rule)
{
    const int ns = tf.nSpeeds(), nh = tf.nHeadings();
    const SpectralQuadrature quad(tf.omegas, sea.spectrum, rule);
    const std::vector<std::vector<int>> map = spreadingHeadingMap(tf.headings, sea.spreading);
    const std::vector<double>& dirW = sea.spreading.weights;
    const std::size_t nd = dirW.size();

    LarStatistics st;
    st.speeds = tf.speeds;
    st.headings = tf.headings;
    st.seaState = sea.describe();
    const double m0Waves = sea.spectrum.m0();
    st.waveEnergyCoverage = m0Waves > 0.0 ? quad.waveVariance() / m0Waves : 1.0;
    if (st.waveEnergyCoverage < 0.95) {
        // A physics sanity check, not an error: the statistics miss the energy off the grid.
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "the wave frequencies %.3g..%.3g rad/s see only %.1f %% of the wave "
                      "variance of %s: extend the frequency range to cover the spectrum",
                      tf.omegas.front(), tf.omegas.back(), 100.0 * st.waveEnergyCoverage,
                      sea.spectrum.describe().c_str());
        logWarning(buf);
    }

    for (int c = 0; c < kConfigurationCount; ++c) {
        for (int p = 0; p < kLarParameterCount; ++p) {
            Eigen::MatrixXd& rms = st.rms[c][p];
            Eigen::MatrixXd& tz = st.tz[c][p];
            rms.resize(ns, nh);
            tz.resize(ns, nh);
            const double* h2 = tf.absH2[c][p].data();
            for (int s = 0; s < ns; ++s) {
                for (int h = 0; h < nh; ++h) {
                    double m0 = 0.0, m2 = 0.0;
                    for (std::size_t j = 0; j < nd; ++j) {
                        const std::size_t base = tf.cell(s, map[h][j], 0);
                        const double* a = h2 + base;
                        const double* we = tf.omegaE.data() + base;
                        const double s0 = quad.moment(0, a);
                        const double s2 = quad.moment(2, a, we);
                        m0 += dirW[j] * s0;
                        m2 += dirW[j] * s2;
                    }
                    rms(s, h) = std::sqrt(m0);
                    tz(s, h) = m2 > 0.0 ? 2.0 * kPi * std::sqrt(m0 / m2)
                                        : std::numeric_limits<double>::infinity();
                    if (std::isnan(m0))
                        tz(s, h) = m0;
                }
            }
        }
    }
    return st;
}

PolarGrid larPolarGrid(const LarStatistics& stats, LarParameter p, Configuration c,
                       Statistic statistic, const OperatorLimits* limits)
{
    const LarParameterInfo& info = larParameterInfo(p);
    PolarGrid g;
    g.parameter = info.name;
    g.label = info.label;
    g.unit = info.unit;
    g.statistic = statistic == Statistic::Rms ? "RMS" : "significant";
    g.configuration = toString(c);
    g.seaState = stats.seaState;
    g.speeds = stats.speeds;
    g.headings = stats.headings;
    g.values = stats.rmsOf(c, p) * (info.edgeScale * fromRms(statistic, 1.0));
    g.limit = limits ? limits->edgeLimit(p, statistic) : 0.0;
    const CellDoubtGrid& d = stats.doubts[index(c)][index(p)];
    if (d.nSpeeds == g.values.rows() && d.nHeadings == g.values.cols() && !d.cells.empty()) {
        g.flags.reserve(d.cells.size());
        g.notes.reserve(d.cells.size());
        for (const CellDoubt& cell : d.cells) {
            g.flags.push_back(cell.flags);
            std::string note;
            for (const std::string& r : cellDoubtReasons(cell))
                note += (note.empty() ? "" : "; ") + r;
            g.notes.push_back(std::move(note));
        }
    }
    return g;
}

PolarGrid differenceGrid(const PolarGrid& interaction, const PolarGrid& alone)
{
    DAVIT_REQUIRE(interaction.parameter == alone.parameter &&
                      interaction.statistic == alone.statistic && interaction.unit == alone.unit &&
                      interaction.values.rows() == alone.values.rows() &&
                      interaction.values.cols() == alone.values.cols() &&
                      interaction.speeds == alone.speeds && interaction.headings == alone.headings,
                  "difference of polar grids that do not match",
                  interaction.parameter + " " + interaction.statistic + " vs " + alone.parameter +
                      " " + alone.statistic,
                  "same parameter, statistic, unit and grid", "pair grids of one run");
    PolarGrid d = interaction;
    d.configuration = "difference";
    d.label = interaction.label + " (interaction − alone)";
    d.values = interaction.values - alone.values;
    d.limit = 0.0;
    if (interaction.flags.size() == alone.flags.size() &&
        interaction.notes.size() == alone.notes.size()) {
        for (std::size_t k = 0; k < d.flags.size(); ++k)
            d.flags[k] = static_cast<std::uint16_t>(interaction.flags[k] | alone.flags[k]);
        for (std::size_t k = 0; k < d.notes.size(); ++k) {
            std::string n;
            if (!interaction.notes[k].empty())
                n = "interaction: " + interaction.notes[k];
            if (!alone.notes[k].empty())
                n += (n.empty() ? "" : "; ") + std::string("alone: ") + alone.notes[k];
            d.notes[k] = std::move(n);
        }
    } else {
        d.flags.clear();
        d.notes.clear();
    }
    return d;
}

std::vector<PolarGrid> allLarPolarGrids(const LarStatistics& stats, Statistic statistic,
                                        const OperatorLimits* limits)
{
    std::vector<PolarGrid> out;
    out.reserve(4 * kLarParameterCount);
    for (const LarParameterInfo& info : larParameters()) {
        PolarGrid alone = larPolarGrid(stats, info.id, Configuration::Alone, statistic, limits);
        PolarGrid inter =
            larPolarGrid(stats, info.id, Configuration::Interaction, statistic, limits);
        PolarGrid free =
            larPolarGrid(stats, info.id, Configuration::FreeFloating, statistic, limits);
        PolarGrid diff = differenceGrid(inter, alone);
        out.push_back(std::move(alone));
        out.push_back(std::move(inter));
        out.push_back(std::move(free));
        out.push_back(std::move(diff));
    }
    return out;
}

PolarGrid larExceedanceGrid(const LarStatistics& stats, LarParameter p, Configuration c,
                            double levelEdge, double duration)
{
    const LarParameterInfo& info = larParameterInfo(p);
    const double level = levelEdge / info.edgeScale;
    PolarGrid g = larPolarGrid(stats, p, c, Statistic::Rms);
    char buf[160];
    std::snprintf(buf, sizeof buf, "P(%s amplitude > %g %s in %g s)", info.label, levelEdge,
                  info.unit, duration);
    g.label = buf;
    g.unit = "probability";
    g.statistic = "P(exceed)";
    const Eigen::MatrixXd& rms = stats.rmsOf(c, p);
    const Eigen::MatrixXd& tz = stats.tz[index(c)][index(p)];
    for (Eigen::Index s = 0; s < rms.rows(); ++s)
        for (Eigen::Index h = 0; h < rms.cols(); ++h) {
            const double m0 = rms(s, h) * rms(s, h);
            const double t = tz(s, h);
            if (std::isnan(m0) || std::isnan(t)) {
                g.values(s, h) = std::numeric_limits<double>::quiet_NaN();
                continue;
            }
            // m2 = m0 (2π/Tz)²; Tz = ∞ (m2 = 0) means no crossings.
            const double m2 = std::isinf(t) ? 0.0 : m0 * std::pow(2.0 * kPi / t, 2);
            g.values(s, h) = exceedanceProbability(level, duration, m0, m2);
        }
    return g;
}

std::vector<double> larResponseSpectrum(const LarTransferFunctions& tf, const SeaCondition& sea,
                                        Configuration c, LarParameter p, int iSpeed, int iHeading)
{
    DAVIT_REQUIRE(
        iSpeed >= 0 && iSpeed < tf.nSpeeds() && iHeading >= 0 && iHeading < tf.nHeadings(),
        "cell outside the polar grid", std::to_string(iSpeed) + ", " + std::to_string(iHeading),
        std::to_string(tf.nSpeeds()) + " x " + std::to_string(tf.nHeadings()),
        "pick a cell of the grid");
    const std::vector<std::vector<int>> map = spreadingHeadingMap(tf.headings, sea.spreading);
    std::vector<double> out(tf.omegas.size(), 0.0);
    const std::vector<double>& h2 = tf.absH2[index(c)][index(p)];
    for (std::size_t j = 0; j < sea.spreading.weights.size(); ++j) {
        const std::size_t base = tf.cell(iSpeed, map[iHeading][j], 0);
        for (int i = 0; i < tf.nOmegas(); ++i)
            out[i] += sea.spreading.weights[j] * h2[base + i];
    }
    for (int i = 0; i < tf.nOmegas(); ++i)
        out[i] *= sea.spectrum.density(tf.omegas[i]);
    return out;
}

} // namespace davit
