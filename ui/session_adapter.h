#pragma once
// The GUI's thin adapter over core's study session (core/study/study_session.h): it keeps the
// session's inputs equal to the open document (the study and the edited vessel definitions in
// memory, StudyDocument::vesselOverrides), runs the session's work on worker threads
// (BackgroundTask), and reports with signals. It decides nothing about results itself: what an
// edit invalidates is the session's pending() (core/study/invalidation.h), the grids and the
// operability shown are the session's views.
//
// After every document change:
//   Limits         the session updates the grids at once (GUI thread, milliseconds):
//                  resultsUpdated(Limits, ms);
//   Statistics     a recompute (motions and statistics, no panel solve) in the background
//                  after 250 ms without a further edit: resultsUpdated(Statistics, ms);
//   Motions, Hydro the shown results are out of date until run(): pendingChanged(p).
// pendingChanged(p) follows every document change. Work started by run() or a recompute is
// announced by taskStarted (progress, Cancel); its failure by failed(). A run always installs
// its results; a recompute whose results were replaced meanwhile (a run finished) is dropped.

#include "study/study_session.h"

#include <QObject>
#include <QString>

#include <memory>

class QTimer;

namespace davit::ui {

class BackgroundTask;
class StudyDocument;

class SessionAdapter final : public QObject {
    Q_OBJECT
public:
    explicit SessionAdapter(StudyDocument* document, QObject* parent = nullptr);

    const StudySession& session() const { return m_session; }
    /// The shown results (null before a run).
    std::shared_ptr<const StudyResults> results() const { return m_session.results(); }
    /// What the document's edits invalidate in the shown results (StudySession::pending).
    Invalidation pending() const { return m_session.pending(); }
    /// A run or a recompute is under way, or a recompute is scheduled.
    bool isBusy() const;
    bool isRunning() const { return m_runTask != nullptr; }

    /// Study > Run: the whole study with the document's inputs, in the background (cache of
    /// base/paths.h defaultCachePath, none when it cannot be found). Null when a run is
    /// already under way.
    BackgroundTask* run();
    /// Cancels the run and the recompute under way.
    void cancel();
    /// Forgets the shown results (another study was opened); a run under way still installs
    /// its results when it ends.
    void clearResults()
    {
        cancel();
        m_session.clearResults();
    }

signals:
    void taskStarted(davit::ui::BackgroundTask* task);
    /// A run finished and its results are shown (seconds of wall time).
    void runFinished(double seconds);
    /// A what-if update (Limits or Statistics) finished in `milliseconds`.
    void resultsUpdated(davit::Invalidation work, double milliseconds);
    /// After each document change: what the shown results lack.
    void pendingChanged(davit::Invalidation pending);
    /// A run or a recompute failed or was cancelled (`message` says which).
    void failed(const QString& message, bool cancelled);

private:
    void documentChanged();
    void recomputeInBackground();
    void syncInputs();

    StudyDocument* m_doc = nullptr;
    StudySession m_session;
    BackgroundTask* m_runTask = nullptr;
    BackgroundTask* m_recomputeTask = nullptr;
    QTimer* m_whatIfTimer = nullptr;
};

} // namespace davit::ui
