#include "main_window.h"

#include "background_task.h"
#include "cache_view.h"
#include "crane_editor.h"
#include "hull_view.h"
#include "import_hull_dialog.h"
#include "limits_editor.h"
#include "line_chart.h"
#include "polar_painter.h"
#include "polar_policy.h"
#include "polar_view.h"
#include "session_adapter.h"
#include "study_document.h"
#include "study_scene.h"
#include "vessel_editor.h"

#include "base/error.h"
#include "base/library_versions.h"
#include "base/log.h"
#include "base/paths.h"
#include "base/units.h"
#include "base/version.h"
#include "davit_core.h"
#include "motion/vessel.h"
#include "ops/lar_statistics.h"
#include "ops/limits.h"
#include "study/pipeline.h"

#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QThread>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

// The icon resources live in the static davit_ui library: register them explicitly.
static void initDavitResources()
{
    Q_INIT_RESOURCE(resources);
}

namespace davit::ui {

namespace {

constexpr int kMaxRecent = 8;
constexpr int kPageVessels = 0, kPagePlacement = 1, kPageSea = 2, kPageGrid = 3, kPageResults = 4;

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, double step, int decimals,
                     const QString& suffix)
{
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false);
    return s;
}

/// A uniform grid from..to by step (inclusive within half a step), in the units given.
std::vector<double> uniformGrid(double from, double to, double step, double toSi)
{
    std::vector<double> v;
    if (step <= 0 || to < from)
        return v;
    const int n = static_cast<int>(std::floor((to - from) / step + 0.5));
    for (int i = 0; i <= n; ++i)
        v.push_back((from + i * step) * toSi);
    return v;
}

} // namespace

QString versionsText()
{
    return QStringLiteral(
               "Davit %1\nQt %2 (runtime), built with %3\nVTK %4\nEigen %5\nSQLite %6\n\n")
               .arg(QString::fromLatin1(kVersion), qVersion(), QStringLiteral(QT_VERSION_STR),
                    HullView::vtkVersion(), QString::fromStdString(eigenVersion()),
                    QString::fromStdString(sqliteVersion())) +
           QString::fromStdString(buildInfo());
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    initDavitResources();
    setObjectName(QStringLiteral("DavitMainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/davit.svg")));
    m_doc = new StudyDocument(this);
    m_session = new SessionAdapter(m_doc, this);

    m_tabs = new QTabWidget(this);
    m_view = new HullView(m_tabs);
    m_tabs->addTab(m_view, tr("3D view"));

    auto* results = new QWidget(m_tabs);
    auto* rl = new QVBoxLayout(results);
    auto* bar = new QHBoxLayout;
    m_parameter = new QComboBox(results);
    m_parameter->setObjectName(QStringLiteral("parameterCombo"));
    m_statistic = new QComboBox(results);
    m_statistic->addItems({tr("significant"), tr("RMS")});
    m_exportConfig = new QComboBox(results);
    m_exportConfig->addItems({QStringLiteral("interaction"), QStringLiteral("alone"),
                              QStringLiteral("difference"), QStringLiteral("free_floating")});
    m_exportConfig->setToolTip(tr("alone: no interaction (boat held by its lines); "
                                  "free_floating: no interaction and no lines"));
    auto* exportPlot = new QPushButton(tr("Export plot…"), results);
    auto* exportGrid = new QPushButton(tr("Export grid (CSV)…"), results);
    bar->addWidget(new QLabel(tr("Parameter:"), results));
    bar->addWidget(m_parameter, 1);
    bar->addWidget(new QLabel(tr("Statistic:"), results));
    bar->addWidget(m_statistic);
    bar->addSpacing(20);
    bar->addWidget(m_exportConfig);
    bar->addWidget(exportPlot);
    bar->addWidget(exportGrid);
    rl->addLayout(bar);
    auto* split = new QSplitter(Qt::Vertical, results);
    m_polar = new PolarCompareWidget(split);
    auto* charts = new QSplitter(Qt::Horizontal, split);
    m_raoChart = new LineChartView(charts);
    m_spectrumChart = new LineChartView(charts);
    split->addWidget(m_polar);
    split->addWidget(charts);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    rl->addWidget(split, 1);
    m_tabs->addTab(results, tr("Polar plots"));
    m_polar->clear(tr("No results yet: Study > Run (Ctrl+R)."));
    connect(m_parameter, &QComboBox::currentIndexChanged, this, &MainWindow::showResults);
    connect(m_statistic, &QComboBox::currentIndexChanged, this, &MainWindow::showResults);
    connect(exportPlot, &QPushButton::clicked, this, &MainWindow::exportPlot);
    connect(exportGrid, &QPushButton::clicked, this, &MainWindow::exportGrid);
    connect(m_polar, &PolarCompareWidget::cellClicked, this, &MainWindow::showCell);
    setCentralWidget(m_tabs);

    m_statusText = new QLabel(tr("Ready"), this);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(240);
    m_progress->hide();
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("cancelButton"));
    m_cancel->hide();
    connect(m_cancel, &QPushButton::clicked, this, &MainWindow::cancelWork);
    statusBar()->addWidget(m_statusText, 1);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);

    buildDocks();
    buildMenus();

    m_sceneTimer = new QTimer(this);
    m_sceneTimer->setSingleShot(true);
    m_sceneTimer->setInterval(120); // coalesce a burst of spin-box edits into one rebuild
    connect(m_sceneTimer, &QTimer::timeout, this, &MainWindow::rebuildScene);

    connect(m_doc, &StudyDocument::changed, this, [this] {
        refreshEditors();
        refreshTree();
        updateTitle();
        scheduleScene();
    });
    connect(m_doc->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(m_view, &HullView::panelPicked, this, [this](const PanelPick& p) {
        m_statusText->setText(p.describe());
        if (p.valid())
            appendMessage(
                static_cast<int>(p.warning.isEmpty() ? LogLevel::Info : LogLevel::Warning),
                p.describe());
    });

    // davit::log -> messages panel (from any thread; delivered on the GUI thread).
    QPointer<MainWindow> self(this);
    setLogSink([self](LogLevel level, std::string_view msg) {
        const QString text = QString::fromUtf8(msg.data(), static_cast<qsizetype>(msg.size()));
        if (self)
            QMetaObject::invokeMethod(
                self.data(),
                [self, level, text] {
                    if (self)
                        self->appendMessage(static_cast<int>(level), text);
                },
                Qt::QueuedConnection);
    });

    resize(1280, 820);
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    updateRecentMenu();
    refreshEditors();
    refreshTree();
    updateTitle();
}

MainWindow::~MainWindow()
{
    // The document is a child, deleted by ~QWidget after this body and the members: its undo
    // stack then emits cleanChanged, which must not reach updateTitle() on a window that is no
    // longer a MainWindow (UBSan: "downcast ... which does not point to an object of type
    // 'MainWindow'").
    disconnect(m_doc, nullptr, this, nullptr);
    disconnect(m_doc->undoStack(), nullptr, this, nullptr);
    setLogSink({});
    m_session->cancel();
    if (m_sceneTask)
        m_sceneTask->cancel();
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (m_doc->isModified()) {
        const auto r = QMessageBox::question(
            this, tr("Davit"), tr("The study has unsaved changes. Save them?"),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
        if (r == QMessageBox::Cancel || (r == QMessageBox::Save && !save())) {
            e->ignore();
            return;
        }
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    e->accept();
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Open study"), QString(),
                                                       tr("Davit studies (*.davit *.json)"));
        if (f.isEmpty())
            return;
        try {
            openStudy(f);
        } catch (const std::exception& e) {
            QMessageBox::critical(this, tr("Open study"), QString::fromUtf8(e.what()));
        }
    });
    file->addAction(tr("Open &Demo"), this, &MainWindow::openDemo);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addSeparator();
    file->addAction(tr("&Import Hull…"), QKeySequence(tr("Ctrl+I")), this, &MainWindow::importHull);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_doc->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_doc->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Bow view"), QKeySequence(tr("Ctrl+1")), this,
                    [this] { m_view->setStandardView(StandardView::Bow); });
    view->addAction(tr("B&eam view"), QKeySequence(tr("Ctrl+2")), this,
                    [this] { m_view->setStandardView(StandardView::Beam); });
    view->addAction(tr("&Plan view"), QKeySequence(tr("Ctrl+3")), this,
                    [this] { m_view->setStandardView(StandardView::Plan); });
    view->addAction(tr("&Isometric view"), QKeySequence(tr("Ctrl+4")), this,
                    [this] { m_view->setStandardView(StandardView::Isometric); });
    view->addAction(tr("&Fit to scene"), this, [this] { m_view->fitCamera(); });
    view->addSeparator();
    QAction* edges = view->addAction(tr("Panel &edges"));
    edges->setCheckable(true);
    edges->setChecked(m_view->showEdges());
    connect(edges, &QAction::toggled, m_view, &HullView::setShowEdges);
    QAction* normals = view->addAction(tr("Panel &normals"));
    normals->setCheckable(true);
    normals->setChecked(m_view->showNormals());
    connect(normals, &QAction::toggled, m_view, &HullView::setShowNormals);
    QAction* water = view->addAction(tr("Calm &waterplane"));
    water->setCheckable(true);
    water->setChecked(m_view->showWaterplane());
    connect(water, &QAction::toggled, m_view, &HullView::setShowWaterplane);
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>())
        view->addAction(d->toggleViewAction());

    QMenu* study = menuBar()->addMenu(tr("&Study"));
    study->addAction(tr("&Run"), QKeySequence(tr("Ctrl+R")), this, &MainWindow::runStudy);
    study->addAction(tr("&Cancel"), QKeySequence(tr("Esc")), this, &MainWindow::cancelWork);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Davit"), this, &MainWindow::showAbout);
    addResultsMenus();
    addEditorMenus();
}

void MainWindow::buildDocks()
{
    auto* studyDock = new QDockWidget(tr("Study"), this);
    studyDock->setObjectName(QStringLiteral("studyDock"));
    auto* panel = new QWidget(studyDock);
    auto* pl = new QVBoxLayout(panel);
    m_tree = new QTreeWidget(panel);
    m_tree->setObjectName(QStringLiteral("studyTree"));
    m_tree->setHeaderHidden(true);
    m_editors = new QStackedWidget(panel);
    pl->addWidget(m_tree, 2);
    pl->addWidget(m_editors, 3);
    studyDock->setWidget(panel);
    addDockWidget(Qt::LeftDockWidgetArea, studyDock);
    buildEditors();
    connect(m_tree, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (!item)
            return;
        const int page = item->data(0, Qt::UserRole).toInt();
        m_editors->setCurrentIndex(page);
        const int param = item->data(0, Qt::UserRole + 1).toInt();
        if (page == kPageResults && param > 0) {
            m_parameter->setCurrentIndex(param - 1);
            m_tabs->setCurrentIndex(1);
        }
    });

    auto* msgDock = new QDockWidget(tr("Messages"), this);
    msgDock->setObjectName(QStringLiteral("messagesDock"));
    m_messages = new QPlainTextEdit(msgDock);
    m_messages->setObjectName(QStringLiteral("messages"));
    m_messages->setReadOnly(true);
    m_messages->setMaximumBlockCount(5000);
    msgDock->setWidget(m_messages);
    addDockWidget(Qt::BottomDockWidgetArea, msgDock);
}

void MainWindow::buildEditors()
{
    // Vessels
    auto* vessels = new QWidget(m_editors);
    auto* vl = new QVBoxLayout(vessels);
    m_vesselsText = new QLabel(vessels);
    m_vesselsText->setWordWrap(true);
    m_vesselsText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    vl->addWidget(m_vesselsText);
    auto* chooseShip = new QPushButton(tr("Choose ship vessel file…"), vessels);
    auto* chooseBoat = new QPushButton(tr("Choose boat vessel file…"), vessels);
    auto* import = new QPushButton(tr("Import or generate hull for inspection…"), vessels);
    auto* editShip = new QPushButton(tr("Ship properties…"), vessels);
    editShip->setObjectName(QStringLiteral("editShipButton"));
    auto* editBoat = new QPushButton(tr("Boat properties…"), vessels);
    editBoat->setObjectName(QStringLiteral("editBoatButton"));
    vl->addWidget(editShip);
    vl->addWidget(editBoat);
    vl->addWidget(chooseShip);
    vl->addWidget(chooseBoat);
    vl->addWidget(import);
    connect(editShip, &QPushButton::clicked, this, [this] { showVesselEditor(0); });
    connect(editBoat, &QPushButton::clicked, this, [this] { showVesselEditor(1); });
    // Double-click a vessel in the study tree: its properties editor.
    connect(m_tree, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        const int role = item ? item->data(0, Qt::UserRole + 2).toInt() : 0;
        if (role > 0)
            showVesselEditor(role - 1);
    });
    vl->addStretch(1);
    auto chooseVessel = [this](bool ship) {
        const QString f = QFileDialog::getOpenFileName(this, tr("Vessel file"), QString(),
                                                       tr("Davit vessels (*.json)"));
        if (f.isEmpty())
            return;
        tryEdit(ship ? tr("Choose ship") : tr("Choose boat"), {}, [f, ship](Study& s) {
            (ship ? s.ship : s.boat) = std::filesystem::absolute(f.toStdString());
        });
    };
    connect(chooseShip, &QPushButton::clicked, this, [=] { chooseVessel(true); });
    connect(chooseBoat, &QPushButton::clicked, this, [=] { chooseVessel(false); });
    connect(import, &QPushButton::clicked, this, &MainWindow::importHull);
    m_editors->addWidget(vessels);

    // Placement
    auto* placement = new QWidget(m_editors);
    auto* pf = new QFormLayout(placement);
    m_side = new QComboBox(placement);
    m_side->addItems({tr("starboard"), tr("port")});
    m_gap = spin(placement, 0.01, 999, 0.1, 2, QStringLiteral(" m"));
    m_gap->setObjectName(QStringLiteral("gapSpin"));
    m_gap->setToolTip(tr("Ship side to boat side at the waterline"));
    m_offset = spin(placement, -500, 500, 0.5, 2, QStringLiteral(" m"));
    m_offset->setToolTip(tr("Boat reference point x minus the crane's x (its pedestal, else the "
                            "ship's crane_tip point), ship axes"));
    m_yaw = spin(placement, -180, 180, 1, 1, QStringLiteral("°"));
    m_yaw->setToolTip(tr("Boat heading relative to the ship, positive bow to port"));
    pf->addRow(tr("Boat side"), m_side);
    pf->addRow(tr("Gap at waterline"), m_gap);
    pf->addRow(tr("Longitudinal offset"), m_offset);
    pf->addRow(tr("Yaw"), m_yaw);
    connect(m_side, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (!m_refreshing)
            tryEdit(tr("Change boat side"), QStringLiteral("placement.side"), [i](Study& s) {
                s.placement.side = i == 0 ? BoatSide::Starboard : BoatSide::Port;
            });
    });
    connect(m_gap, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_refreshing)
            setGap(v);
    });
    connect(m_offset, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_refreshing)
            tryEdit(tr("Change longitudinal offset"), QStringLiteral("placement.offset"),
                    [v](Study& s) { s.placement.longitudinalOffset = v; });
    });
    connect(m_yaw, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_refreshing)
            tryEdit(tr("Change yaw"), QStringLiteral("placement.yaw"),
                    [v](Study& s) { s.placement.yaw = degToRad(v); });
    });
    m_crane = new CraneEditor(placement);
    pf->addRow(m_crane);
    connect(m_crane, &CraneEditor::edited, this, [this](const CraneSpec& c) {
        if (!m_refreshing)
            tryEdit(tr("Change crane"), QStringLiteral("crane"), [c](Study& s) { s.crane = c; });
    });
    m_editors->addWidget(placement);

    // Sea state
    auto* sea = new QWidget(m_editors);
    auto* sf = new QFormLayout(sea);
    m_seaName = new QLineEdit(sea);
    m_spectrum = new QComboBox(sea);
    m_spectrum->addItems({QStringLiteral("jonswap"), QStringLiteral("bretschneider")});
    m_hs = spin(sea, 0.01, 30, 0.05, 2, QStringLiteral(" m"));
    m_tp = spin(sea, 1, 40, 0.1, 2, QStringLiteral(" s"));
    m_gamma = spin(sea, 1, 10, 0.1, 2, QString());
    m_spreading = spin(sea, 0, 100, 1, 1, QString());
    m_spreading->setToolTip(tr("0: long-crested; s > 0: cos^2s spreading"));
    sf->addRow(tr("Name"), m_seaName);
    sf->addRow(tr("Spectrum"), m_spectrum);
    sf->addRow(tr("Hs"), m_hs);
    sf->addRow(tr("Tp"), m_tp);
    sf->addRow(tr("JONSWAP γ"), m_gamma);
    sf->addRow(tr("Spreading s"), m_spreading);
    connect(m_seaName, &QLineEdit::editingFinished, this, [this] {
        if (!m_refreshing)
            tryEdit(tr("Rename sea state"), QStringLiteral("sea.name"),
                    [t = m_seaName->text().toStdString()](Study& s) { s.sea.name = t; });
    });
    connect(m_spectrum, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_refreshing)
            tryEdit(
                tr("Change spectrum"), QStringLiteral("sea.spectrum"),
                [t = m_spectrum->currentText().toStdString()](Study& s) { s.sea.spectrum = t; });
    });
    auto seaSpin = [this](QDoubleSpinBox* box, const QString& text, const QString& field,
                          double SeaStateSpec::*member) {
        connect(box, &QDoubleSpinBox::valueChanged, this, [=, this](double v) {
            if (!m_refreshing)
                tryEdit(text, field, [=](Study& s) { s.sea.*member = v; });
        });
    };
    seaSpin(m_hs, tr("Change Hs"), QStringLiteral("sea.hs"), &SeaStateSpec::hs);
    seaSpin(m_tp, tr("Change Tp"), QStringLiteral("sea.tp"), &SeaStateSpec::tp);
    seaSpin(m_gamma, tr("Change γ"), QStringLiteral("sea.gamma"), &SeaStateSpec::gamma);
    seaSpin(m_spreading, tr("Change spreading"), QStringLiteral("sea.s"),
            &SeaStateSpec::spreadingS);
    m_editors->addWidget(sea);

    // Speeds and headings
    auto* grid = new QWidget(m_editors);
    auto* gf = new QFormLayout(grid);
    m_speedFrom = spin(grid, 0, 60, 1, 1, QStringLiteral(" kn"));
    m_speedTo = spin(grid, 0, 60, 1, 1, QStringLiteral(" kn"));
    m_speedStep = spin(grid, 0.1, 60, 0.5, 1, QStringLiteral(" kn"));
    m_headFrom = spin(grid, 0, 360, 5, 1, QStringLiteral("°"));
    m_headTo = spin(grid, 0, 360, 5, 1, QStringLiteral("°"));
    m_headStep = spin(grid, 0.5, 180, 5, 1, QStringLiteral("°"));
    m_studyStatistic = new QComboBox(grid);
    m_studyStatistic->addItems({QStringLiteral("significant"), QStringLiteral("rms")});
    gf->addRow(tr("Speeds from"), m_speedFrom);
    gf->addRow(tr("to"), m_speedTo);
    gf->addRow(tr("step"), m_speedStep);
    gf->addRow(tr("Headings μ from"), m_headFrom);
    gf->addRow(tr("to"), m_headTo);
    gf->addRow(tr("step"), m_headStep);
    gf->addRow(tr("Statistic"), m_studyStatistic);
    auto gridEdit = [this] {
        if (m_refreshing)
            return;
        const auto speeds =
            uniformGrid(m_speedFrom->value(), m_speedTo->value(), m_speedStep->value(), kKnot);
        auto heads =
            uniformGrid(m_headFrom->value(), m_headTo->value(), m_headStep->value(), kPi / 180.0);
        // [0, 2π): a heading of 360° duplicates 0°.
        while (!heads.empty() && heads.back() >= 2 * kPi - 1e-9)
            heads.pop_back();
        tryEdit(tr("Change speeds and headings"), QStringLiteral("grid"),
                [speeds, heads](Study& s) {
                    s.speeds = speeds;
                    s.headings = heads;
                });
    };
    for (QDoubleSpinBox* b :
         {m_speedFrom, m_speedTo, m_speedStep, m_headFrom, m_headTo, m_headStep})
        connect(b, &QDoubleSpinBox::valueChanged, this, gridEdit);
    connect(m_studyStatistic, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_refreshing)
            tryEdit(
                tr("Change statistic"), QStringLiteral("statistic"),
                [t = m_studyStatistic->currentText().toStdString()](Study& s) { s.statistic = t; });
    });
    m_editors->addWidget(grid);

    // Results
    auto* res = new QWidget(m_editors);
    auto* rl = new QVBoxLayout(res);
    auto* run = new QPushButton(tr("Run study"), res);
    rl->addWidget(new QLabel(tr("Runs the panel method (cached), motions and statistics, "
                                "then shows each parameter's polar plot."),
                             res));
    rl->addWidget(run);
    rl->addStretch(1);
    connect(run, &QPushButton::clicked, this, &MainWindow::runStudy);
    m_editors->addWidget(res);
}

void MainWindow::tryEdit(const QString& text, const QString& field,
                         const std::function<void(Study&)>& change)
{
    if (!m_doc->hasStudy())
        return;
    try {
        m_doc->edit(text, field, change);
    } catch (const std::exception& e) {
        appendMessage(static_cast<int>(LogLevel::Error), QString::fromUtf8(e.what()));
        m_statusText->setText(QString::fromUtf8(e.what()));
        refreshEditors(); // back to the study's values
    }
}

void MainWindow::setGap(double gapM)
{
    tryEdit(tr("Change gap"), QStringLiteral("placement.gap"),
            [gapM](Study& s) { s.placement.gap = gapM; });
}

void MainWindow::refreshEditors()
{
    m_refreshing = true;
    const bool has = m_doc->hasStudy();
    m_editors->setEnabled(has);
    if (has) {
        const Study& s = m_doc->study();
        m_vesselsText->setText(tr("<b>Ship</b>: %1<br><b>Boat</b>: %2<br><b>Imported hulls</b>: %3")
                                   .arg(QString::fromStdString(s.ship.string()).toHtmlEscaped(),
                                        QString::fromStdString(s.boat.string()).toHtmlEscaped())
                                   .arg(m_doc->importedHulls().size()));
        m_side->setCurrentIndex(s.placement.side == BoatSide::Starboard ? 0 : 1);
        m_gap->setValue(s.placement.gap);
        m_offset->setValue(s.placement.longitudinalOffset);
        m_yaw->setValue(radToDeg(s.placement.yaw));
        m_crane->setCrane(s.crane);
        m_seaName->setText(QString::fromStdString(s.sea.name));
        m_spectrum->setCurrentText(QString::fromStdString(s.sea.spectrum));
        m_hs->setValue(s.sea.hs);
        m_tp->setValue(s.sea.tp);
        m_gamma->setValue(s.sea.gamma);
        m_spreading->setValue(s.sea.spreadingS);
        if (!s.speeds.empty()) {
            m_speedFrom->setValue(msToKnots(s.speeds.front()));
            m_speedTo->setValue(msToKnots(s.speeds.back()));
            if (s.speeds.size() > 1)
                m_speedStep->setValue(msToKnots(s.speeds[1] - s.speeds[0]));
        }
        if (!s.headings.empty()) {
            m_headFrom->setValue(radToDeg(s.headings.front()));
            m_headTo->setValue(radToDeg(s.headings.back()));
            if (s.headings.size() > 1)
                m_headStep->setValue(radToDeg(s.headings[1] - s.headings[0]));
        }
        m_studyStatistic->setCurrentText(QString::fromStdString(s.statistic));
    }
    m_refreshing = false;
}

void MainWindow::refreshTree()
{
    const int page = m_tree->currentItem() ? m_tree->currentItem()->data(0, Qt::UserRole).toInt()
                                           : kPagePlacement;
    m_tree->clear();
    if (!m_doc->hasStudy()) {
        auto* none = new QTreeWidgetItem(m_tree, {tr("No study (File > Open Demo)")});
        none->setData(0, Qt::UserRole, kPageVessels);
        return;
    }
    const Study& s = m_doc->study();
    auto add = [this](QTreeWidgetItem* parent, const QString& text, int pg, int param = 0) {
        auto* it =
            parent ? new QTreeWidgetItem(parent, {text}) : new QTreeWidgetItem(m_tree, {text});
        it->setData(0, Qt::UserRole, pg);
        it->setData(0, Qt::UserRole + 1, param);
        return it;
    };
    QTreeWidgetItem* v = add(nullptr, tr("Vessels"), kPageVessels);
    const QString edited = tr(" (edited)");
    add(v,
        tr("Ship: %1%2")
            .arg(QString::fromStdString(s.ship.filename().string()),
                 m_doc->isVesselEdited(VesselRole::Ship) ? edited : QString()),
        kPageVessels)
        ->setData(0, Qt::UserRole + 2, 1); // vessel role + 1: double-click edits it
    add(v,
        tr("Boat: %1%2")
            .arg(QString::fromStdString(s.boat.filename().string()),
                 m_doc->isVesselEdited(VesselRole::Boat) ? edited : QString()),
        kPageVessels)
        ->setData(0, Qt::UserRole + 2, 2);
    for (const ImportedHull& h : m_doc->importedHulls())
        add(v, tr("Imported: %1 (%2 panels)").arg(h.name).arg(h.mesh.nPanels()), kPageVessels);
    add(nullptr,
        tr("Placement: %1, gap %2 m, offset %3 m, yaw %4°")
            .arg(s.placement.side == BoatSide::Starboard ? tr("starboard") : tr("port"))
            .arg(s.placement.gap)
            .arg(s.placement.longitudinalOffset)
            .arg(radToDeg(s.placement.yaw)),
        kPagePlacement);
    add(nullptr,
        tr("Sea state: %1, Hs %2 m, Tp %3 s")
            .arg(QString::fromStdString(s.sea.name))
            .arg(s.sea.hs)
            .arg(s.sea.tp),
        kPageSea);
    add(nullptr,
        tr("Speeds and headings: %1 × %2, %3")
            .arg(s.speeds.size())
            .arg(s.headings.size())
            .arg(QString::fromStdString(s.statistic)),
        kPageGrid);
    QTreeWidgetItem* r =
        add(nullptr, results() ? tr("Results") : tr("Results (not run)"), kPageResults);
    for (int i = 0; i < m_parameter->count(); ++i)
        add(r, m_parameter->itemText(i), kPageResults, i + 1);
    m_tree->expandAll();
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i)
        if (m_tree->topLevelItem(i)->data(0, Qt::UserRole).toInt() == page) {
            m_refreshing = true;
            m_tree->setCurrentItem(m_tree->topLevelItem(i));
            m_refreshing = false;
            break;
        }
}

void MainWindow::updateTitle()
{
    QString name =
        m_doc->filePath().isEmpty() ? tr("untitled") : QFileInfo(m_doc->filePath()).fileName();
    setWindowTitle(QStringLiteral("%1%2 — Davit").arg(name, m_doc->isModified() ? "*" : ""));
}

void MainWindow::appendMessage(int level, const QString& text)
{
    const char* tags[] = {"debug", "info", "warning", "error"};
    const int l = std::clamp(level, 0, 3);
    m_messages->appendPlainText(QStringLiteral("[%1] %2").arg(QLatin1String(tags[l]), text));
}

QString MainWindow::messagesText() const
{
    return m_messages->toPlainText();
}

void MainWindow::openStudy(const QString& path)
{
    m_doc->open(path); // throws; unchanged on failure
    m_session->clearResults();
    m_resultsStale = false;
    m_whatIfNote.clear();
    m_parameter->clear();
    m_polar->clear(tr("No results yet: Study > Run (Ctrl+R)."));
    addRecent(QFileInfo(path).absoluteFilePath());
    appendMessage(static_cast<int>(LogLevel::Info), tr("Opened %1").arg(path));
    m_statusText->setText(tr("Opened %1").arg(path));
}

void MainWindow::openDemo()
{
    try {
        openStudy(QString::fromStdString(demoStudyPath().string()));
    } catch (const std::exception& e) {
        QMessageBox::critical(this, tr("Open demo"), QString::fromUtf8(e.what()));
    }
}

bool MainWindow::save()
{
    if (!m_doc->hasStudy())
        return false;
    if (m_doc->filePath().isEmpty())
        return saveAs();
    try {
        m_doc->save();
        m_statusText->setText(tr("Saved %1").arg(m_doc->filePath()));
        return true;
    } catch (const std::exception& e) {
        QMessageBox::critical(this, tr("Save study"), QString::fromUtf8(e.what()));
        return false;
    }
}

bool MainWindow::saveAs()
{
    if (!m_doc->hasStudy())
        return false;
    const QString f = QFileDialog::getSaveFileName(this, tr("Save study as"), m_doc->filePath(),
                                                   tr("Davit studies (*.davit)"));
    if (f.isEmpty())
        return false;
    try {
        m_doc->save(f);
        addRecent(QFileInfo(f).absoluteFilePath());
        return true;
    } catch (const std::exception& e) {
        QMessageBox::critical(this, tr("Save study"), QString::fromUtf8(e.what()));
        return false;
    }
}

void MainWindow::addRecent(const QString& path)
{
    QSettings settings;
    QStringList list = settings.value(QStringLiteral("recentFiles")).toStringList();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent)
        list.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), list);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList list = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& f : list) {
        m_recentMenu
            ->addAction(QFileInfo(f).fileName(), this,
                        [this, f] {
                            try {
                                openStudy(f);
                            } catch (const std::exception& e) {
                                QMessageBox::critical(this, tr("Open study"),
                                                      QString::fromUtf8(e.what()));
                            }
                        })
            ->setToolTip(f);
    }
    m_recentMenu->setEnabled(!list.isEmpty());
}

void MainWindow::importHull()
{
    ImportHullDialog dlg(this);
    if (dlg.exec() != QDialog::Accepted || !dlg.hasMesh())
        return;
    m_doc->addImportedHull(dlg.importedHull()); // file or generator, with its transform
}

void MainWindow::addEditorMenus()
{
    for (QAction* a : menuBar()->actions()) {
        if (a->menu() && a->text() == tr("&Edit")) {
            QMenu* edit = a->menu();
            edit->addSeparator();
            edit->addAction(tr("&Ship properties…"), this, [this] { showVesselEditor(0); });
            edit->addAction(tr("&Boat properties…"), this, [this] { showVesselEditor(1); });
            return;
        }
    }
}

VesselEditor* MainWindow::vesselEditor()
{
    if (!m_vesselEditor) {
        m_vesselWindow = new QWidget(this, Qt::Window);
        m_vesselWindow->setObjectName(QStringLiteral("vesselWindow"));
        m_vesselWindow->setWindowTitle(tr("Vessel properties — Davit"));
        auto* l = new QVBoxLayout(m_vesselWindow);
        m_vesselEditor = new VesselEditor(m_doc, m_vesselWindow);
        l->addWidget(m_vesselEditor);
        // Undo, redo and save from this window too (the study's one undo stack).
        auto* bar = new QToolBar(m_vesselWindow);
        QAction* undo = m_doc->undoStack()->createUndoAction(m_vesselWindow, tr("Undo"));
        undo->setShortcut(QKeySequence::Undo);
        QAction* redo = m_doc->undoStack()->createRedoAction(m_vesselWindow, tr("Redo"));
        redo->setShortcut(QKeySequence::Redo);
        bar->addAction(undo);
        bar->addAction(redo);
        bar->addSeparator();
        bar->addAction(tr("Save study (writes the edited vessels)"), QKeySequence::Save, this,
                       &MainWindow::save);
        bar->addAction(tr("Close"), m_vesselWindow, &QWidget::close);
        l->insertWidget(0, bar);
        m_vesselWindow->resize(1100, 640);
    }
    return m_vesselEditor;
}

void MainWindow::showVesselEditor(int role)
{
    VesselEditor* e = vesselEditor();
    e->setRole(role == 0 ? VesselRole::Ship : VesselRole::Boat);
    m_vesselWindow->show();
    m_vesselWindow->raise();
    m_vesselWindow->activateWindow();
}

void MainWindow::trackTask(BackgroundTask* task, bool showProgress)
{
    ++m_runningTasks;
    if (showProgress) {
        m_progress->setValue(0);
        m_progress->show();
        m_cancel->show();
        m_statusText->setText(task->title());
        connect(task->feedback(), &QtFeedback::progressChanged, m_progress, [this](double f) {
            m_progress->setValue(static_cast<int>(std::lround(f * 1000)));
        });
        connect(task->feedback(), &QtFeedback::stageChanged, m_statusText, &QLabel::setText);
    }
    connect(task, &BackgroundTask::finished, this, [this, showProgress] {
        --m_runningTasks;
        if (showProgress) {
            m_progress->hide();
            m_cancel->hide();
        }
    });
}

void MainWindow::scheduleScene()
{
    m_sceneTimer->start();
}

void MainWindow::rebuildScene()
{
    if (!m_doc->hasStudy()) {
        m_view->setObjects({});
        return;
    }
    if (m_sceneTask)
        m_sceneTask->cancel(); // its result is dropped by the generation check
    const int gen = ++m_sceneGeneration;
    const Study study = m_doc->study();
    const VesselOverrides vessels = m_doc->vesselOverrides(); // unsaved vessel edits too
    std::vector<HullObject> imported;
    for (const ImportedHull& h : m_doc->importedHulls())
        imported.push_back({QStringLiteral("imported: ") + h.name, h.mesh, HullRole::Hull, {}});
    QPointer<MainWindow> self(this);
    BackgroundTask* task = BackgroundTask::start(
        this, tr("Loading hulls"),
        [self, gen, study, vessels, imported](Feedback& fb) -> std::function<void()> {
            SceneData scene = buildScene(study, vessels, fb);
            for (const HullObject& o : imported)
                scene.objects.push_back(o);
            return [self, gen, scene = std::move(scene)]() mutable {
                if (!self || gen != self->m_sceneGeneration)
                    return;
                self->m_sceneTask = nullptr;
                self->m_view->setObjects(std::move(scene.objects));
                self->m_view->setPoints(scene.craneTip, scene.liftingPoint);
                self->m_view->setErrorText(scene.error);
                self->m_view->setWarningText(scene.craneWarnings.join(QLatin1Char('\n')));
                self->m_crane->setWarnings(scene.craneWarnings);
                if (!scene.error.isEmpty())
                    self->appendMessage(static_cast<int>(LogLevel::Error), scene.error);
                const QString shown = self->messagesText();
                for (const QString& w : scene.warnings)
                    if (!shown.contains(w)) // the pipeline may have logged it already
                        self->appendMessage(static_cast<int>(LogLevel::Warning), w);
                self->m_statusText->setText(self->m_view->sceneSummary());
            };
        },
        [self, gen](const QString& error, bool cancelled) {
            if (!self || gen != self->m_sceneGeneration)
                return;
            self->m_sceneTask = nullptr;
            if (!cancelled)
                self->appendMessage(static_cast<int>(LogLevel::Error), error);
        });
    m_sceneTask = task;
    trackTask(task, true);
}

void MainWindow::runStudy()
{
    if (!m_doc->hasStudy()) {
        m_statusText->setText(tr("Open a study first (File > Open Demo)."));
        return;
    }
    if (!m_session->run())
        m_statusText->setText(tr("A run is already in progress."));
}

void MainWindow::runFinished(double seconds)
{
    const std::shared_ptr<const StudyResults> r = results();
    if (!r)
        return;
    appendMessage(static_cast<int>(LogLevel::Info),
                  tr("Study run finished in %1 s").arg(seconds, 0, 'f', 1));
    // The run's warnings (summary.json's), e.g. a read-only cache, unless logged.
    const QString shown = messagesText();
    for (const std::string& w : r->warnings)
        if (!shown.contains(QString::fromStdString(w)))
            appendMessage(static_cast<int>(LogLevel::Warning), QString::fromStdString(w));
    const QString previous = m_parameter->currentData().toString();
    m_parameter->blockSignals(true);
    m_parameter->clear();
    for (const PolarGrid& g : r->grids)
        if (g.configuration == "interaction")
            m_parameter->addItem(QString::fromStdString(g.label),
                                 QString::fromStdString(g.parameter));
    // The combined map: every limit holds (the session's operability).
    m_parameter->addItem(tr("Operability (all limits)"), QStringLiteral("operability_utilisation"));
    const int keep = m_parameter->findData(previous);
    m_parameter->setCurrentIndex(keep >= 0 ? keep : 0);
    m_parameter->blockSignals(false);
    int fromCache = 0, computed = 0;
    for (const HydroProvenance& p : r->provenance) {
        fromCache += p.fromCache;
        computed += p.computed;
    }
    m_resultsStale = false;
    m_whatIfNote = tr("Run finished in %1 s: hydrodynamics %2")
                       .arg(seconds, 0, 'f', 1)
                       .arg(computed == 0    ? tr("all from the cache")
                            : fromCache == 0 ? tr("computed (%1 frequencies)").arg(computed)
                                             : tr("%1 frequencies from the cache, %2 computed")
                                                   .arg(fromCache)
                                                   .arg(computed));
    m_statusText->setText(m_whatIfNote);
    showResults();
    refreshTree();
    m_tabs->setCurrentIndex(1);
}

void MainWindow::cancelWork()
{
    m_session->cancel();
    if (m_sceneTask)
        m_sceneTask->cancel();
}

int MainWindow::currentParameter() const
{
    // Index of ops/lar_parameters.h; -1 for none or the operability map.
    const std::string name = m_parameter->currentData().toString().toStdString();
    for (const LarParameterInfo& info : larParameters())
        if (name == info.name)
            return index(info.id);
    return -1;
}

std::shared_ptr<const StudyResults> MainWindow::results() const
{
    return m_session->results();
}

void MainWindow::showResults()
{
    if (!results() || m_parameter->currentIndex() < 0)
        return;
    const StudySession& session = m_session->session();
    const Statistic st = m_statistic->currentIndex() == 0 ? Statistic::Significant : Statistic::Rms;
    const std::string name = m_parameter->currentData().toString().toStdString();
    try {
        if (name == "operability_utilisation") {
            // Combined map: largest value/limit over every limit, contour at 1 = operable
            // boundary.
            const OperabilityView a = session.operability(Configuration::Alone, st);
            const OperabilityView i = session.operability(Configuration::Interaction, st);
            auto pct = [](const OperabilityView& m) {
                return tr("operable %1 % of cells").arg(100.0 * m.map.operableFraction, 0, 'f', 0);
            };
            m_polar->setGrids(a.utilisation, i.utilisation,
                              differenceGrid(i.utilisation, a.utilisation),
                              {pct(a), pct(i), QString()});
        } else {
            // The limit in the shown statistic (a significant limit is twice the RMS one).
            m_polar->setGrids(session.grid(name, "alone", st),
                              session.grid(name, "interaction", st),
                              session.grid(name, "difference", st));
        }
    } catch (const std::exception& e) {
        appendMessage(static_cast<int>(LogLevel::Error), QString::fromUtf8(e.what()));
    }
    m_polar->setInfoText(resultsInfoText());
}

void MainWindow::showCell(int speed, int heading)
{
    const std::shared_ptr<const StudyResults> r = results();
    if (!r || speed < 0 || heading < 0)
        return;
    int parameter = currentParameter();
    QString prefix;
    if (parameter < 0 && m_parameter->currentData().toString() == "operability_utilisation") {
        // The operability map's cell: the curves of the parameter that governs it.
        const OperabilityMap m =
            m_session->session().operability(Configuration::Interaction, Statistic::Rms).map;
        if (speed < m.governing.rows() && heading < m.governing.cols())
            parameter = m.governing(speed, heading);
        prefix = tr("governing ");
    }
    const CellCurves c = cellCurves(*r, parameter, speed, heading);
    if (c.omega.empty())
        return;
    if (!prefix.isEmpty())
        m_statusText->setText(tr("Governing limit at this cell: %1").arg(c.title));
    m_raoChart->setCurves(
        tr("RAO: %1").arg(c.title), tr("ω [rad/s]"), tr("|H| [%1 per m]").arg(c.unit),
        {{tr("alone"), c.omega, c.raoAlone}, {tr("interaction"), c.omega, c.raoInteraction}});
    m_spectrumChart->setCurves(tr("Response spectrum: %1").arg(c.title), tr("ω [rad/s]"),
                               tr("S [(%1)²·s]").arg(c.unit),
                               {{tr("alone"), c.omega, c.spectrumAlone},
                                {tr("interaction"), c.omega, c.spectrumInteraction}});
}

std::pair<PolarGrid, PolarPaintOptions> MainWindow::exportSource(int config) const
{
    // 0 interaction, 1 alone, 2 difference: the plots as shown; 3 free_floating: the grid of the
    // shown parameter and statistic with the colour policy of every export (polar_policy.h).
    if (config >= 0 && config <= 2) {
        const PolarView* v = m_polar->view(config == 0 ? 1 : config == 1 ? 0 : 2);
        PolarPaintOptions o = v->options();
        o.highlightSpeed = o.highlightHeading = -1;
        return {v->grid(), o};
    }
    const std::string name = m_parameter->currentData().toString().toStdString();
    if (!results() || name == "operability_utilisation" || config != 3)
        return {};
    const std::vector<PolarGrid> grids = m_session->session().grids(
        m_statistic->currentIndex() == 0 ? Statistic::Significant : Statistic::Rms);
    for (const PolarGrid& g : grids)
        if (g.parameter == name && g.configuration == "free_floating")
            return {g, colourPolicy(g, colourPartners(g, grids))};
    return {};
}

void MainWindow::exportPlot()
{
    const int i = m_exportConfig->currentIndex();
    const auto [grid, options] = exportSource(i);
    if (grid.values.size() == 0) {
        m_statusText->setText(tr("Nothing to export: run the study first."));
        return;
    }
    const QString f = QFileDialog::getSaveFileName(
        this, tr("Export plot"),
        QString::fromStdString(grid.parameter + "_" + grid.configuration + ".png"),
        tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
    if (f.isEmpty())
        return;
    QString err;
    if (!exportPlotTo(f, i, &err))
        QMessageBox::critical(this, tr("Export plot"), err);
}

void MainWindow::exportGrid()
{
    const int i = m_exportConfig->currentIndex();
    const auto [grid, options] = exportSource(i);
    if (grid.values.size() == 0) {
        m_statusText->setText(tr("Nothing to export: run the study first."));
        return;
    }
    const QString f = QFileDialog::getSaveFileName(
        this, tr("Export grid"),
        QString::fromStdString(grid.parameter + "_" + grid.configuration + ".csv"),
        tr("CSV (*.csv)"));
    if (f.isEmpty())
        return;
    QString err;
    if (!exportGridTo(f, i, &err))
        QMessageBox::critical(this, tr("Export grid"), err);
}

bool MainWindow::exportPlotTo(const QString& path, int config, QString* error)
{
    const auto [grid, options] = exportSource(config);
    QString err;
    const bool ok = grid.values.size() > 0 && exportPolar(grid, path, &err, options);
    if (grid.values.size() == 0)
        err = tr("Nothing to export: run the study first.");
    if (error)
        *error = err;
    m_statusText->setText(ok ? tr("Wrote %1").arg(path) : err);
    return ok;
}

bool MainWindow::exportGridTo(const QString& path, int config, QString* error)
{
    const auto [grid, options] = exportSource(config);
    QString err;
    const bool ok = grid.values.size() > 0 && exportPolarCsv(grid, path, &err);
    if (grid.values.size() == 0)
        err = tr("Nothing to export: run the study first.");
    if (error)
        *error = err;
    m_statusText->setText(ok ? tr("Wrote %1").arg(path) : err);
    return ok;
}

bool MainWindow::waitIdle(int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        QApplication::processEvents(QEventLoop::AllEvents, 50);
        if (m_runningTasks == 0 && !m_sceneTimer->isActive() && !m_session->isBusy())
            return true;
        QThread::msleep(5);
    }
    return false;
}

void MainWindow::addResultsMenus()
{
    m_statistic->setObjectName(QStringLiteral("statisticCombo"));
    m_exportConfig->setObjectName(QStringLiteral("exportConfigCombo"));

    auto* dock = new QDockWidget(tr("Operator limits and frequencies"), this);
    dock->setObjectName(QStringLiteral("limitsDock"));
    auto* scroll = new QScrollArea(dock);
    scroll->setWidgetResizable(true);
    auto* panel = new QWidget(scroll);
    auto* pl = new QVBoxLayout(panel);
    m_limitsEditor = new LimitsEditor(m_doc, panel);
    m_frequencyEditor = new FrequencyGridEditor(m_doc, panel);
    pl->addWidget(m_limitsEditor);
    pl->addWidget(m_frequencyEditor);
    pl->addStretch(1);
    scroll->setWidget(panel);
    dock->setWidget(scroll);
    connect(m_frequencyEditor, &FrequencyGridEditor::editRejected, this, [this](const QString& m) {
        appendMessage(static_cast<int>(LogLevel::Error), m);
        m_statusText->setText(m);
    });
    // A tab beside the study tree: the rows need the width, the plots keep the centre.
    auto* studyDock = findChild<QDockWidget*>(QStringLiteral("studyDock"));
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    if (studyDock) {
        tabifyDockWidget(studyDock, dock);
        studyDock->raise();
    }
    connect(m_limitsEditor, &LimitsEditor::editRejected, this, [this](const QString& m) {
        appendMessage(static_cast<int>(LogLevel::Error), m);
        m_statusText->setText(m);
    });

    auto* tools = new QMenu(tr("&Tools"), this);
    tools->setObjectName(QStringLiteral("toolsMenu"));
    QAction* cache = tools->addAction(tr("&Cache…"), this, [this] { openCacheView(); });
    cache->setObjectName(QStringLiteral("cacheAction"));
    tools->addAction(dock->toggleViewAction());
    QAction* before = nullptr;
    for (QAction* a : menuBar()->actions())
        if (a->menu() && a->text() == tr("&Help"))
            before = a;
    menuBar()->insertMenu(before, tools);
    connectSession();
}

void MainWindow::connectSession()
{
    connect(m_session, &SessionAdapter::taskStarted, this,
            [this](BackgroundTask* task) { trackTask(task, true); });
    connect(m_session, &SessionAdapter::runFinished, this, &MainWindow::runFinished);
    connect(m_session, &SessionAdapter::resultsUpdated, this, [this](Invalidation work, double ms) {
        m_whatIfNote =
            work == Invalidation::Limits
                ? tr("Limits changed: grids and operability recomputed in %1 ms from the kept "
                     "statistics (no panel solve, no motions; hydrodynamics from the last run).")
                      .arg(ms, 0, 'f', 1)
                : tr("Sea state changed: motions and statistics recomputed in %1 ms from the "
                     "kept panel solutions (no panel solve).")
                      .arg(ms, 0, 'f', 0);
        m_statusText->setText(m_whatIfNote);
        showResults(); // the shown plots (and the operability map) with the new results
    });
    connect(m_session, &SessionAdapter::pendingChanged, this, [this](Invalidation pending) {
        m_resultsStale = pending >= Invalidation::Motions; // needs a run (Study > Run)
        m_polar->setInfoText(resultsInfoText());
    });
    connect(m_session, &SessionAdapter::failed, this, [this](const QString& error, bool cancelled) {
        appendMessage(static_cast<int>(cancelled ? LogLevel::Warning : LogLevel::Error), error);
        m_statusText->setText(cancelled ? tr("Cancelled") : error);
    });
}

QString MainWindow::resultsInfoText() const
{
    const std::shared_ptr<const StudyResults> r = results();
    if (!r)
        return {};
    QStringList parts;
    for (const HydroProvenance& p : r->provenance) {
        const QString where =
            p.computed == 0 ? tr("from the cache (%1 ω)").arg(p.fromCache)
            : p.fromCache == 0
                ? tr("computed (%1 ω, %2 s)").arg(p.computed).arg(p.seconds, 0, 'f', 1)
                : tr("%1 ω from the cache, %2 computed").arg(p.fromCache).arg(p.computed);
        parts << QStringLiteral("%1 %2").arg(QString::fromStdString(p.configuration), where);
    }
    QString text = tr("Hydrodynamics: %1.").arg(parts.join(QStringLiteral("; ")));
    if (!m_whatIfNote.isEmpty())
        text += QStringLiteral(" ") + m_whatIfNote;
    if (m_resultsStale)
        text += QStringLiteral(" ") +
                tr("The study changed since this run (not only the sea state or limits): the "
                   "plots show the previous run. Study > Run updates them; panel solutions "
                   "still valid come from the cache.");
    return text;
}

CacheView* MainWindow::openCacheView()
{
    auto* v = new CacheView(cachePath().toStdString(), this);
    v->setAttribute(Qt::WA_DeleteOnClose);
    if (m_session->isRunning() || m_session->isBusy())
        v->setMaintenanceEnabled(false, tr("A study run is using the cache: wait until it ends"));
    v->show();
    return v;
}

QString MainWindow::cachePath() const
{
    try {
        return QString::fromStdString(defaultCachePath().string());
    } catch (const std::exception&) {
        return {};
    }
}

QString MainWindow::statusText() const
{
    return m_statusText->text();
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Davit"), versionsText());
}

} // namespace davit::ui
