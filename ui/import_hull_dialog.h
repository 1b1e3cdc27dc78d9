#pragma once
// File > Import Hull: a hull from one of two sources, previewed in a 3D view and transformed.
//  - a file: .gdf, NEMOH .dat or .stl (core/mesh/mesh_io.h);
//  - a generator of core/mesh/generators.h with its parameters: hemisphere (radius), vertical
//    cylinder (radius, draft, freeboard), box (L, B, T, freeboard), Wigley (L, B, T, c1, c2, c3,
//    freeboard), S175 (draft), the demo frigate and RHIB; each with the wanted number of wet
//    panels. Box, Wigley, frigate and RHIB also take the grading toward a gap (GapGrading:
//    "grade" = panel size in the band, 0 = uniform; "grade_x", "grade_half_length",
//    "grade_depth", "grade_growth"); the frigate's default is the demo mesh's grading.
//    Generated hulls are in body axes (origin on the waterline, z up).
// Transform: x' = R (s x) + t with scale s, rotation R = rotationXYZ(roll, pitch, yaw)
// (core/mesh/mesh_ops.h) and offset t in metres. Reading and generating run off the GUI
// thread. A file that cannot be read (or parameters a generator refuses) shows the core's
// error text and yields no hull.

#include "mesh/panel_mesh.h"
#include "study_document.h"

#include <QDialog>
#include <QMap>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QDialogButtonBox;
class QRadioButton;
class QStackedWidget;
class QTimer;

namespace davit::ui {

class HullView;

/// The generators offered: kind names as in `davit-cli mesh generate KIND`.
QStringList hullGeneratorKinds();
/// Parameter names of a generator (e.g. box: length, beam, draft, freeboard, panels), SI units.
QStringList hullGeneratorParameters(const QString& kind);
/// Runs a generator (throws davit::Error for impossible parameters). Missing parameters take
/// the dialog's defaults.
PanelMesh generateHull(const QString& kind, const QMap<QString, double>& parameters);
/// One-line description, e.g. "box: length 10 m, beam 4 m, draft 2 m, freeboard 1 m, 600 wet
/// panels".
QString hullGeneratorDescription(const QString& kind, const QMap<QString, double>& parameters);

class ImportHullDialog : public QDialog {
    Q_OBJECT
public:
    explicit ImportHullDialog(QWidget* parent = nullptr);

    /// Starts reading `path` (asynchronously; the source becomes "file"); loadFinished() follows.
    void load(const QString& path);
    /// Starts generating (asynchronously; the source becomes "generator"); parameters not given
    /// keep the form's values. loadFinished() follows.
    void generate(const QString& kind, const QMap<QString, double>& parameters = {});
    bool isLoading() const { return m_loading; }
    /// The transformed mesh (empty when nothing was read).
    PanelMesh mesh() const;
    bool hasMesh() const { return m_raw.nPanels() > 0; }
    QString errorText() const;
    QString filePath() const;
    bool isGenerated() const;
    /// The current generator's description ("" for a file).
    QString generatorText() const;
    QString hullName() const;

    void setTransform(double scale, const Eigen::Vector3d& offset, const Eigen::Vector3d& rpyDeg);
    double scale() const;
    Eigen::Vector3d offset() const;
    Eigen::Vector3d rotationDeg() const;

    /// What the study keeps: name, file (empty when generated), untransformed mesh, transform,
    /// generator description, and the transformed mesh.
    ImportedHull importedHull() const;

signals:
    void loadFinished(bool ok);

private:
    void browse();
    void updatePreview();
    void updateSource();
    void startGenerate();
    QMap<QString, double> generatorValues() const;
    void finishMesh(int gen, PanelMesh m, const QString& description);
    void failMesh(int gen, const QString& error);

    QRadioButton* m_fromFile = nullptr;
    QRadioButton* m_fromGenerator = nullptr;
    QWidget* m_fileRow = nullptr;
    QWidget* m_generatorBox = nullptr;
    QLineEdit* m_file = nullptr;
    QComboBox* m_kind = nullptr;
    QStackedWidget* m_parameterPages = nullptr;
    QMap<QString, QMap<QString, QDoubleSpinBox*>> m_parameters; ///< kind -> name -> box
    QTimer* m_generateTimer = nullptr;
    QLineEdit* m_name = nullptr;
    QDoubleSpinBox* m_scale = nullptr;
    QDoubleSpinBox* m_offset[3] = {};
    QDoubleSpinBox* m_rotation[3] = {};
    QLabel* m_info = nullptr;
    QLabel* m_error = nullptr;
    HullView* m_preview = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
    PanelMesh m_raw;
    QString m_rawDescription; ///< generator description of m_raw ("" for a file)
    bool m_loading = false;
    int m_generation = 0;
};

} // namespace davit::ui
