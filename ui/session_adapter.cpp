#include "session_adapter.h"

#include "background_task.h"
#include "study_document.h"

#include "base/paths.h"

#include <QElapsedTimer>
#include <QPointer>
#include <QTimer>

namespace davit::ui {

SessionAdapter::SessionAdapter(StudyDocument* document, QObject* parent)
    : QObject(parent), m_doc(document)
{
    m_whatIfTimer = new QTimer(this);
    m_whatIfTimer->setSingleShot(true);
    m_whatIfTimer->setInterval(250); // a sea-state spin box being turned: recompute once
    connect(m_whatIfTimer, &QTimer::timeout, this, &SessionAdapter::recomputeInBackground);
    connect(m_doc, &StudyDocument::changed, this, &SessionAdapter::documentChanged);
}

bool SessionAdapter::isBusy() const
{
    return m_runTask || m_recomputeTask || m_whatIfTimer->isActive();
}

void SessionAdapter::syncInputs()
{
    if (m_doc->hasStudy())
        m_session.setInputs(m_doc->study(), m_doc->vesselOverrides());
}

void SessionAdapter::documentChanged()
{
    syncInputs();
    if (!m_session.hasResults() || !m_doc->hasStudy() || m_runTask)
        return; // a run re-examines the edits made while it ran when it ends
    const Invalidation p = m_session.pending();
    if (p != Invalidation::Statistics)
        m_whatIfTimer->stop();
    if (p == Invalidation::Limits) {
        QElapsedTimer t;
        t.start();
        try {
            NullFeedback fb;
            m_session.update(fb); // the grids, in place (no motions, no statistics)
        } catch (const std::exception& e) {
            emit failed(QString::fromUtf8(e.what()), false);
            return;
        }
        emit resultsUpdated(Invalidation::Limits, t.nsecsElapsed() / 1e6);
    } else if (p == Invalidation::Statistics) {
        m_whatIfTimer->start(); // motions and statistics, in the background
    }
    emit pendingChanged(m_session.pending());
}

BackgroundTask* SessionAdapter::run()
{
    if (m_runTask)
        return nullptr;
    syncInputs();
    PipelineOptions options;
    try {
        options.cachePath = defaultCachePath();
    } catch (const std::exception&) {
        options.cachePath.clear();
    }
    m_session.setOptions(options);
    m_whatIfTimer->stop();
    const StudySession::Job job = m_session.prepare(true);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    QPointer<SessionAdapter> self(this);
    m_runTask = BackgroundTask::start(
        this, tr("Running the study"),
        [self, job, clock](Feedback& fb) -> std::function<void()> {
            std::shared_ptr<StudyResults> r = StudySession::compute(job, fb);
            return [self, job, r, clock] {
                if (!self)
                    return;
                self->m_runTask = nullptr;
                self->m_session.adopt(job, r);
                emit self->runFinished(clock->elapsed() / 1000.0);
                self->documentChanged(); // edits made while it ran
            };
        },
        [self](const QString& error, bool cancelled) {
            if (!self)
                return;
            self->m_runTask = nullptr;
            emit self->failed(cancelled ? tr("Study run cancelled") : error, cancelled);
        });
    emit taskStarted(m_runTask);
    return m_runTask;
}

void SessionAdapter::recomputeInBackground()
{
    if (!m_session.hasResults() || m_runTask)
        return;
    if (m_recomputeTask) {
        m_whatIfTimer->start(); // after the one in progress
        return;
    }
    const StudySession::Job job = m_session.prepare(false);
    if (job.work != Invalidation::Statistics) {
        documentChanged(); // the edits moved on meanwhile
        return;
    }
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    QPointer<SessionAdapter> self(this);
    m_recomputeTask = BackgroundTask::start(
        this, tr("Recomputing motions and statistics for the new sea state"),
        [self, job, clock](Feedback& fb) -> std::function<void()> {
            std::shared_ptr<StudyResults> r = StudySession::compute(job, fb);
            return [self, job, r, clock] {
                if (!self)
                    return;
                self->m_recomputeTask = nullptr;
                if (!self->m_session.adopt(job, r))
                    return; // a run replaced the results meanwhile
                emit self->resultsUpdated(Invalidation::Statistics, clock->nsecsElapsed() / 1e6);
                self->documentChanged(); // edits made meanwhile
            };
        },
        [self](const QString& error, bool cancelled) {
            if (!self)
                return;
            self->m_recomputeTask = nullptr;
            emit self->failed(cancelled ? tr("Recompute cancelled") : error, cancelled);
        });
    emit taskStarted(m_recomputeTask);
}

void SessionAdapter::cancel()
{
    m_whatIfTimer->stop();
    if (m_runTask)
        m_runTask->cancel();
    if (m_recomputeTask)
        m_recomputeTask->cancel();
}

} // namespace davit::ui
