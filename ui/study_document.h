#pragma once
// The open study in the GUI: a davit::Study (core/study/study.h, the same JSON file the CLI
// reads), its file, an undo stack of edits, the vessel definitions being edited
// (core/motion/vessel.h) and the hulls imported or generated for inspection.
//
// Every edit goes through edit() or editVessel(), which push a command holding the document
// state before and after (the study and the edited vessel definitions; so undo/redo restore
// exactly what was there); consecutive edits of the same field (e.g. a spin box being turned)
// merge into one undo step. changed() is emitted after every edit, undo and redo, and after
// open/save.
//
// Vessel definitions live in their own files (the study refers to them). An edited vessel is
// kept in memory, keyed by its file, until save(), which writes every referenced vessel whose
// definition differs from its file (core writeVessel, atomic). A bundled vessel (under the
// resources folder, e.g. the demo's) is never overwritten: save() copies it next to the study
// as "<study name>-<vessel file>" (hull path rebased) and points the study at the copy, as one
// more undoable step.
//
// Imported hulls are kept with the study under the extra top-level key "imported_hulls" of the
// study file (core's reader ignores keys it does not know, so the CLI still reads the file):
//   "imported_hulls": [ {"name": "box", "file": "demo-box.gdf", "scale": 1,
//                        "offset_m": [x, y, z], "rotation_deg": [roll, pitch, yaw],
//                        "generator": "box L 10 m, ..."} ]
// "file" is relative to the study's folder when possible; the mesh shown is
// x' = R(roll, pitch, yaw) (scale x) + offset applied to the file's coordinates. A generated
// hull (no file yet) is written by save() as "<study name>-<hull name>.gdf" next to the study
// (core writeGdf, atomic), untransformed, and referred to with its transform.

#include "mesh/panel_mesh.h"
#include "motion/vessel.h"
#include "study/setup.h"
#include "study/study.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace davit::ui {

/// x' = R (s x) + t with R = rotationXYZ(roll, pitch, yaw) (mesh/mesh_ops.h), degrees, metres.
PanelMesh transformedMesh(PanelMesh raw, double scale, const Eigen::Vector3d& offset,
                          const Eigen::Vector3d& rotationDeg);

/// A hull imported or generated for inspection (File > Import Hull): shown in the tree and the
/// 3D view and kept in the study file (see above); not a vessel of the computation.
struct ImportedHull {
    ImportedHull() = default;
    /// A hull whose transform is unknown: `mesh` is kept as it is (saved as its own .gdf).
    ImportedHull(QString name_, QString sourceFile_, PanelMesh mesh_)
        : name(std::move(name_)), sourceFile(std::move(sourceFile_)), mesh(std::move(mesh_))
    {
    }
    QString name;
    QString sourceFile; ///< absolute; empty for a generated hull not saved yet
    PanelMesh mesh;     ///< transformed as chosen in the import dialog (what is shown)
    /// As read or generated (before the transform); empty when the transform is unknown.
    PanelMesh raw;
    double scale = 1.0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();      ///< m
    Eigen::Vector3d rotationDeg = Eigen::Vector3d::Zero(); ///< roll, pitch, yaw, degrees
    QString generator; ///< the generator and its parameters (empty for a file)
};

enum class VesselRole { Ship, Boat };

class StudyDocument : public QObject {
    Q_OBJECT
public:
    explicit StudyDocument(QObject* parent = nullptr);
    ~StudyDocument() override;

    const Study& study() const { return m_study; }
    bool hasStudy() const { return m_hasStudy; }
    QString filePath() const { return m_path; }
    bool isModified() const { return !m_undo.isClean(); }
    QUndoStack* undoStack() { return &m_undo; }
    const std::vector<ImportedHull>& importedHulls() const { return m_imported; }

    /// Reads a study and its imported hulls (throws davit::Error, leaving the document
    /// unchanged on failure; an imported hull that cannot be read is logged and kept without
    /// panels so that saving does not drop it).
    void open(const QString& path);
    /// Writes atomically the edited vessels, generated hulls and the study (throws
    /// davit::Error). Empty path: the current file.
    void save(const QString& path = {});
    /// Replaces the study without a file (new/demo).
    void reset(const Study& study, const QString& path);

    /// Applies `change` to a copy of the study, validates it (throws davit::InputError and
    /// changes nothing when invalid), and pushes the edit. `field` names what is edited:
    /// consecutive edits with the same field merge into one undo step.
    void edit(const QString& text, const QString& field, const std::function<void(Study&)>& change);

    void addImportedHull(ImportedHull hull);

    // --- Vessel definitions -----------------------------------------------------------------
    /// The vessel file the study refers to for `role`.
    std::filesystem::path vesselPath(VesselRole role) const;
    /// The current definition: the edited one, else read from its file (throws davit::Error).
    Vessel vessel(VesselRole role) const;
    /// True when the definition in memory differs from the vessel's file.
    bool isVesselEdited(VesselRole role) const;
    /// Applies `change` to a copy of the vessel, checks it exactly as the vessel reader does
    /// (throws davit::InputError with the core's text and changes nothing when invalid) and
    /// pushes the edit (merging consecutive edits of the same `field`).
    void editVessel(VesselRole role, const QString& text, const QString& field,
                    const std::function<void(Vessel&)>& change);
    /// The edited vessel definitions in memory (those that differ from their file), what the
    /// study session runs instead of the files (study/setup.h VesselOverrides; nothing is
    /// written). Never throws.
    VesselOverrides vesselOverrides() const;
    /// `v` written and read back by the core vessel JSON code (all of the reader's checks);
    /// throws InputError/FileError naming the key. `source` names it in the message.
    static Vessel checkedVessel(const Vessel& v, const std::string& source);

    /// Used by the undo commands.
    void setStudyInternal(const Study& s);
    void setStateInternal(const Study& s, const std::map<std::string, Vessel>& vessels);
    void setImportedInternal(std::vector<ImportedHull> v);
    const std::map<std::string, Vessel>& vesselsInternal() const { return m_vessels; }

signals:
    void changed();
    /// The file name changed (open, save as).
    void fileChanged(const QString& path);

private:
    bool differsFromFile(const std::filesystem::path& path, const Vessel& v) const;
    std::vector<ImportedHull> readImportedHulls(const QString& studyPath) const;
    void writeStudyWithHulls(const Study& s, const std::filesystem::path& target,
                             const std::vector<ImportedHull>& hulls) const;

    Study m_study;
    bool m_hasStudy = false;
    QString m_path;
    QUndoStack m_undo;
    std::vector<ImportedHull> m_imported;
    /// Vessel definitions edited in this session, by absolute file path.
    std::map<std::string, Vessel> m_vessels;
};

} // namespace davit::ui
