#include "import_hull_dialog.h"

#include "background_task.h"
#include "hull_view.h"
#include "mesh/generators.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_ops.h"

#include "base/error.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QRadioButton>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace davit::ui {

namespace {

struct ParameterDef {
    const char* name;
    const char* label;
    double value, lo, hi;
    int decimals;
    const char* unit; ///< "" for dimensionless
};

struct GeneratorDef {
    const char* kind;
    const char* label;
    std::vector<ParameterDef> parameters;
};

/// Grading toward a gap (GapGrading, mesh/generators.h) with the panel size `size` (0 = none),
/// appended to the parameters of the generators that take it.
std::vector<ParameterDef> withGrading(std::vector<ParameterDef> p, double size)
{
    const GapGrading g = demoFrigateGrading();
    p.push_back({"grade", "Gap panel size (0 = uniform)", size, 0.0, 1e3, 3, "m"});
    p.push_back({"grade_x", "Gap band centre x", 0.0, -1e4, 1e4, 3, "m"});
    p.push_back({"grade_half_length", "Gap band half length", g.halfLength, 0.0, 1e4, 3, "m"});
    p.push_back({"grade_depth", "Gap band depth", g.depth, 0.0, 1e4, 3, "m"});
    p.push_back({"grade_growth", "Gap grading growth", g.growth, 1.01, 2.0, 3, ""});
    return p;
}

/// Defaults as in `davit-cli mesh generate` (app/cli/cmd_mesh.cpp) where it has them.
const std::vector<GeneratorDef>& generatorDefs()
{
    static const std::vector<GeneratorDef> defs = {
        {"box", "Box (L × B × T)",
         withGrading({{"length", "Length L", 10.0, 0.01, 1e4, 3, "m"},
                      {"beam", "Beam B", 5.0, 0.01, 1e4, 3, "m"},
                      {"draft", "Draft T", 2.0, 0.01, 1e4, 3, "m"},
                      {"freeboard", "Freeboard", 2.0, 0.0, 1e4, 3, "m"},
                      {"panels", "Wet panels", 600, 8, 50000, 0, ""}},
                     0.0)},
        {"cylinder",
         "Vertical cylinder",
         {{"radius", "Radius R", 5.0, 0.01, 1e4, 3, "m"},
          {"draft", "Draft T", 10.0, 0.01, 1e4, 3, "m"},
          {"freeboard", "Freeboard", 5.0, 0.0, 1e4, 3, "m"},
          {"panels", "Wet panels", 600, 8, 50000, 0, ""}}},
        {"hemisphere",
         "Hemisphere (floating half sphere)",
         {{"radius", "Radius R", 5.0, 0.01, 1e4, 3, "m"},
          {"panels", "Wet panels", 1000, 8, 50000, 0, ""}}},
        {"wigley", "Wigley hull",
         withGrading({{"length", "Length L", 100.0, 0.1, 1e4, 3, "m"},
                      {"beam", "Beam B", 10.0, 0.01, 1e4, 3, "m"},
                      {"draft", "Draft T", 6.25, 0.01, 1e4, 3, "m"},
                      {"c1", "c1", 0.2, -10, 10, 3, ""},
                      {"c2", "c2", 0.0, -10, 10, 3, ""},
                      {"c3", "c3", 1.0, -10, 10, 3, ""},
                      {"freeboard", "Freeboard", 3.0, 0.0, 1e4, 3, "m"},
                      {"panels", "Wet panels", 1000, 8, 50000, 0, ""}},
                     0.0)},
        {"s175",
         "S175 container ship",
         {{"draft", "Draft (from baseline)", 9.5, 0.1, 30, 3, "m"},
          {"panels", "Wet panels", 1500, 50, 50000, 0, ""}}},
        {"frigate", "Demo frigate",
         withGrading({{"panels", "Wet panels", 1400, 50, 50000, 0, ""}},
                     demoFrigateGrading().panelSize)},
        {"rhib", "Demo RHIB", withGrading({{"panels", "Wet panels", 400, 50, 50000, 0, ""}}, 0.0)},
    };
    return defs;
}

const GeneratorDef* findDef(const QString& kind)
{
    for (const GeneratorDef& d : generatorDefs())
        if (kind == QLatin1String(d.kind))
            return &d;
    return nullptr;
}

const GeneratorDef& requireDef(const QString& kind)
{
    const GeneratorDef* d = findDef(kind);
    if (!d)
        throw InputError("unknown hull generator", kind.toStdString(),
                         hullGeneratorKinds().join(QStringLiteral(", ")).toStdString());
    return *d;
}

/// The parameters of `kind` with defaults filled in.
QMap<QString, double> completed(const QString& kind, const QMap<QString, double>& given)
{
    const GeneratorDef& d = requireDef(kind);
    QMap<QString, double> p;
    for (const ParameterDef& q : d.parameters) {
        const QString name = QLatin1String(q.name);
        p[name] = given.value(name, q.value);
    }
    for (auto it = given.begin(); it != given.end(); ++it)
        if (!p.contains(it.key()))
            throw InputError(
                "the generator has no such parameter",
                QStringLiteral("%1.%2").arg(kind, it.key()).toStdString(),
                hullGeneratorParameters(kind).join(QStringLiteral(", ")).toStdString());
    return p;
}

} // namespace

QStringList hullGeneratorKinds()
{
    QStringList k;
    for (const GeneratorDef& d : generatorDefs())
        k << QLatin1String(d.kind);
    return k;
}

QStringList hullGeneratorParameters(const QString& kind)
{
    QStringList k;
    for (const ParameterDef& q : requireDef(kind).parameters)
        k << QLatin1String(q.name);
    return k;
}

PanelMesh generateHull(const QString& kind, const QMap<QString, double>& parameters)
{
    const QMap<QString, double> p = completed(kind, parameters);
    const int n = static_cast<int>(std::lround(p.value(QStringLiteral("panels"))));
    auto v = [&](const char* name) { return p.value(QLatin1String(name)); };
    GapGrading g; // zero where the generator has no grading parameters
    if (p.contains(QStringLiteral("grade"))) {
        g.panelSize = v("grade");
        g.centreX = v("grade_x");
        g.halfLength = v("grade_half_length");
        g.depth = v("grade_depth");
        g.growth = v("grade_growth");
    }
    if (kind == QLatin1String("box"))
        return makeBox(v("length"), v("beam"), v("draft"), v("freeboard"), n, g);
    if (kind == QLatin1String("cylinder"))
        return makeCylinder(v("radius"), v("draft"), v("freeboard"), n);
    if (kind == QLatin1String("hemisphere"))
        return makeHemisphere(v("radius"), n);
    if (kind == QLatin1String("wigley")) {
        WigleyParameters w;
        w.length = v("length");
        w.beam = v("beam");
        w.draft = v("draft");
        w.c1 = v("c1");
        w.c2 = v("c2");
        w.c3 = v("c3");
        w.freeboard = v("freeboard");
        return makeWigley(w, n, g);
    }
    if (kind == QLatin1String("s175"))
        return makeS175(v("draft"), n);
    DemoHullParameters dp;
    dp.grading = g;
    if (kind == QLatin1String("frigate"))
        return makeFrigate(n, dp);
    return makeRhib(n, dp); // requireDef() above admits nothing else
}

QString hullGeneratorDescription(const QString& kind, const QMap<QString, double>& parameters)
{
    const QMap<QString, double> p = completed(kind, parameters);
    QStringList parts;
    const double grade = p.value(QStringLiteral("grade"), 0.0);
    for (const ParameterDef& q : requireDef(kind).parameters) {
        const double x = p.value(QLatin1String(q.name));
        if (QLatin1String(q.name).startsWith(QLatin1String("grade_")) && grade == 0)
            continue; // the band of an ungraded hull says nothing
        if (QLatin1String(q.name) == QLatin1String("grade") && grade == 0)
            parts << QStringLiteral("ungraded");
        else if (QLatin1String(q.name) == QLatin1String("panels"))
            parts << QStringLiteral("%1 wet panels").arg(std::lround(x));
        else
            parts << QStringLiteral("%1 %2%3").arg(
                QLatin1String(q.name), QString::number(x, 'g', 10),
                *q.unit ? QStringLiteral(" ") + QLatin1String(q.unit) : QString());
    }
    return kind + QStringLiteral(": ") + parts.join(QStringLiteral(", "));
}

ImportHullDialog::ImportHullDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Import hull"));
    auto* top = new QVBoxLayout(this);

    // Source: a file or a generator.
    auto* sourceRow = new QHBoxLayout;
    m_fromFile = new QRadioButton(tr("Hull file"), this);
    m_fromFile->setObjectName(QStringLiteral("importFromFile"));
    m_fromGenerator = new QRadioButton(tr("Generator"), this);
    m_fromGenerator->setObjectName(QStringLiteral("importFromGenerator"));
    m_fromFile->setChecked(true);
    sourceRow->addWidget(new QLabel(tr("Source:"), this));
    sourceRow->addWidget(m_fromFile);
    sourceRow->addWidget(m_fromGenerator);
    sourceRow->addStretch(1);
    top->addLayout(sourceRow);
    connect(m_fromFile, &QRadioButton::toggled, this, &ImportHullDialog::updateSource);

    m_fileRow = new QWidget(this);
    auto* fileRow = new QHBoxLayout(m_fileRow);
    fileRow->setContentsMargins(0, 0, 0, 0);
    m_file = new QLineEdit(m_fileRow);
    m_file->setObjectName(QStringLiteral("importFile"));
    auto* browseButton = new QPushButton(tr("Browse…"), m_fileRow);
    fileRow->addWidget(new QLabel(tr("File (.gdf, .dat, .stl):"), m_fileRow));
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browseButton);
    top->addWidget(m_fileRow);
    connect(browseButton, &QPushButton::clicked, this, &ImportHullDialog::browse);
    connect(m_file, &QLineEdit::editingFinished, this, [this] {
        if (m_file->text() != filePath() || !hasMesh())
            load(m_file->text());
    });

    auto* body = new QHBoxLayout;
    auto* left = new QVBoxLayout;

    // Generator and its parameters (one form per generator).
    auto* genBox = new QGroupBox(tr("Generator"), this);
    m_generatorBox = genBox;
    auto* gl = new QVBoxLayout(genBox);
    m_kind = new QComboBox(genBox);
    m_kind->setObjectName(QStringLiteral("generatorKind"));
    m_parameterPages = new QStackedWidget(genBox);
    for (const GeneratorDef& d : generatorDefs()) {
        m_kind->addItem(tr(d.label), QLatin1String(d.kind));
        auto* page = new QWidget(m_parameterPages);
        auto* form = new QFormLayout(page);
        form->setContentsMargins(0, 0, 0, 0);
        for (const ParameterDef& q : d.parameters) {
            auto* s = new QDoubleSpinBox(page);
            s->setObjectName(
                QStringLiteral("gen_%1_%2").arg(QLatin1String(d.kind), QLatin1String(q.name)));
            s->setRange(q.lo, q.hi);
            s->setDecimals(q.decimals);
            s->setValue(q.value);
            s->setKeyboardTracking(false);
            if (*q.unit)
                s->setSuffix(QStringLiteral(" ") + QLatin1String(q.unit));
            form->addRow(tr(q.label), s);
            m_parameters[QLatin1String(d.kind)][QLatin1String(q.name)] = s;
            connect(s, &QDoubleSpinBox::valueChanged, this, [this] {
                if (m_fromGenerator->isChecked())
                    m_generateTimer->start();
            });
        }
        m_parameterPages->addWidget(page);
    }
    gl->addWidget(m_kind);
    gl->addWidget(m_parameterPages);
    left->addWidget(genBox);
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_parameterPages->setCurrentIndex(i);
        if (m_fromGenerator->isChecked())
            m_generateTimer->start();
    });
    m_generateTimer = new QTimer(this);
    m_generateTimer->setSingleShot(true);
    m_generateTimer->setInterval(250); // one generation after a burst of parameter edits
    connect(m_generateTimer, &QTimer::timeout, this, &ImportHullDialog::startGenerate);

    // Name and transform.
    auto* form = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("importName"));
    form->addRow(tr("Name"), m_name);
    m_scale = new QDoubleSpinBox(this);
    m_scale->setDecimals(6);
    m_scale->setRange(1e-6, 1e6);
    m_scale->setValue(1.0);
    m_scale->setToolTip(tr("Multiplies the file's coordinates (0.001 for a file in mm)"));
    form->addRow(tr("Scale"), m_scale);
    const char* axes[3] = {"x", "y", "z"};
    const char* rot[3] = {"Roll (about x)", "Pitch (about y)", "Yaw (about z)"};
    for (int i = 0; i < 3; ++i) {
        m_offset[i] = new QDoubleSpinBox(this);
        m_offset[i]->setRange(-1e4, 1e4);
        m_offset[i]->setDecimals(3);
        m_offset[i]->setSuffix(QStringLiteral(" m"));
        form->addRow(tr("Offset %1").arg(QLatin1String(axes[i])), m_offset[i]);
    }
    for (int i = 0; i < 3; ++i) {
        m_rotation[i] = new QDoubleSpinBox(this);
        m_rotation[i]->setRange(-180, 180);
        m_rotation[i]->setDecimals(2);
        m_rotation[i]->setSuffix(QStringLiteral("°"));
        form->addRow(tr(rot[i]), m_rotation[i]);
    }
    left->addLayout(form);
    left->addStretch(1);
    body->addLayout(left);
    auto* right = new QVBoxLayout;
    m_preview = new HullView(this);
    m_preview->setMinimumSize(420, 320);
    right->addWidget(m_preview, 1);
    m_info = new QLabel(this);
    m_info->setObjectName(QStringLiteral("importInfo"));
    m_info->setWordWrap(true);
    m_info->setMinimumHeight(2 * m_info->fontMetrics().lineSpacing() + 4);
    right->addWidget(m_info);
    body->addLayout(right, 1);
    top->addLayout(body, 1);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("importError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00000; font-weight: bold;"));
    m_error->hide();
    top->addWidget(m_error);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(false);
    top->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    for (QDoubleSpinBox* s : {m_scale, m_offset[0], m_offset[1], m_offset[2], m_rotation[0],
                              m_rotation[1], m_rotation[2]})
        connect(s, &QDoubleSpinBox::valueChanged, this, &ImportHullDialog::updatePreview);
    updateSource();
    resize(980, 700);
}

QString ImportHullDialog::filePath() const
{
    return isGenerated() ? QString() : m_file->text();
}
QString ImportHullDialog::errorText() const
{
    return m_error->isHidden() ? QString() : m_error->text();
}
bool ImportHullDialog::isGenerated() const
{
    return m_fromGenerator->isChecked();
}
QString ImportHullDialog::generatorText() const
{
    return isGenerated() ? m_rawDescription : QString();
}
QString ImportHullDialog::hullName() const
{
    return m_name->text().trimmed();
}

void ImportHullDialog::updateSource()
{
    const bool file = m_fromFile->isChecked();
    m_fileRow->setEnabled(file);
    m_generatorBox->setEnabled(!file);
    // The hull shown belongs to the other source: drop it.
    ++m_generation;
    m_loading = false;
    m_raw = PanelMesh();
    m_rawDescription.clear();
    m_error->hide();
    m_info->clear();
    m_preview->setObjects({});
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(false);
    if (!file)
        m_generateTimer->start();
}

void ImportHullDialog::browse()
{
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Import hull"), QString(),
        tr("Hull meshes (*.gdf *.GDF *.dat *.stl *.STL);;All files (*)"));
    if (!f.isEmpty()) {
        m_file->setText(f);
        load(f);
    }
}

void ImportHullDialog::finishMesh(int gen, PanelMesh m, const QString& description)
{
    if (gen != m_generation)
        return;
    m_raw = std::move(m);
    m_rawDescription = description;
    m_loading = false;
    m_error->hide();
    updatePreview();
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(true);
    emit loadFinished(true);
}

void ImportHullDialog::failMesh(int gen, const QString& error)
{
    if (gen != m_generation)
        return;
    m_raw = PanelMesh();
    m_rawDescription.clear();
    m_loading = false;
    m_error->setText(error);
    m_error->show();
    m_info->setText(isGenerated() ? tr("No hull generated.") : tr("No hull read."));
    m_preview->setObjects({});
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(false);
    emit loadFinished(false);
}

void ImportHullDialog::load(const QString& path)
{
    if (!m_fromFile->isChecked())
        m_fromFile->setChecked(true); // updateSource() clears the generated hull
    m_generateTimer->stop();
    m_file->setText(path);
    m_name->setText(QFileInfo(path).completeBaseName());
    m_loading = true;
    m_error->hide();
    m_info->setText(tr("Reading %1…").arg(QFileInfo(path).fileName()));
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(false);
    const int gen = ++m_generation;
    QPointer<ImportHullDialog> self(this);
    BackgroundTask::start(
        this, tr("Reading hull"),
        [self, gen, path](Feedback&) -> std::function<void()> {
            MeshLoadOptions o; // raw file coordinates; the dialog's transform is applied live
            MeshFileInfo info;
            PanelMesh m = readMesh(path.toStdString(), o, &info);
            m.name = QFileInfo(path).completeBaseName().toStdString();
            return [self, gen, m = std::move(m)]() mutable {
                if (self)
                    self->finishMesh(gen, std::move(m), {});
            };
        },
        [self, gen](const QString& error, bool) {
            if (self)
                self->failMesh(gen, error);
        });
}

QMap<QString, double> ImportHullDialog::generatorValues() const
{
    QMap<QString, double> p;
    const QString kind = m_kind->currentData().toString();
    const auto boxes = m_parameters.value(kind);
    for (auto it = boxes.begin(); it != boxes.end(); ++it)
        p[it.key()] = it.value()->value();
    return p;
}

void ImportHullDialog::generate(const QString& kind, const QMap<QString, double>& parameters)
{
    const int index = m_kind->findData(kind);
    if (index < 0) {
        failMesh(m_generation, tr("unknown hull generator '%1' (%2)")
                                   .arg(kind, hullGeneratorKinds().join(QStringLiteral(", "))));
        return;
    }
    const bool wasFile = !m_fromGenerator->isChecked();
    m_kind->blockSignals(true);
    m_kind->setCurrentIndex(index);
    m_parameterPages->setCurrentIndex(index);
    m_kind->blockSignals(false);
    const auto boxes = m_parameters.value(kind);
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
        if (!boxes.contains(it.key())) {
            failMesh(
                m_generation,
                tr("the generator '%1' has no parameter '%2' (%3)")
                    .arg(kind, it.key(), hullGeneratorParameters(kind).join(QStringLiteral(", "))));
            return;
        }
        QDoubleSpinBox* b = boxes.value(it.key());
        b->blockSignals(true);
        b->setValue(it.value());
        b->blockSignals(false);
    }
    if (wasFile)
        m_fromGenerator->setChecked(true); // updateSource() starts the timer
    startGenerate();
}

void ImportHullDialog::startGenerate()
{
    m_generateTimer->stop();
    if (!m_fromGenerator->isChecked())
        return;
    const QString kind = m_kind->currentData().toString();
    const QMap<QString, double> p = generatorValues();
    if (m_name->text().isEmpty() || hullGeneratorKinds().contains(m_name->text()) ||
        QFileInfo(m_file->text()).completeBaseName() == m_name->text())
        m_name->setText(kind); // a name the user typed is kept
    m_loading = true;
    m_error->hide();
    m_info->setText(tr("Generating %1…").arg(kind));
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(false);
    const int gen = ++m_generation;
    QPointer<ImportHullDialog> self(this);
    BackgroundTask::start(
        this, tr("Generating hull"),
        [self, gen, kind, p](Feedback&) -> std::function<void()> {
            PanelMesh m = generateHull(kind, p);
            m.name = kind.toStdString();
            const QString description = hullGeneratorDescription(kind, p);
            return [self, gen, m = std::move(m), description]() mutable {
                if (self)
                    self->finishMesh(gen, std::move(m), description);
            };
        },
        [self, gen](const QString& error, bool) {
            if (self)
                self->failMesh(gen, error);
        });
}

void ImportHullDialog::setTransform(double scale, const Eigen::Vector3d& offset,
                                    const Eigen::Vector3d& rpyDeg)
{
    m_scale->setValue(scale);
    for (int i = 0; i < 3; ++i) {
        m_offset[i]->setValue(offset[i]);
        m_rotation[i]->setValue(rpyDeg[i]);
    }
    updatePreview();
}

double ImportHullDialog::scale() const
{
    return m_scale->value();
}
Eigen::Vector3d ImportHullDialog::offset() const
{
    return {m_offset[0]->value(), m_offset[1]->value(), m_offset[2]->value()};
}
Eigen::Vector3d ImportHullDialog::rotationDeg() const
{
    return {m_rotation[0]->value(), m_rotation[1]->value(), m_rotation[2]->value()};
}

PanelMesh ImportHullDialog::mesh() const
{
    return transformedMesh(m_raw, scale(), offset(), rotationDeg());
}

ImportedHull ImportHullDialog::importedHull() const
{
    ImportedHull h;
    h.name = hullName();
    if (h.name.isEmpty())
        h.name = isGenerated() ? m_kind->currentData().toString()
                               : QFileInfo(m_file->text()).completeBaseName();
    h.sourceFile = isGenerated() ? QString() : QFileInfo(m_file->text()).absoluteFilePath();
    h.raw = m_raw;
    h.raw.name = h.name.toStdString();
    h.scale = scale();
    h.offset = offset();
    h.rotationDeg = rotationDeg();
    h.generator = generatorText();
    h.mesh = transformedMesh(h.raw, h.scale, h.offset, h.rotationDeg);
    return h;
}

void ImportHullDialog::updatePreview()
{
    if (m_raw.nPanels() == 0)
        return;
    const PanelMesh m = mesh();
    const auto [lo, hi] = m.bounds();
    const QString extent = tr("%1 panels, %2 vertices; x %3 … %4 m, y %5 … %6 m, z %7 … %8 m")
                               .arg(m.nPanels())
                               .arg(m.nVertices())
                               .arg(lo.x(), 0, 'f', 2)
                               .arg(hi.x(), 0, 'f', 2)
                               .arg(lo.y(), 0, 'f', 2)
                               .arg(hi.y(), 0, 'f', 2)
                               .arg(lo.z(), 0, 'f', 2)
                               .arg(hi.z(), 0, 'f', 2);
    m_info->setText(m_rawDescription.isEmpty() ? extent
                                               : m_rawDescription + QLatin1Char('\n') + extent);
    // Preview: panels below z = 0 shown wet, above dry (by centroid), as they would float.
    PanelMesh shown = m;
    std::vector<Panel> panels = shown.panels();
    for (std::size_t i = 0; i < panels.size(); ++i)
        panels[i].kind = shown.geometry(static_cast<int>(i)).centroid.z() < 0 ? PanelKind::WetHull
                                                                              : PanelKind::DryHull;
    shown.assign(shown.vertices(), panels);
    HullObject o;
    o.name = QString::fromStdString(m.name);
    o.mesh = std::move(shown);
    m_preview->setObjects({o});
}

} // namespace davit::ui
