#pragma once
// Vessel properties editor: the vessel definition (core/motion/vessel.h) of the study's ship or
// boat, every quantity a naval architect changes for what-if planning:
//   - loading condition: draft (m, keel to waterline), trim and heel, shown and typed in DEGREES
//     (stored in rad; trim bow down positive, heel starboard down positive, conventions.md);
//   - mass properties: mass (kg), centre of gravity (body axes, m; zG = VCG above the
//     waterline) and the mass distribution, EITHER radii of gyration r44, r55, r66 about G (m)
//     OR the inertia tensor about G (kg·m²; its six independent matrix elements Ixx, Iyy, Izz,
//     Ixy, Ixz, Iyz, as in the file's "inertia_tensor"). Switching radii -> tensor gives the
//     diagonal m·r² (products zero); tensor -> radii gives r = √(I_ii/m) (products dropped);
//     one undo step either way, and the file keeps exactly one of the two keys;
//   - hull particulars for the roll damping formulas and the Froude number: Lpp, beam, draft,
//     Cb, Cm, bilge radius (m, -);
//   - roll damping: model (none, percent of critical added to the potential damping, Ikeda),
//     the percentage (editable with that model only) and the reference roll amplitude (degrees
//     in the GUI, rad in core) that linearises the damping for regular-wave RAOs;
//   - the target natural roll period (s) with "Tune" (core tuneRollPeriod() by zG or r44, after
//     a panel-method run at frequencies bracketing the natural periods, exactly as
//     `davit-cli vessel tune`; off the GUI thread with progress and Cancel);
//   - the appendages (bilge keel pairs, skeg, rudders, fins, propellers; one table) and the
//     named points (crane tip, lifting point, ...; body axes, m).
// Field object names (for setFieldText()): vesselDraft, vesselTrimDeg, vesselHeelDeg,
// vesselMass, vesselXG/YG/ZG, vesselR44/R55/R66, vesselIxx/Iyy/Izz/Ixy/Ixz/Iyz, vesselLpp,
// vesselBeam, vesselHullDraft, vesselCb, vesselCm, vesselBilgeRadius, vesselPercentCritical,
// vesselRollAmplitudeDeg, vesselTargetRoll; combos vesselInertiaKind (0 radii, 1 tensor) and
// vesselRollDampingModel (0 none, 1 percent of critical, 2 Ikeda).
//
// Every edit goes through StudyDocument::editVessel(): checked exactly as the vessel reader
// checks a file (a refused value shows the core's error text under the fields and changes
// nothing), one undo step on the study's QUndoStack (repeated edits of one field merge), and
// written (atomically, core writeVessel) when the study is saved. A field that does not apply
// to the vessel's present choice (radii while it has a tensor, the tensor while it has radii,
// the percentage with another damping model) is read-only and refuses an edit.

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

    /// When a field applies (editable) for the vessel shown; null: always.
    using Applies = std::function<bool(const Vessel&)>;
    QLineEdit* addNumberField(QFormLayout* form, const QString& label, const QString& objectName,
                              const QString& field, std::function<double(const Vessel&)> get,
                              std::function<void(Vessel&, double)> set, const QString& unit,
                              Applies applies = {}, const QString& whyNot = {});
    void setInertiaKind(bool tensor);
    void setRollDampingModel(int index);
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
        Applies applies;
        QString whyNot; ///< shown when an edit is tried while it does not apply
    };
    std::vector<Field> m_fields;
    QComboBox* m_inertiaKind = nullptr;
    QWidget* m_tensorBox = nullptr;
    QLabel* m_inertiaNote = nullptr;
    QComboBox* m_rollModel = nullptr;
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
