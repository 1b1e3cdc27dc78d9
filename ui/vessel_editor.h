#pragma once
// Vessel properties editor: the vessel definition (core/motion/vessel.h) of the study's ship or
// boat. Edits mass (kg), centre of gravity (body axes, m; zG = VCG above the waterline), radii
// of gyration r44, r55, r66 about G (m), the target natural roll period (s) with "Tune"
// (core tuneRollPeriod() by zG or r44, after a panel-method run at frequencies bracketing the
// natural periods, exactly as `davit-cli vessel tune`; off the GUI thread with progress and
// Cancel), the appendages (bilge keel pairs, skeg, rudders, fins, propellers; one table) and
// the named points (crane tip, lifting point, ...; body axes, m).
//
// Every edit goes through StudyDocument::editVessel(): checked exactly as the vessel reader
// checks a file (a refused value shows the core's error text under the fields and changes
// nothing), one undo step on the study's QUndoStack (repeated edits of one field merge), and
// written (atomically, core writeVessel) when the study is saved.

#include "study_document.h"

#include <QWidget>

#include <optional>

#include <functional>
#include <string>
#include <vector>

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace davit::ui {

class BackgroundTask;

class VesselEditor : public QWidget {
    Q_OBJECT
public:
    explicit VesselEditor(StudyDocument* doc, QWidget* parent = nullptr);

    void setRole(VesselRole role);
    VesselRole role() const { return m_role; }
    /// The error shown (empty when the last edit was accepted).
    QString errorText() const;
    /// The result line of the last tuning.
    QString tuneResultText() const;
    bool isTuning() const { return m_tuneTask != nullptr; }

    /// Sets a field by its object name ("vesselMass", "vesselZG", "vesselR44", ...) to `text`
    /// and commits it as the user pressing Enter would. Returns false when it was refused.
    bool setFieldText(const QString& objectName, const QString& text);

public slots:
    /// Re-reads the vessel from the document.
    void refresh();
    /// Tunes the natural roll period to the target field (by the chosen quantity).
    void tune();
    void cancelTune();

signals:
    void tuneFinished(bool ok);

private:
    enum class Kind { BilgeKeel, Skeg, Rudder, Fin, Propeller };
    struct RowRef {
        Kind kind;
        int index;
    };

    QLineEdit* addNumberField(QFormLayout* form, const QString& label, const QString& objectName,
                              const QString& field, std::function<double(const Vessel&)> get,
                              std::function<void(Vessel&, double)> set, const QString& unit);
    void commitField(QLineEdit* edit);
    bool applyEdit(const QString& text, const QString& field,
                   const std::function<void(Vessel&)>& change);
    void showError(const QString& text);
    /// The vessel being edited, or nullopt after showing why it cannot be read.
    std::optional<Vessel> currentVessel();
    void appendageChanged(int row, int column);
    void pointChanged(int row, int column);
    void addAppendage();
    void removeAppendages();
    void addPoint();
    void removePoints();

    StudyDocument* m_doc;
    VesselRole m_role = VesselRole::Boat;
    bool m_refreshing = false;

    QComboBox* m_roleCombo = nullptr;
    QLabel* m_fileLabel = nullptr;
    struct Field {
        QLineEdit* edit;
        QString field;
        std::function<double(const Vessel&)> get;
        std::function<void(Vessel&, double)> set;
    };
    std::vector<Field> m_fields;
    QLabel* m_inertiaNote = nullptr;
    QLineEdit* m_targetRoll = nullptr;
    QComboBox* m_tuneBy = nullptr;
    QPushButton* m_tuneButton = nullptr;
    QPushButton* m_tuneCancel = nullptr;
    QProgressBar* m_tuneProgress = nullptr;
    QLabel* m_tuneResult = nullptr;
    QTableWidget* m_appendages = nullptr;
    QComboBox* m_appendageKind = nullptr;
    std::vector<RowRef> m_rows;
    QTableWidget* m_points = nullptr;
    std::vector<std::string> m_pointNames;
    QLabel* m_error = nullptr;
    BackgroundTask* m_tuneTask = nullptr;
};

} // namespace davit::ui
