#pragma once
// One study session for the app and the CLI (issue 18): the study, the vessel definitions in
// memory, the stored results of its stages and what an edit invalidates. `davit-cli run` is a
// session run headless; the GUI is a view of a session (ui/session_adapter.h adds signals and
// a worker thread), so both produce the same grids from the same code.
//
// Owns:
//   inputs   the Study and the edited vessel definitions (VesselOverrides: used instead of the
//            study's files, never written to disk by the session);
//   results  the last StudyResults (panel solutions, transfer functions, statistics with
//            flags, the polar grids of the study statistic; study/pipeline.h) and, in their
//            setup, the inputs they were computed from;
//   options  the pipeline options (cache file, threads) of every run.
// The rule of what an edit invalidates is study/invalidation.h; pending() applies it to the
// current inputs against those of the results, update() does the least work that makes the
// results current:
//   Limits     -> recomputeGrids (in place; no motions, no statistics)
//   Statistics -> recomputeStatistics (motions and statistics; no panel solve)
//   Motions, Hydro -> runStudy (panel solutions from the cache when their keys are stored)
// Views (grids, operability) are made from the stored results only, never from a new solve:
// grids of the study statistic are the stored ones (the same bytes a CLI run writes), the
// other statistic is made by the same ops function with the same limits.
//
// Threads: a session is not thread-safe. A worker thread runs a Job (a snapshot taken by
// prepare(): its own copy of the inputs and of the results to update) through compute(), which
// touches no session; adopt() then installs the result on the session's thread. A Job carries
// the Feedback's cancellation like any pipeline call (CancelledError from compute()).
// Errors: InputError / FileError of the pipeline (bad study or vessel, unstable vessel);
// views throw InputError when there are no results.

#include "base/feedback.h"
#include "ops/lar_parameters.h"
#include "ops/limits.h"
#include "ops/polar_grid.h"
#include "seaway/statistics.h"
#include "study/invalidation.h"
#include "study/pipeline.h"
#include "study/setup.h"
#include "study/study.h"

#include <memory>
#include <string>
#include <vector>

namespace davit {

/// The combined operability of one configuration and its drawing.
struct OperabilityView {
    OperabilityMap map;
    PolarGrid utilisation; ///< OperabilityMap::utilisationGrid: limit 1 = the boundary
};

class StudySession {
public:
    StudySession() = default;
    explicit StudySession(Study study, VesselOverrides vessels = {}, PipelineOptions options = {});

    /// New inputs (an edit); the results stay until update() or adopt() replaces them.
    void setInputs(Study study, VesselOverrides vessels = {});
    void setOptions(PipelineOptions options) { m_options = std::move(options); }
    const Study& study() const { return m_study; }
    const VesselOverrides& vessels() const { return m_vessels; }
    const PipelineOptions& options() const { return m_options; }

    bool hasResults() const { return static_cast<bool>(m_results); }
    /// Forgets the stored results (another study was opened).
    void clearResults() { m_results.reset(); }
    /// The stored results (null before the first run). Replaced (a new object) by a run or a
    /// statistics recompute; changed in place by a limits update.
    std::shared_ptr<const StudyResults> results() const { return m_results; }
    /// What the current inputs invalidate in the stored results (Hydro without results; the
    /// vessel files are read for a vessel without a definition in memory, Hydro when one
    /// cannot be read).
    Invalidation pending() const;

    /// Makes the stored results current with the least work (above); `fullRun` runs the whole
    /// study even when nothing is pending. Returns the work done (None: nothing).
    Invalidation update(Feedback& feedback, bool fullRun = false);

    // ---- the same in two halves, for a worker thread --------------------------------------
    struct Job {
        Invalidation work = Invalidation::None;
        Study study;
        VesselOverrides vessels;
        PipelineOptions options;
        std::shared_ptr<StudyResults> results;    ///< the copy to update (Statistics)
        std::shared_ptr<const StudyResults> base; ///< the results the job started from
    };
    /// A snapshot of what update() would do (session thread).
    Job prepare(bool fullRun) const;
    /// Runs a job (any thread; touches no session). Returns the new results (null for None).
    static std::shared_ptr<StudyResults> compute(Job job, Feedback& feedback);
    /// Installs the results of `job` (session thread). A run's are always installed; for a
    /// what-if update (Limits, Statistics) false, and nothing changes, when the stored results
    /// were replaced since prepare() (a run finished meanwhile).
    bool adopt(const Job& job, std::shared_ptr<StudyResults> results);

    // ---- views of the stored results (InputError without results) ---------------------------
    /// The study statistic of the stored results and their limits (studyLimits).
    Statistic statistic() const;
    OperatorLimits limits() const;
    /// The 9 parameters x (alone, interaction, free_floating, difference), parameter-major, in
    /// `statistic` with the stored limits (the stored grids when it is the study statistic).
    std::vector<PolarGrid> grids(Statistic statistic) const;
    /// One of them; InputError naming the parameter and configuration when there is none.
    PolarGrid grid(const std::string& parameter, const std::string& configuration,
                   Statistic statistic) const;
    /// Combined operability of `configuration` (every enabled stored limit holds), its
    /// utilisation drawn in `statistic`.
    OperabilityView operability(Configuration configuration, Statistic statistic) const;

private:
    const StudyResults& stored() const;

    Study m_study;
    VesselOverrides m_vessels;
    PipelineOptions m_options;
    std::shared_ptr<StudyResults> m_results;
};

} // namespace davit
