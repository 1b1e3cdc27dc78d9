#pragma once
// The crane of a study in the study editor (issue 17): the sides it serves, its slewing axis
// (pedestal), its outreach range, the tip height and an optional pinned tip position, and the
// placement warnings of core/study/setup.h placeCrane (out of reach, pinned tip not over the
// boat, side not served), shown under the fields. Edits are reported as a whole CraneSpec; the
// window applies them to the document (undoable) and the 3D view shows the result.

#include "study/study.h"

#include <QGroupBox>
#include <QStringList>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace davit::ui {

class CraneEditor : public QGroupBox {
    Q_OBJECT
public:
    explicit CraneEditor(QWidget* parent = nullptr);
    /// Shows `crane` without emitting edited().
    void setCrane(const CraneSpec& crane);
    /// The crane as the fields give it now.
    CraneSpec crane() const;
    /// The placement warnings of the current study (empty: "tip over the lifting point").
    void setWarnings(const QStringList& warnings);
    QString warningText() const;

signals:
    void edited(const davit::CraneSpec& crane);

private:
    void emitEdited();
    void updateEnabled();
    QCheckBox *m_starboard = nullptr, *m_port = nullptr;
    QCheckBox *m_hasPedestal = nullptr, *m_hasHeight = nullptr, *m_pinned = nullptr;
    QDoubleSpinBox *m_pedestal[3] = {}, *m_reachMin = nullptr, *m_reachMax = nullptr;
    QDoubleSpinBox *m_height = nullptr, *m_tip[3] = {};
    QLabel* m_warnings = nullptr;
    bool m_setting = false;
};

} // namespace davit::ui
