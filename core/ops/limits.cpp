#include "ops/limits.h"

#include "base/error.h"
#include "base/units.h"
#include "ops/lar_statistics.h"

#include <cmath>
#include <limits>

namespace davit {

namespace {
constexpr const char* kNordforsk =
    "NORDFORSK (1987) naval-vessel operability criteria (vertical acceleration 0.2 g RMS, roll "
    "4.0° RMS), basis of STANAG 4154";
constexpr const char* kEngineering =
    "engineering default (0.5 m/s RMS ~ fall lowering speed 0.4 + 0.02H m/s, IMO LSA Code "
    "§6.1.2.8; 0.5 m RMS relative motion); edit for the davit used";
} // namespace

OperatorLimits OperatorLimits::defaults()
{
    OperatorLimits l;
    const double g02 = 0.2 * kGravityDefault;
    l.set(LarParameter::CraneTipVerticalAcceleration, g02, Statistic::Rms, kNordforsk);
    l.set(LarParameter::BoatVerticalAcceleration, g02, Statistic::Rms, kNordforsk);
    l.set(LarParameter::ShipRoll, degToRad(4.0), Statistic::Rms, kNordforsk);
    l.set(LarParameter::BoatRoll, degToRad(4.0), Statistic::Rms, kNordforsk);
    l.set(LarParameter::CraneTipVerticalVelocityRelSurface, 0.5, Statistic::Rms, kEngineering);
    l.set(LarParameter::RelativeVerticalVelocity, 0.5, Statistic::Rms, kEngineering);
    l.set(LarParameter::RelativeLateralVelocity, 0.5, Statistic::Rms, kEngineering);
    l.set(LarParameter::RelativeVerticalDisplacement, 0.5, Statistic::Rms, kEngineering);
    l.set(LarParameter::RelativeLateralDisplacement, 0.5, Statistic::Rms, kEngineering);
    return l;
}

OperatorLimits OperatorLimits::none()
{
    OperatorLimits l;
    for (const LarParameterInfo& i : larParameters()) {
        l.m_limits[index(i.id)].parameter = i.id;
        l.m_limits[index(i.id)].enabled = false;
    }
    return l;
}

void OperatorLimits::set(LarParameter p, double valueSi, Statistic statistic, std::string source)
{
    if (!(std::isfinite(valueSi) && valueSi > 0.0)) {
        // Built step by step: GCC 12 warns falsely (-Wrestrict) on chained string operator+.
        std::string what = "limit of ";
        what += larParameterInfo(p).name;
        what += " must be > 0";
        std::string value = std::to_string(valueSi);
        value += ' ';
        value += larParameterInfo(p).siUnit;
        throw InputError(what, value, "> 0", "give a positive limit or disable it");
    }
    ParameterLimit& l = m_limits[index(p)];
    l.parameter = p;
    l.enabled = true;
    l.value = valueSi;
    l.statistic = statistic;
    l.source = std::move(source);
}

void OperatorLimits::setEdge(std::string_view parameterName, double valueEdge, Statistic statistic,
                             std::string source)
{
    const LarParameter p = larParameterFromName(parameterName);
    set(p, valueEdge / larParameterInfo(p).edgeScale, statistic, std::move(source));
}

double OperatorLimits::edgeLimit(LarParameter p, Statistic statistic) const
{
    const ParameterLimit& l = m_limits[index(p)];
    if (!l.enabled)
        return 0.0;
    return fromRms(statistic, l.rms()) * larParameterInfo(p).edgeScale;
}

OperabilityMap computeOperability(const LarStatistics& st, const OperatorLimits& limits,
                                  Configuration configuration)
{
    const int ns = static_cast<int>(st.speeds.size()), nh = static_cast<int>(st.headings.size());
    OperabilityMap m;
    m.configuration = configuration;
    m.speeds = st.speeds;
    m.headings = st.headings;
    m.operable = Eigen::MatrixXi::Ones(ns, nh);
    m.utilisation = Eigen::MatrixXd::Zero(ns, nh);
    m.governing = Eigen::MatrixXi::Constant(ns, nh, -1);
    for (const LarParameterInfo& info : larParameters()) {
        const ParameterLimit& l = limits[info.id];
        if (!l.enabled)
            continue;
        const Eigen::MatrixXd& v = st.rmsOf(configuration, info.id);
        DAVIT_REQUIRE(v.rows() == ns && v.cols() == nh, "statistics grid has the wrong size",
                      std::to_string(v.rows()) + " x " + std::to_string(v.cols()),
                      std::to_string(ns) + " x " + std::to_string(nh),
                      "compute the statistics before the operability");
        const double lim = l.rms();
        for (int s = 0; s < ns; ++s) {
            for (int h = 0; h < nh; ++h) {
                const double r = v(s, h) / lim;
                if (std::isnan(r) || std::isnan(m.utilisation(s, h))) {
                    m.utilisation(s, h) = std::numeric_limits<double>::quiet_NaN();
                    m.operable(s, h) = 0;
                    continue;
                }
                if (m.governing(s, h) < 0 || r > m.utilisation(s, h)) {
                    m.utilisation(s, h) = r;
                    m.governing(s, h) = index(info.id);
                }
                if (r > 1.0)
                    m.operable(s, h) = 0;
            }
        }
    }
    const double n = double(ns) * nh;
    m.operableFraction = n > 0 ? m.operable.cast<double>().sum() / n : 0.0;
    // The governing parameter's flags: the doubts about the value that decides the cell.
    const auto& doubts = st.doubts[index(configuration)];
    if (!doubts[0].cells.empty()) {
        m.flags.assign(static_cast<std::size_t>(ns) * nh, 0);
        m.notes.assign(m.flags.size(), std::string());
        for (int s = 0; s < ns; ++s)
            for (int h = 0; h < nh; ++h) {
                const int p = m.governing(s, h);
                if (p < 0 || doubts[static_cast<std::size_t>(p)].cells.empty())
                    continue;
                const CellDoubt& d = doubts[static_cast<std::size_t>(p)].at(s, h);
                const auto k = static_cast<std::size_t>(s) * nh + h;
                m.flags[k] = d.flags;
                for (const std::string& r : cellDoubtReasons(d))
                    m.notes[k] += (m.notes[k].empty() ? std::string(larParameters()[p].name) + ": "
                                                      : std::string("; ")) +
                                  r;
            }
    }
    return m;
}

PolarGrid OperabilityMap::utilisationGrid(const std::string& seaState, Statistic statistic) const
{
    PolarGrid g;
    g.parameter = "operability_utilisation";
    g.label = "Largest value / limit over all limits (<= 1: operable)";
    g.unit = "value/limit";
    g.statistic = statistic == Statistic::Rms ? "RMS" : "significant";
    g.configuration = toString(configuration);
    g.seaState = seaState;
    g.speeds = speeds;
    g.headings = headings;
    g.values = utilisation;
    g.limit = 1.0;
    g.flags = flags;
    g.notes = notes;
    return g;
}

} // namespace davit
