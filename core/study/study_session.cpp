#include "study/study_session.h"

#include "base/error.h"
#include "ops/lar_statistics.h"

namespace davit {

namespace {

/// The definition a run would use: the one in memory, else the study's file.
Vessel currentVessel(const std::optional<Vessel>& given, const std::filesystem::path& file)
{
    return given ? *given : readVessel(file);
}

} // namespace

StudySession::StudySession(Study study, VesselOverrides vessels, PipelineOptions options)
    : m_study(std::move(study)), m_vessels(std::move(vessels)), m_options(std::move(options))
{
}

void StudySession::setInputs(Study study, VesselOverrides vessels)
{
    m_study = std::move(study);
    m_vessels = std::move(vessels);
}

Invalidation StudySession::pending() const
{
    if (!m_results)
        return Invalidation::Hydro;
    const StudySetup& s = m_results->setup;
    StudyInputs now;
    try {
        now = {m_study, currentVessel(m_vessels.ship, m_study.ship),
               currentVessel(m_vessels.boat, m_study.boat)};
    } catch (const std::exception&) {
        return Invalidation::Hydro; // unreadable vessel file: a run reports it
    }
    return invalidation({s.study, s.ship.vessel, s.boat.vessel}, now);
}

StudySession::Job StudySession::prepare(bool fullRun) const
{
    Job job;
    job.work = fullRun ? Invalidation::Hydro : pending();
    job.study = m_study;
    job.vessels = m_vessels;
    job.options = m_options;
    job.base = m_results;
    if (job.work == Invalidation::Limits || job.work == Invalidation::Statistics)
        job.results = std::make_shared<StudyResults>(*m_results);
    return job;
}

std::shared_ptr<StudyResults> StudySession::compute(Job job, Feedback& feedback)
{
    switch (job.work) {
    case Invalidation::None: return nullptr;
    case Invalidation::Limits: recomputeGrids(*job.results, job.study); return job.results;
    case Invalidation::Statistics:
        recomputeStatistics(*job.results, job.study, feedback);
        return job.results;
    case Invalidation::Motions:
    case Invalidation::Hydro: break;
    }
    return std::make_shared<StudyResults>(runStudy(job.study, job.options, feedback, job.vessels));
}

bool StudySession::adopt(const Job& job, std::shared_ptr<StudyResults> results)
{
    // A run stands on its own; a what-if update is only valid for the results it started from.
    if (job.work < Invalidation::Motions && m_results != job.base)
        return false;
    if (results)
        m_results = std::move(results);
    return true;
}

Invalidation StudySession::update(Feedback& feedback, bool fullRun)
{
    const Invalidation work = fullRun ? Invalidation::Hydro : pending();
    if (work == Invalidation::Limits) {
        recomputeGrids(*m_results, m_study); // in place: milliseconds, no copy
        return work;
    }
    const Job job = prepare(fullRun);
    adopt(job, compute(job, feedback));
    return work;
}

const StudyResults& StudySession::stored() const
{
    if (!m_results)
        throw InputError("the study has no results yet", {}, {}, "run the study first");
    return *m_results;
}

Statistic StudySession::statistic() const
{
    return studyStatistic(stored().setup.study);
}

OperatorLimits StudySession::limits() const
{
    return studyLimits(stored().setup.study);
}

std::vector<PolarGrid> StudySession::grids(Statistic statistic) const
{
    const StudyResults& r = stored();
    if (statistic == studyStatistic(r.setup.study))
        return r.grids;
    const OperatorLimits l = limits();
    return allLarPolarGrids(r.statistics, statistic, &l);
}

PolarGrid StudySession::grid(const std::string& parameter, const std::string& configuration,
                             Statistic statistic) const
{
    if (statistic == this->statistic())
        return stored().grid(parameter, configuration);
    for (PolarGrid& g : grids(statistic))
        if (g.parameter == parameter && g.configuration == configuration)
            return std::move(g);
    return stored().grid(parameter, configuration); // throws the InputError naming both
}

OperabilityView StudySession::operability(Configuration configuration, Statistic statistic) const
{
    const StudyResults& r = stored();
    OperabilityView v;
    v.map = computeOperability(r.statistics, limits(), configuration);
    v.utilisation = v.map.utilisationGrid(r.statistics.seaState, statistic);
    return v;
}

} // namespace davit
