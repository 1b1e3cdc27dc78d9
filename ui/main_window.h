#pragma once
// The Davit main window: study tree and editors (left), 3D view / polar plots (centre),
// messages (bottom, fed by davit::log), status bar with progress and Cancel. Menus: File (Open,
// Open Demo, Save, Save As, recent files, Import Hull, Quit), Edit (Undo, Redo), View (standard
// views, edges, normals, waterplane), Study (Run, Cancel), Help (About). Layout and recent files
// persist in QSettings. Long work (loading hulls, running the study) runs on worker threads.

#include "polar_painter.h"

#include <QMainWindow>

#include <memory>
#include <string>
#include <utility>

class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTreeWidget;
class QTreeWidgetItem;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QTabWidget;
class QMenu;
class QTimer;

namespace davit {
struct StudyResults;
struct Study;
} // namespace davit

namespace davit::ui {

class StudyDocument;
class HullView;
class PolarCompareWidget;
class LineChartView;
class BackgroundTask;
class LimitsEditor;
class FrequencyGridEditor;
class CacheView;
class CraneEditor;
class VesselEditor;
class SessionAdapter;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a study file; throws davit::Error on failure (the caller shows it).
    void openStudy(const QString& path);
    StudyDocument* document() const { return m_doc; }
    HullView* hullView() const { return m_view; }
    PolarCompareWidget* polarWidget() const { return m_polar; }

    /// Processes events until no background work runs (or timeoutMs passes). True when idle.
    bool waitIdle(int timeoutMs);
    /// Text of the messages panel.
    QString messagesText() const;

    /// Edits used by the editors (and tests): each is one undoable step.
    void setGap(double gapM);

    // ---- vessel properties editor ----
    /// The vessel properties editor (in its own window; created on first use).
    VesselEditor* vesselEditor();
    /// Shows the vessel properties editor for the ship (role 0) or the boat (role 1).
    void showVesselEditor(int role);

    // ---- results (polar plots, cell charts, export, limits, cache) ----
    /// The last finished run (kept up to date by what-if recomputes); null before a run.
    std::shared_ptr<const StudyResults> results() const;
    /// The study session the window shows (core/study/study_session.h behind its adapter).
    SessionAdapter* session() const { return m_session; }
    LineChartView* raoChart() const { return m_raoChart; }
    LineChartView* spectrumChart() const { return m_spectrumChart; }
    LimitsEditor* limitsEditor() const { return m_limitsEditor; }
    FrequencyGridEditor* frequencyEditor() const { return m_frequencyEditor; }
    /// Writes the plot of configuration `config` (0 interaction, 1 alone, 2 difference, as the
    /// export combo) to path (.png, .svg, .pdf). False with *error set on failure.
    bool exportPlotTo(const QString& path, int config, QString* error = nullptr);
    /// Writes the grid of configuration `config` as CSV (core writePolarCsv).
    bool exportGridTo(const QString& path, int config, QString* error = nullptr);
    /// The grid and paint options an export of `config` writes (0 interaction, 1 alone,
    /// 2 difference as shown, 3 free_floating of the shown parameter); an empty grid when none.
    std::pair<PolarGrid, PolarPaintOptions> exportSource(int config) const;
    /// The cache file the study runs use (base/paths.h defaultCachePath: $DAVIT_CACHE, XDG).
    QString cachePath() const;
    /// Status bar text (tests).
    QString statusText() const;

public slots:
    void showAbout();
    void openDemo();
    void runStudy();
    void cancelWork();
    bool save();
    bool saveAs();
    void importHull();
    /// Tools > Cache…: a non-modal cache view (deleted on close).
    CacheView* openCacheView();

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void buildMenus();
    void buildDocks();
    void buildEditors();
    void refreshEditors();
    void refreshTree();
    void scheduleScene();
    void rebuildScene();
    void addRecent(const QString& path);
    void updateRecentMenu();
    void updateTitle();
    void showResults();
    void showCell(int speed, int heading);
    void exportPlot();
    void exportGrid();
    void appendMessage(int level, const QString& text);
    void trackTask(BackgroundTask* task, bool showProgress);
    /// Runs an edit and reports a rejected value in the messages panel.
    void tryEdit(const QString& text, const QString& field,
                 const std::function<void(davit::Study&)>& change);
    int currentParameter() const;
    /// Adds the Tools menu (Cache…, Operator limits) and the limits dock; wires the what-if
    /// recompute to study edits. Called once from buildMenus.
    void addResultsMenus();
    /// Adds Edit > Ship/Boat vessel properties… Called once from buildMenus.
    void addEditorMenus();
    /// The session's signals: a run finished, a what-if update (limits at once, sea state in
    /// the background), what the shown results lack after an edit, a failure.
    void connectSession();
    void runFinished(double seconds);
    /// One line: where the hydrodynamics came from, timings, operable fractions.
    QString resultsInfoText() const;

    StudyDocument* m_doc = nullptr;
    HullView* m_view = nullptr;
    QTabWidget* m_tabs = nullptr;
    PolarCompareWidget* m_polar = nullptr;
    LineChartView* m_raoChart = nullptr;
    LineChartView* m_spectrumChart = nullptr;
    QComboBox* m_parameter = nullptr;
    QComboBox* m_statistic = nullptr;
    QComboBox* m_exportConfig = nullptr;
    QTreeWidget* m_tree = nullptr;
    QStackedWidget* m_editors = nullptr;
    QPlainTextEdit* m_messages = nullptr;
    QLabel* m_statusText = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancel = nullptr;
    QMenu* m_recentMenu = nullptr;
    QTimer* m_sceneTimer = nullptr;

    // Editors
    QComboBox* m_side = nullptr;
    QDoubleSpinBox* m_gap = nullptr;
    CraneEditor* m_crane = nullptr;
    QDoubleSpinBox* m_offset = nullptr;
    QDoubleSpinBox* m_yaw = nullptr;
    QLineEdit* m_seaName = nullptr;
    QComboBox* m_spectrum = nullptr;
    QDoubleSpinBox* m_hs = nullptr;
    QDoubleSpinBox* m_tp = nullptr;
    QDoubleSpinBox* m_gamma = nullptr;
    QDoubleSpinBox* m_spreading = nullptr;
    QDoubleSpinBox* m_speedFrom = nullptr;
    QDoubleSpinBox* m_speedTo = nullptr;
    QDoubleSpinBox* m_speedStep = nullptr;
    QDoubleSpinBox* m_headFrom = nullptr;
    QDoubleSpinBox* m_headTo = nullptr;
    QDoubleSpinBox* m_headStep = nullptr;
    QComboBox* m_studyStatistic = nullptr;
    QLabel* m_vesselsText = nullptr;
    bool m_refreshing = false;

    int m_sceneGeneration = 0;
    int m_runningTasks = 0;
    BackgroundTask* m_sceneTask = nullptr;
    SessionAdapter* m_session = nullptr;
    LimitsEditor* m_limitsEditor = nullptr;
    FrequencyGridEditor* m_frequencyEditor = nullptr;
    VesselEditor* m_vesselEditor = nullptr;
    QWidget* m_vesselWindow = nullptr;
    QString m_whatIfNote;        ///< how the shown results were last updated
    bool m_resultsStale = false; ///< the study differs from the run beyond sea/limits
};

/// Multi-line text with the versions of Davit, Qt, VTK, Eigen and SQLite.
QString versionsText();

} // namespace davit::ui
