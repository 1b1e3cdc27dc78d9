#pragma once
// The operator limits of the open study, one row per launch-and-recovery parameter: the limit
// in the parameter's edge unit (m/s², m/s, m, deg) and in the study's statistic (RMS or
// significant = 2 RMS, seaway/statistics.h), and where the number comes from — the published
// or engineering default of core/ops/limits.h, or "study" when the study file sets it.
//
// Every change is one undoable edit of the study (StudyDocument::edit, the study's
// QUndoStack); consecutive edits of one limit merge into one undo step. "Default" removes the
// study's value so that the default applies again. The study file cannot disable a limit (a
// value must be > 0, Study::validate), so neither can the editor.
//
// The GUI redraws contours and the operability map after a limit edit with the pipeline's own
// studyLimits() / studyStatistic() (core/study/pipeline.h), re-running nothing but the grids.

#include "ops/limits.h"
#include "study/pipeline.h"
#include "study/study.h"

#include <QWidget>

#include <functional>
#include <map>
#include <string>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace davit::ui {

class StudyDocument;

class LimitsEditor : public QWidget {
    Q_OBJECT
public:
    explicit LimitsEditor(StudyDocument* doc, QWidget* parent = nullptr);

    /// Sets one limit (parameter name of ops/lar_parameters.h, value in the edge unit and the
    /// study's statistic) as one undoable edit. False, and editRejected(), when refused.
    bool setLimit(const std::string& parameter, double valueEdge);
    /// Back to the default of ops/limits.h (removes the study's value), one undoable edit.
    void resetLimit(const std::string& parameter);
    /// The spin box of a parameter (tests), nullptr for an unknown name.
    QDoubleSpinBox* spinBox(const std::string& parameter) const;
    /// The source text shown for a parameter ("study", or the default's reference).
    QString sourceText(const std::string& parameter) const;

signals:
    void editRejected(const QString& message);

private:
    void refresh();

    struct Row {
        QDoubleSpinBox* value = nullptr;
        QLabel* statistic = nullptr;
        QLabel* source = nullptr;
        QPushButton* reset = nullptr;
    };
    StudyDocument* m_doc;
    std::map<std::string, Row> m_rows;
    QLabel* m_header = nullptr;
    bool m_refreshing = false;
};

/// The frequency grids of the study, which the study tree's speeds/headings page does not
/// cover: the wave (absolute) frequencies of the statistics, Study::omegas, as from..to by step
/// (rad/s), and the panel-method grid (hydro.omega_e_max_rad_s and its step; the solved
/// frequencies are hydroFrequencyGrid() of core/study/pipeline.h). Each change is one
/// undoable edit; a refused one (Study::validate) changes nothing and emits editRejected().
/// A study whose ω list is not uniform is shown by its ends and first step; editing replaces
/// it by the uniform grid shown.
class FrequencyGridEditor : public QWidget {
    Q_OBJECT
public:
    explicit FrequencyGridEditor(StudyDocument* doc, QWidget* parent = nullptr);

    /// Study::omegas = from, from + step, ... up to `to` (within half a step), rad/s.
    bool setWaveFrequencies(double from, double to, double step);
    /// hydro.omegaEMax and hydro.omegaEStep, rad/s.
    bool setPanelFrequencies(double omegaEMax, double step);
    /// "16 wave frequencies 0.3–1.8 rad/s; panel method at 3 frequencies up to 1.8 rad/s"
    QString summaryText() const;

signals:
    void editRejected(const QString& message);

private:
    void refresh();
    bool tryEdit(const QString& text, const QString& field,
                 const std::function<void(Study&)>& change);

    StudyDocument* m_doc;
    QDoubleSpinBox *m_from = nullptr, *m_to = nullptr, *m_step = nullptr;
    QDoubleSpinBox *m_eMax = nullptr, *m_eStep = nullptr;
    QLabel* m_summary = nullptr;
    bool m_refreshing = false;
};

} // namespace davit::ui
