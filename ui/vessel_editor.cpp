#include "vessel_editor.h"

#include <optional>

#include "background_task.h"

#include "base/error.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "motion/coefficients.h"
#include "motion/vessel_hydro.h"
#include "motion/vessel_model.h"

#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace davit::ui {

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 10);
}

/// A number typed by the user: C locale first ("3.5", "7.2e3"), then the system locale.
bool parseNumber(const QString& text, double* out)
{
    bool ok = false;
    const QString t = text.trimmed();
    double v = QLocale::c().toDouble(t, &ok);
    if (!ok)
        v = QLocale().toDouble(t, &ok);
    if (ok)
        *out = v;
    return ok;
}

const char* kindName(int k)
{
    static const char* names[] = {"bilge keel pair", "skeg", "rudder", "fin", "propeller"};
    return names[k];
}

enum Column { ColKind, ColSize1, ColSize2, ColX, ColY, ColZ, ColDihedral, ColCount };

} // namespace

VesselEditor::VesselEditor(StudyDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("vesselEditor"));
    auto* top = new QVBoxLayout(this);
    auto* head = new QHBoxLayout;
    m_roleCombo = new QComboBox(this);
    m_roleCombo->setObjectName(QStringLiteral("vesselRole"));
    m_roleCombo->addItems({tr("Ship (crane)"), tr("Boat (lifted)")});
    m_fileLabel = new QLabel(this);
    m_fileLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    head->addWidget(new QLabel(tr("Vessel:"), this));
    head->addWidget(m_roleCombo);
    head->addWidget(m_fileLabel, 1);
    top->addLayout(head);
    connect(m_roleCombo, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (!m_refreshing)
            setRole(i == 0 ? VesselRole::Ship : VesselRole::Boat);
    });

    auto* grid = new QGridLayout;
    top->addLayout(grid, 1);

    // The scalar properties: two columns of group boxes in a scroll area (left), the tables
    // (right).
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("vesselForms"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* formsWidget = new QWidget(scroll);
    auto* forms = new QHBoxLayout(formsWidget);
    forms->setContentsMargins(0, 0, 0, 0);
    auto* col0 = new QVBoxLayout;
    auto* col1 = new QVBoxLayout;
    forms->addLayout(col0);
    forms->addLayout(col1);
    scroll->setWidget(formsWidget);
    grid->addWidget(scroll, 0, 0, 2, 1);

    // Loading condition.
    auto* loadBox = new QGroupBox(tr("Loading condition"), formsWidget);
    auto* lf = new QFormLayout(loadBox);
    addNumberField(
        lf, tr("Draft (keel to waterline)"), QStringLiteral("vesselDraft"), QStringLiteral("draft"),
        [](const Vessel& v) { return v.draft; }, [](Vessel& v, double x) { v.draft = x; },
        QStringLiteral("m"))
        ->setToolTip(tr("draft: the waterline lies this far above the hull file's lowest point"));
    addNumberField(
        lf, tr("Trim (bow down +)"), QStringLiteral("vesselTrimDeg"), QStringLiteral("trim_deg"),
        [](const Vessel& v) { return radToDeg(v.trim); },
        [](Vessel& v, double x) { v.trim = degToRad(x); }, QStringLiteral("°"))
        ->setToolTip(tr("trim_deg, degrees: positive = bow down (positive pitch); within ±10°"));
    addNumberField(
        lf, tr("Heel (starboard down +)"), QStringLiteral("vesselHeelDeg"),
        QStringLiteral("heel_deg"), [](const Vessel& v) { return radToDeg(v.heel); },
        [](Vessel& v, double x) { v.heel = degToRad(x); }, QStringLiteral("°"))
        ->setToolTip(tr("heel_deg, degrees: positive = starboard down (positive roll); "
                        "within ±20°"));
    col0->addWidget(loadBox);

    // Mass properties.
    auto* massBox = new QGroupBox(tr("Mass properties"), formsWidget);
    auto* mf = new QFormLayout(massBox);
    auto* axes =
        new QLabel(tr("Body axes: x forward, y to port, z up from the waterline."), massBox);
    axes->setWordWrap(true);
    mf->addRow(axes);
    addNumberField(
        mf, tr("Mass"), QStringLiteral("vesselMass"), QStringLiteral("mass"),
        [](const Vessel& v) { return v.mass; }, [](Vessel& v, double x) { v.mass = x; },
        QStringLiteral("kg"));
    const char* gNames[3] = {"vesselXG", "vesselYG", "vesselZG"};
    const QString gLabels[3] = {tr("LCG xG"), tr("TCG yG"), tr("VCG zG")};
    for (int i = 0; i < 3; ++i)
        addNumberField(
            mf, gLabels[i], QLatin1String(gNames[i]), QStringLiteral("cog%1").arg(i),
            [i](const Vessel& v) { return v.centreOfGravity[i]; },
            [i](Vessel& v, double x) { v.centreOfGravity[i] = x; }, QStringLiteral("m"));
    m_inertiaKind = new QComboBox(massBox);
    m_inertiaKind->setObjectName(QStringLiteral("vesselInertiaKind"));
    m_inertiaKind->addItems({tr("radii of gyration about G"), tr("inertia tensor about G")});
    m_inertiaKind->setToolTip(
        tr("radii -> tensor: diagonal m·r², products of inertia zero; tensor -> radii: "
           "r = √(I/m) of the diagonal, products of inertia dropped"));
    mf->addRow(tr("Mass distribution"), m_inertiaKind);
    connect(m_inertiaKind, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (!m_refreshing)
            setInertiaKind(i == 1);
    });
    const char* rNames[3] = {"vesselR44", "vesselR55", "vesselR66"};
    const QString rLabels[3] = {tr("Roll gyradius r44"), tr("Pitch gyradius r55"),
                                tr("Yaw gyradius r66")};
    for (int i = 0; i < 3; ++i)
        addNumberField(
            mf, rLabels[i], QLatin1String(rNames[i]), QStringLiteral("radius%1").arg(i),
            [i](const Vessel& v) {
                if (v.radiiOfGyration)
                    return (*v.radiiOfGyration)[i];
                return v.mass > 0 ? std::sqrt(v.inertiaAboutCog()(i, i) / v.mass) : 0.0;
            },
            [i](Vessel& v, double x) {
                if (v.radiiOfGyration)
                    (*v.radiiOfGyration)[i] = x;
            },
            QStringLiteral("m"), [](const Vessel& v) { return v.radiiOfGyration.has_value(); },
            tr("this vessel gives an inertia tensor: edit the tensor, or choose \"radii of "
               "gyration about G\" as its mass distribution"));
    m_inertiaNote = new QLabel(tr("The radii shown are √(I/m) of the tensor's diagonal; edit "
                                  "the tensor below."),
                               massBox);
    m_inertiaNote->setWordWrap(true);
    m_inertiaNote->hide();
    mf->addRow(m_inertiaNote);
    // The six independent elements of the symmetric tensor (shown with a tensor only).
    m_tensorBox = new QWidget(massBox);
    auto* tf = new QFormLayout(m_tensorBox);
    tf->setContentsMargins(0, 0, 0, 0);
    struct TensorElement {
        const char* name;
        const char* label;
        int i, j;
    };
    static const TensorElement elements[6] = {
        {"vesselIxx", "Ixx", 0, 0}, {"vesselIyy", "Iyy", 1, 1}, {"vesselIzz", "Izz", 2, 2},
        {"vesselIxy", "Ixy", 0, 1}, {"vesselIxz", "Ixz", 0, 2}, {"vesselIyz", "Iyz", 1, 2}};
    for (const TensorElement& el : elements) {
        const int i = el.i, j = el.j;
        addNumberField(
            tf, QLatin1String(el.label), QLatin1String(el.name),
            QStringLiteral("inertia%1%2").arg(i).arg(j),
            [i, j](const Vessel& v) { return v.inertiaAboutCog()(i, j); },
            [i, j](Vessel& v, double x) {
                if (v.inertiaTensor)
                    (*v.inertiaTensor)(i, j) = (*v.inertiaTensor)(j, i) = x;
            },
            QStringLiteral("kg·m²"), [](const Vessel& v) { return v.inertiaTensor.has_value(); },
            tr("this vessel gives radii of gyration: choose \"inertia tensor about G\" as its "
               "mass distribution first"))
            ->setToolTip(i == j ? tr("moment of inertia about the axis through G parallel to "
                                     "body %1")
                                      .arg(QLatin1Char("xyz"[i]))
                                : tr("matrix element (%1, %2) = (%2, %1) of inertia_tensor, as "
                                     "in the file (the product of inertia with its sign, "
                                     "−∫ %3 %4 dm)")
                                      .arg(i + 1)
                                      .arg(j + 1)
                                      .arg(QLatin1Char("xyz"[i]))
                                      .arg(QLatin1Char("xyz"[j])));
    }
    m_tensorBox->hide();
    mf->addRow(m_tensorBox);
    col0->addWidget(massBox);
    col0->addStretch(1);

    // Hull particulars (roll damping formulas, Froude number).
    auto* partBox = new QGroupBox(tr("Hull particulars"), formsWidget);
    partBox->setToolTip(tr("used by the roll damping formulas and the Froude number"));
    auto* pf = new QFormLayout(partBox);
    struct Particular {
        const char* name;
        const char* key;
        const char* label;
        const char* unit;
        double HullParticulars::*member;
    };
    static const Particular particulars[6] = {
        {"vesselLpp", "lpp", QT_TR_NOOP("Length b.p. Lpp"), "m", &HullParticulars::lpp},
        {"vesselBeam", "beam", QT_TR_NOOP("Waterline beam B"), "m", &HullParticulars::beam},
        {"vesselHullDraft", "draft", QT_TR_NOOP("Mean draft T"), "m", &HullParticulars::draft},
        {"vesselCb", "cb", QT_TR_NOOP("Block coefficient Cb"), "-", &HullParticulars::cb},
        {"vesselCm", "cm", QT_TR_NOOP("Midship coefficient Cm"), "-", &HullParticulars::cm},
        {"vesselBilgeRadius", "bilge_radius", QT_TR_NOOP("Bilge radius"), "m",
         &HullParticulars::bilgeRadius}};
    for (const Particular& p : particulars) {
        double HullParticulars::*m = p.member;
        addNumberField(
            pf, tr(p.label), QLatin1String(p.name),
            QStringLiteral("particulars.") + QLatin1String(p.key),
            [m](const Vessel& v) { return v.particulars.*m; },
            [m](Vessel& v, double x) { v.particulars.*m = x; }, QLatin1String(p.unit))
            ->setToolTip(QStringLiteral("particulars.") + QLatin1String(p.key));
    }
    col1->addWidget(partBox);

    // Roll damping.
    auto* dampBox = new QGroupBox(tr("Roll damping"), formsWidget);
    auto* df = new QFormLayout(dampBox);
    m_rollModel = new QComboBox(dampBox);
    m_rollModel->setObjectName(QStringLiteral("vesselRollDampingModel"));
    m_rollModel->addItems({tr("none"), tr("percent of critical"), tr("Ikeda")});
    m_rollModel->setItemData(0, tr("potential (radiation) damping only"), Qt::ToolTipRole);
    m_rollModel->setItemData(1,
                             tr("a percentage of critical damping added to the potential "
                                "damping"),
                             Qt::ToolTipRole);
    m_rollModel->setItemData(2,
                             tr("Ikeda's components from the hull particulars and the "
                                "appendages"),
                             Qt::ToolTipRole);
    df->addRow(tr("Model"), m_rollModel);
    connect(m_rollModel, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (!m_refreshing)
            setRollDampingModel(i);
    });
    addNumberField(
        df, tr("Added damping"), QStringLiteral("vesselPercentCritical"),
        QStringLiteral("roll_damping.percent_critical"),
        [](const Vessel& v) { return v.rollDamping.percentCritical; },
        [](Vessel& v, double x) { v.rollDamping.percentCritical = x; }, tr("% of critical"),
        [](const Vessel& v) { return v.rollDamping.model == RollDampingModel::PercentCritical; },
        tr("the percentage of critical damping is used by the roll damping model \"percent of "
           "critical\" only: choose that model first"))
        ->setToolTip(tr("roll_damping.percent_critical, in [0, 100); used by the model "
                        "\"percent of critical\" only"));
    addNumberField(
        df, tr("Reference roll amplitude"), QStringLiteral("vesselRollAmplitudeDeg"),
        QStringLiteral("roll_damping.reference_roll_amplitude_deg"),
        [](const Vessel& v) { return radToDeg(v.rollDamping.referenceRollAmplitude); },
        [](Vessel& v, double x) { v.rollDamping.referenceRollAmplitude = degToRad(x); },
        QStringLiteral("°"))
        ->setToolTip(tr("roll_damping.reference_roll_amplitude_deg, degrees in (0, 45): the "
                        "amplitude that linearises the roll damping for regular-wave RAOs"));
    col1->addWidget(dampBox);

    // Natural roll period.
    auto* rollBox = new QGroupBox(tr("Natural roll period (with added inertia)"), formsWidget);
    auto* rf = new QFormLayout(rollBox);
    m_targetRoll = new QLineEdit(rollBox);
    m_targetRoll->setObjectName(QStringLiteral("vesselTargetRoll"));
    m_targetRoll->setPlaceholderText(tr("none"));
    m_targetRoll->setToolTip(tr("target_roll_period of the vessel file, s (empty: none)"));
    rf->addRow(tr("Target [s]"), m_targetRoll);
    connect(m_targetRoll, &QLineEdit::editingFinished, this, [this] {
        if (m_refreshing)
            return;
        const QString t = m_targetRoll->text().trimmed();
        double x = 0;
        if (!t.isEmpty() && !parseNumber(t, &x)) {
            showError(tr("target roll period: '%1' is not a number").arg(t));
            refresh();
            return;
        }
        const std::optional<Vessel> current = currentVessel();
        if (!current)
            return;
        const Vessel& cur = *current;
        const std::optional<double> want = t.isEmpty() ? std::nullopt : std::optional<double>(x);
        if (cur.targetRollPeriod == want)
            return;
        applyEdit(tr("Change target roll period"), QStringLiteral("target_roll_period"),
                  [want](Vessel& v) { v.targetRollPeriod = want; });
    });
    m_tuneBy = new QComboBox(rollBox);
    m_tuneBy->setObjectName(QStringLiteral("vesselTuneBy"));
    m_tuneBy->addItems({tr("by VCG zG"), tr("by roll gyradius r44")});
    auto* tuneRow = new QHBoxLayout;
    m_tuneButton = new QPushButton(tr("Tune"), rollBox);
    m_tuneButton->setObjectName(QStringLiteral("vesselTune"));
    m_tuneButton->setToolTip(tr("Runs the panel method for this vessel alone and sets zG or r44 "
                                "so that the natural roll period is the target"));
    m_tuneCancel = new QPushButton(tr("Cancel"), rollBox);
    m_tuneCancel->setEnabled(false);
    m_tuneProgress = new QProgressBar(rollBox);
    m_tuneProgress->setRange(0, 1000);
    m_tuneProgress->setValue(0);
    tuneRow->addWidget(m_tuneBy);
    tuneRow->addWidget(m_tuneButton);
    tuneRow->addWidget(m_tuneCancel);
    rf->addRow(tuneRow);
    rf->addRow(m_tuneProgress);
    m_tuneResult = new QLabel(rollBox);
    m_tuneResult->setObjectName(QStringLiteral("vesselTuneResult"));
    m_tuneResult->setWordWrap(true);
    rf->addRow(m_tuneResult);
    connect(m_tuneButton, &QPushButton::clicked, this, &VesselEditor::tune);
    connect(m_tuneCancel, &QPushButton::clicked, this, &VesselEditor::cancelTune);
    col1->addWidget(rollBox);
    col1->addStretch(1);
    // Wide enough for both columns without a horizontal scroll bar.
    scroll->setMinimumWidth(formsWidget->sizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width());

    // Appendages.
    auto* appBox = new QGroupBox(tr("Appendages (positions in body axes, m)"), this);
    auto* al = new QVBoxLayout(appBox);
    m_appendages = new QTableWidget(0, ColCount, appBox);
    m_appendages->setObjectName(QStringLiteral("vesselAppendages"));
    m_appendages->setHorizontalHeaderLabels({tr("Kind"), tr("Length / area / diameter"),
                                             tr("Breadth / span"), tr("x"), tr("y"), tr("z"),
                                             tr("Dihedral [°]")});
    m_appendages->horizontalHeaderItem(ColSize1)->setToolTip(
        tr("bilge keel: length of one keel, m; skeg, rudder, fin: projected area, "
           "m²; propeller: diameter, m"));
    m_appendages->horizontalHeaderItem(ColSize2)->setToolTip(
        tr("bilge keel: breadth, m; skeg, rudder, fin: span, m"));
    m_appendages->horizontalHeaderItem(ColX)->setToolTip(
        tr("bilge keel: mid-length of the starboard keel; foils: centre of pressure"));
    m_appendages->horizontalHeaderItem(ColDihedral)
        ->setToolTip(tr("fins: lifting normal is z turned by this angle about +x"));
    m_appendages->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    al->addWidget(m_appendages, 1);
    auto* appRow = new QHBoxLayout;
    m_appendageKind = new QComboBox(appBox);
    m_appendageKind->setObjectName(QStringLiteral("vesselAppendageKind"));
    for (int k = 0; k < 5; ++k)
        m_appendageKind->addItem(tr(kindName(k)));
    auto* addApp = new QPushButton(tr("Add"), appBox);
    addApp->setObjectName(QStringLiteral("vesselAddAppendage"));
    auto* removeApp = new QPushButton(tr("Remove selected"), appBox);
    appRow->addWidget(m_appendageKind);
    appRow->addWidget(addApp);
    appRow->addWidget(removeApp);
    appRow->addStretch(1);
    al->addLayout(appRow);
    connect(m_appendages, &QTableWidget::cellChanged, this, &VesselEditor::appendageChanged);
    connect(addApp, &QPushButton::clicked, this, &VesselEditor::addAppendage);
    connect(removeApp, &QPushButton::clicked, this, &VesselEditor::removeAppendages);
    grid->addWidget(appBox, 0, 1);

    // Named points.
    auto* ptBox = new QGroupBox(tr("Named points (body axes, m): crane_tip on the ship, "
                                   "lifting_point on the boat"),
                                this);
    auto* pl = new QVBoxLayout(ptBox);
    m_points = new QTableWidget(0, 4, ptBox);
    m_points->setObjectName(QStringLiteral("vesselPoints"));
    m_points->setHorizontalHeaderLabels({tr("Name"), tr("x"), tr("y"), tr("z")});
    m_points->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    pl->addWidget(m_points, 1);
    auto* ptRow = new QHBoxLayout;
    auto* addPt = new QPushButton(tr("Add point"), ptBox);
    addPt->setObjectName(QStringLiteral("vesselAddPoint"));
    auto* removePt = new QPushButton(tr("Remove selected"), ptBox);
    ptRow->addWidget(addPt);
    ptRow->addWidget(removePt);
    ptRow->addStretch(1);
    pl->addLayout(ptRow);
    connect(m_points, &QTableWidget::cellChanged, this, &VesselEditor::pointChanged);
    connect(addPt, &QPushButton::clicked, this, &VesselEditor::addPoint);
    connect(removePt, &QPushButton::clicked, this, &VesselEditor::removePoints);
    grid->addWidget(ptBox, 1, 1);
    grid->setColumnStretch(1, 1);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("vesselError"));
    m_error->setWordWrap(true);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("color: #b00000; font-weight: bold;"));
    m_error->hide();
    top->addWidget(m_error);

    connect(m_doc, &StudyDocument::changed, this, &VesselEditor::refresh);
    refresh();
}

QLineEdit* VesselEditor::addNumberField(QFormLayout* form, const QString& label,
                                        const QString& objectName, const QString& field,
                                        std::function<double(const Vessel&)> get,
                                        std::function<void(Vessel&, double)> set,
                                        const QString& unit, Applies applies, const QString& whyNot)
{
    auto* e = new QLineEdit(form->parentWidget());
    e->setObjectName(objectName);
    form->addRow(QStringLiteral("%1 [%2]").arg(label, unit), e);
    m_fields.push_back({e, field, std::move(get), std::move(set), std::move(applies), whyNot});
    connect(e, &QLineEdit::editingFinished, this, [this, e] {
        if (!m_refreshing)
            commitField(e);
    });
    return e;
}

void VesselEditor::setInertiaKind(bool tensor)
{
    const std::optional<Vessel> current = currentVessel();
    if (!current || current->inertiaTensor.has_value() == tensor)
        return;
    // One undo step; the vessel keeps exactly one of the two (vessel.h).
    applyEdit(tensor ? tr("Use the inertia tensor") : tr("Use radii of gyration"), {},
              [tensor](Vessel& v) {
                  if (tensor) {
                      // I = m diag(r²): the tensor the radii stand for (inertiaAboutCog()).
                      v.inertiaTensor = v.inertiaAboutCog();
                      v.radiiOfGyration.reset();
                  } else {
                      // r = √(I_ii / m); the products of inertia are dropped.
                      const Eigen::Matrix3d t = v.inertiaAboutCog();
                      Eigen::Vector3d r;
                      for (int i = 0; i < 3; ++i)
                          r[i] = v.mass > 0.0 ? std::sqrt(t(i, i) / v.mass) : 0.0;
                      v.radiiOfGyration = r;
                      v.inertiaTensor.reset();
                  }
              });
}

void VesselEditor::setRollDampingModel(int index)
{
    if (index < 0 || index > 2)
        return;
    const std::optional<Vessel> current = currentVessel();
    const RollDampingModel model = static_cast<RollDampingModel>(index);
    if (!current || current->rollDamping.model == model)
        return;
    applyEdit(tr("Change roll damping model"), QStringLiteral("roll_damping.model"),
              [model](Vessel& v) { v.rollDamping.model = model; });
}

void VesselEditor::setRole(VesselRole role)
{
    m_role = role;
    showError({});
    m_tuneResult->clear();
    refresh();
}

QString VesselEditor::errorText() const
{
    return m_error->isHidden() ? QString() : m_error->text();
}

QString VesselEditor::tuneResultText() const
{
    return m_tuneResult->text();
}

void VesselEditor::showError(const QString& text)
{
    m_error->setText(text);
    m_error->setVisible(!text.isEmpty());
}

bool VesselEditor::applyEdit(const QString& text, const QString& field,
                             const std::function<void(Vessel&)>& change)
{
    try {
        m_doc->editVessel(m_role, text, field, change);
        showError({});
        return true;
    } catch (const std::exception& e) {
        showError(QString::fromUtf8(e.what()));
        refresh(); // back to the vessel's values
        return false;
    }
}

void VesselEditor::commitField(QLineEdit* edit)
{
    const auto it = std::find_if(m_fields.begin(), m_fields.end(),
                                 [edit](const Field& f) { return f.edit == edit; });
    if (it == m_fields.end())
        return;
    if (!edit->isEnabled()) {
        showError(it->whyNot.isEmpty() ? tr("%1 does not apply to this vessel").arg(it->field)
                                       : it->whyNot);
        refresh();
        return;
    }
    double x = 0;
    if (!parseNumber(edit->text(), &x)) {
        showError(tr("'%1' is not a number").arg(edit->text()));
        refresh();
        return;
    }
    try {
        if (it->get(m_doc->vessel(m_role)) == x)
            return; // nothing changed: no undo step
    } catch (const std::exception& e) {
        showError(QString::fromUtf8(e.what()));
        return;
    }
    const auto set = it->set;
    applyEdit(tr("Change %1").arg(it->field), it->field, [set, x](Vessel& v) { set(v, x); });
}

bool VesselEditor::setFieldText(const QString& objectName, const QString& text)
{
    auto* e = findChild<QLineEdit*>(objectName);
    if (!e)
        return false;
    e->setText(text);
    emit e->editingFinished();
    return errorText().isEmpty();
}

void VesselEditor::refresh()
{
    m_refreshing = true;
    m_roleCombo->setCurrentIndex(m_role == VesselRole::Ship ? 0 : 1);
    Vessel v;
    bool ok = m_doc->hasStudy();
    QString problem = ok ? QString() : tr("No study is open.");
    if (ok) {
        try {
            v = m_doc->vessel(m_role);
        } catch (const std::exception& e) {
            ok = false;
            problem = QString::fromUtf8(e.what());
        }
    }
    for (QWidget* w : findChildren<QGroupBox*>())
        w->setEnabled(ok);
    if (!ok) {
        m_fileLabel->setText(problem);
        m_refreshing = false;
        return;
    }
    const QString path = QString::fromStdString(m_doc->vesselPath(m_role).string());
    m_fileLabel->setText(
        QStringLiteral("<b>%1</b> — %2%3")
            .arg(QString::fromStdString(v.name).toHtmlEscaped(), path.toHtmlEscaped(),
                 m_doc->isVesselEdited(m_role) ? tr(" (edited, not saved)") : QString()));
    m_fileLabel->setToolTip(path);
    for (const Field& f : m_fields) {
        f.edit->setText(num(f.get(v)));
        // A field that does not apply shows its derived (or stored) value greyed.
        f.edit->setEnabled(!f.applies || f.applies(v));
    }
    m_inertiaKind->setCurrentIndex(v.inertiaTensor ? 1 : 0);
    m_inertiaNote->setVisible(v.inertiaTensor.has_value());
    m_tensorBox->setVisible(v.inertiaTensor.has_value());
    m_rollModel->setCurrentIndex(static_cast<int>(v.rollDamping.model));
    m_targetRoll->setText(v.targetRollPeriod ? num(*v.targetRollPeriod) : QString());

    // Appendages: one row per entry.
    m_rows.clear();
    const Appendages& a = v.appendages;
    for (int i = 0; i < static_cast<int>(a.bilgeKeels.size()); ++i)
        m_rows.push_back({Kind::BilgeKeel, i});
    if (a.skeg)
        m_rows.push_back({Kind::Skeg, 0});
    for (int i = 0; i < static_cast<int>(a.rudders.size()); ++i)
        m_rows.push_back({Kind::Rudder, i});
    for (int i = 0; i < static_cast<int>(a.fins.size()); ++i)
        m_rows.push_back({Kind::Fin, i});
    for (int i = 0; i < static_cast<int>(a.propellers.size()); ++i)
        m_rows.push_back({Kind::Propeller, i});
    m_appendages->setRowCount(static_cast<int>(m_rows.size()));
    auto cell = [this](int r, int c, const QString& text, bool editable) {
        auto* it = new QTableWidgetItem(text);
        if (!editable)
            it->setFlags(it->flags() & ~Qt::ItemIsEditable);
        m_appendages->setItem(r, c, it);
    };
    for (int r = 0; r < static_cast<int>(m_rows.size()); ++r) {
        const RowRef ref = m_rows[r];
        cell(r, ColKind, tr(kindName(static_cast<int>(ref.kind))), false);
        double s1 = 0, s2 = 0;
        Eigen::Vector3d pos = Eigen::Vector3d::Zero();
        bool hasS2 = true, hasDihedral = false;
        double dihedral = 0;
        switch (ref.kind) {
        case Kind::BilgeKeel:
            s1 = a.bilgeKeels[ref.index].length;
            s2 = a.bilgeKeels[ref.index].breadth;
            pos = a.bilgeKeels[ref.index].position;
            break;
        case Kind::Skeg:
            s1 = a.skeg->area;
            s2 = a.skeg->span;
            pos = a.skeg->position;
            break;
        case Kind::Rudder:
            s1 = a.rudders[ref.index].area;
            s2 = a.rudders[ref.index].span;
            pos = a.rudders[ref.index].position;
            break;
        case Kind::Fin:
            s1 = a.fins[ref.index].area;
            s2 = a.fins[ref.index].span;
            pos = a.fins[ref.index].position;
            hasDihedral = true;
            dihedral = radToDeg(a.fins[ref.index].dihedral);
            break;
        case Kind::Propeller:
            s1 = a.propellers[ref.index].diameter;
            pos = a.propellers[ref.index].position;
            hasS2 = false;
            break;
        }
        cell(r, ColSize1, num(s1), true);
        cell(r, ColSize2, hasS2 ? num(s2) : QStringLiteral("—"), hasS2);
        cell(r, ColX, num(pos.x()), true);
        cell(r, ColY, num(pos.y()), true);
        cell(r, ColZ, num(pos.z()), true);
        cell(r, ColDihedral, hasDihedral ? num(dihedral) : QStringLiteral("—"), hasDihedral);
    }

    // Points.
    m_pointNames.clear();
    m_points->setRowCount(static_cast<int>(v.points.size()));
    int r = 0;
    for (const auto& [name, p] : v.points) {
        m_pointNames.push_back(name);
        m_points->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(name)));
        for (int c = 0; c < 3; ++c)
            m_points->setItem(r, 1 + c, new QTableWidgetItem(num(p[c])));
        ++r;
    }
    m_refreshing = false;
}

void VesselEditor::appendageChanged(int row, int column)
{
    if (m_refreshing || row < 0 || row >= static_cast<int>(m_rows.size()))
        return;
    const QString text = m_appendages->item(row, column)->text();
    double x = 0;
    if (!parseNumber(text, &x)) {
        showError(tr("appendages: '%1' is not a number").arg(text));
        refresh();
        return;
    }
    const RowRef ref = m_rows[row];
    applyEdit(tr("Change %1").arg(tr(kindName(static_cast<int>(ref.kind)))),
              QStringLiteral("appendage:%1:%2:%3")
                  .arg(static_cast<int>(ref.kind))
                  .arg(ref.index)
                  .arg(column),
              [ref, column, x](Vessel& v) {
                  Appendages& a = v.appendages;
                  auto foil = [&](Foil& f) {
                      if (column == ColSize1)
                          f.area = x;
                      else if (column == ColSize2)
                          f.span = x;
                      else if (column == ColDihedral)
                          f.dihedral = degToRad(x);
                      else
                          f.position[column - ColX] = x;
                  };
                  switch (ref.kind) {
                  case Kind::BilgeKeel: {
                      BilgeKeel& k = a.bilgeKeels.at(ref.index);
                      if (column == ColSize1)
                          k.length = x;
                      else if (column == ColSize2)
                          k.breadth = x;
                      else if (column >= ColX && column <= ColZ)
                          k.position[column - ColX] = x;
                      break;
                  }
                  case Kind::Skeg: foil(*a.skeg); break;
                  case Kind::Rudder: foil(a.rudders.at(ref.index)); break;
                  case Kind::Fin: foil(a.fins.at(ref.index)); break;
                  case Kind::Propeller: {
                      Propeller& p = a.propellers.at(ref.index);
                      if (column == ColSize1)
                          p.diameter = x;
                      else if (column >= ColX && column <= ColZ)
                          p.position[column - ColX] = x;
                      break;
                  }
                  }
              });
}

void VesselEditor::addAppendage()
{
    const Kind kind = static_cast<Kind>(m_appendageKind->currentIndex());
    const std::optional<Vessel> current = currentVessel();
    if (!current)
        return;
    const Vessel& cur = *current;
    if (kind == Kind::Skeg && cur.appendages.skeg) {
        showError(tr("%1 already has a skeg (a vessel has at most one): edit it in the table")
                      .arg(QString::fromStdString(cur.name)));
        return;
    }
    // A starting size and place from the hull particulars; the user edits them in the table.
    const double L = cur.particulars.lpp, B = cur.particulars.beam, T = cur.particulars.draft;
    applyEdit(tr("Add %1").arg(tr(kindName(static_cast<int>(kind)))), {},
              [kind, L, B, T](Vessel& v) {
                  Appendages& a = v.appendages;
                  switch (kind) {
                  case Kind::BilgeKeel:
                      a.bilgeKeels.push_back({0.25 * L, 0.03 * B, {0.0, -0.45 * B, -0.8 * T}});
                      break;
                  case Kind::Skeg:
                      a.skeg = Foil{0.02 * L * T, 0.5 * T, {-0.4 * L, 0.0, -T}, 0.0};
                      break;
                  case Kind::Rudder:
                      a.rudders.push_back({0.015 * L * T, 0.6 * T, {-0.45 * L, 0.0, -0.6 * T}, 0});
                      break;
                  case Kind::Fin:
                      a.fins.push_back({0.005 * L * T, 0.1 * B, {0.0, -0.5 * B, -0.6 * T}, 0.0});
                      break;
                  case Kind::Propeller:
                      a.propellers.push_back({0.6 * T, {-0.45 * L, 0.0, -0.6 * T}});
                      break;
                  }
              });
}

void VesselEditor::removeAppendages()
{
    QSet<int> rows;
    for (const QTableWidgetItem* it : m_appendages->selectedItems())
        rows.insert(it->row());
    if (rows.isEmpty()) {
        showError(tr("select the appendage rows to remove"));
        return;
    }
    std::vector<RowRef> refs;
    for (int r : rows)
        if (r >= 0 && r < static_cast<int>(m_rows.size()))
            refs.push_back(m_rows[r]);
    // Highest index first so the remaining indices stay valid.
    std::sort(refs.begin(), refs.end(),
              [](const RowRef& a, const RowRef& b) { return a.index > b.index; });
    applyEdit(tr("Remove appendages"), {}, [refs](Vessel& v) {
        Appendages& a = v.appendages;
        for (const RowRef& r : refs) {
            switch (r.kind) {
            case Kind::BilgeKeel: a.bilgeKeels.erase(a.bilgeKeels.begin() + r.index); break;
            case Kind::Skeg: a.skeg.reset(); break;
            case Kind::Rudder: a.rudders.erase(a.rudders.begin() + r.index); break;
            case Kind::Fin: a.fins.erase(a.fins.begin() + r.index); break;
            case Kind::Propeller: a.propellers.erase(a.propellers.begin() + r.index); break;
            }
        }
    });
}

void VesselEditor::pointChanged(int row, int column)
{
    if (m_refreshing || row < 0 || row >= static_cast<int>(m_pointNames.size()))
        return;
    const std::string name = m_pointNames[row];
    const QString text = m_points->item(row, column)->text().trimmed();
    if (column == 0) {
        const std::string newName = text.toStdString();
        if (newName == name)
            return;
        if (newName.empty()) {
            showError(tr("points: a point needs a name"));
            refresh();
            return;
        }
        const std::optional<Vessel> current = currentVessel();
        if (!current)
            return;
        const Vessel& cur = *current;
        if (cur.points.count(newName)) {
            showError(tr("points: there is already a point named '%1'").arg(text));
            refresh();
            return;
        }
        applyEdit(tr("Rename point %1").arg(QString::fromStdString(name)), {},
                  [name, newName](Vessel& v) {
                      const Eigen::Vector3d p = v.points.at(name);
                      v.points.erase(name);
                      v.points[newName] = p;
                  });
        return;
    }
    double x = 0;
    if (!parseNumber(text, &x)) {
        showError(tr("points: '%1' is not a number").arg(text));
        refresh();
        return;
    }
    applyEdit(tr("Move point %1").arg(QString::fromStdString(name)),
              QStringLiteral("point:%1:%2").arg(QString::fromStdString(name)).arg(column),
              [name, column, x](Vessel& v) { v.points.at(name)[column - 1] = x; });
}

std::optional<Vessel> VesselEditor::currentVessel()
{
    try {
        return m_doc->vessel(m_role);
    } catch (const std::exception& e) {
        showError(QString::fromUtf8(e.what()));
        return std::nullopt;
    }
}

void VesselEditor::addPoint()
{
    const std::optional<Vessel> current = currentVessel();
    if (!current)
        return;
    const Vessel& cur = *current;
    std::string name = "point";
    for (int n = 2; cur.points.count(name); ++n)
        name = "point_" + std::to_string(n);
    applyEdit(tr("Add point"), {}, [name](Vessel& v) { v.points[name] = Eigen::Vector3d::Zero(); });
}

void VesselEditor::removePoints()
{
    std::vector<std::string> names;
    for (const QTableWidgetItem* it : m_points->selectedItems())
        if (it->row() >= 0 && it->row() < static_cast<int>(m_pointNames.size()))
            names.push_back(m_pointNames[it->row()]);
    if (names.empty()) {
        showError(tr("select the point rows to remove"));
        return;
    }
    applyEdit(tr("Remove points"), {}, [names](Vessel& v) {
        for (const std::string& n : names)
            v.points.erase(n);
    });
}

void VesselEditor::tune()
{
    if (m_tuneTask)
        return;
    Vessel v;
    try {
        v = m_doc->vessel(m_role);
    } catch (const std::exception& e) {
        showError(QString::fromUtf8(e.what()));
        return;
    }
    double target = 0;
    if (!parseNumber(m_targetRoll->text(), &target) || !(target > 0)) {
        showError(tr("Tune: give a target natural roll period > 0 s"));
        return;
    }
    const RollTuning what = m_tuneBy->currentIndex() == 0 ? RollTuning::CentreOfGravityHeight
                                                          : RollTuning::RollRadiusOfGyration;
    const double rho = m_doc->study().rho, g = m_doc->study().g;
    const VesselRole role = m_role;
    const std::filesystem::path path = m_doc->vesselPath(role);
    showError({});
    m_tuneResult->setText(tr("Tuning…"));
    m_tuneButton->setEnabled(false);
    m_tuneCancel->setEnabled(true);
    m_tuneProgress->setValue(0);
    QPointer<VesselEditor> self(this);
    m_tuneTask = BackgroundTask::start(
        this, tr("Tuning the natural roll period"),
        [self, v, target, what, rho, g, role, path](Feedback& fb) mutable -> std::function<void()> {
            // As `davit-cli vessel tune` (app/cli/cmd_vessel.cpp): the panel method for the
            // vessel alone at frequencies bracketing its natural periods, then the core tuner.
            fb.stage("preparing the hull");
            const PreparedVessel prepared = prepareVessel(v, rho, g);
            fb.checkCancelled();
            HydroOptions o;
            o.omegas = naturalPeriodOmegas(v, prepared, g);
            o.headings = {0.0};
            o.rho = rho;
            o.g = g;
            SubFeedback solveFb(fb, 0.02, 0.98);
            const HydroDatabase db = solveHydro(
                {HydroBody{v.name, prepared.bem, Eigen::Vector3d::Zero(), 0.0}}, o, solveFb);
            const auto [wLo, wHi] = frequencyRange(db);
            const double w = 2 * kPi / target;
            if (w < wLo || w > wHi)
                throw InputError(
                    "the target roll frequency is outside the frequencies computed for the "
                    "natural periods",
                    std::to_string(w) + " rad/s",
                    std::to_string(wLo) + " .. " + std::to_string(wHi) + " rad/s",
                    "choose a target nearer the vessel's present roll period");
            const RollTuningResult r = tuneRollPeriod(v, prepared.buoyancy, db, 0, target, what);
            fb.progress(1.0);
            const Vessel tuned = v;
            return [self, tuned, r, what, target, role, path]() {
                if (!self)
                    return;
                self->m_tuneTask = nullptr;
                self->m_tuneButton->setEnabled(true);
                self->m_tuneCancel->setEnabled(false);
                if (!self->m_doc->hasStudy() || self->m_doc->vesselPath(role) != path) {
                    self->m_tuneResult->setText(
                        tr("The study's vessel changed while tuning: result not applied."));
                    emit self->tuneFinished(false);
                    return;
                }
                const bool byVcg = what == RollTuning::CentreOfGravityHeight;
                try {
                    // Only the tuned quantity (and the target) is applied, so edits made
                    // meanwhile are kept.
                    self->m_doc->editVessel(
                        role, byVcg ? tr("Tune roll period by VCG") : tr("Tune roll period by r44"),
                        {}, [tuned, byVcg, target](Vessel& x) {
                            x.targetRollPeriod = target;
                            if (byVcg)
                                x.centreOfGravity.z() = tuned.centreOfGravity.z();
                            else if (x.radiiOfGyration && tuned.radiiOfGyration)
                                x.radiiOfGyration->x() = tuned.radiiOfGyration->x();
                            else if (x.inertiaTensor && tuned.inertiaTensor)
                                (*x.inertiaTensor)(0, 0) = (*tuned.inertiaTensor)(0, 0);
                        });
                } catch (const std::exception& e) {
                    self->showError(QString::fromUtf8(e.what()));
                    self->m_tuneResult->clear();
                    emit self->tuneFinished(false);
                    return;
                }
                self->m_tuneResult->setText(
                    tr("%1 = %2 m gives a natural roll period of %3 s (GMt %4 m, %5 iterations)")
                        .arg(byVcg ? tr("zG") : tr("r44"))
                        .arg(r.value, 0, 'f', 4)
                        .arg(r.period, 0, 'f', 4)
                        .arg(r.metacentricHeight, 0, 'f', 3)
                        .arg(r.iterations));
                emit self->tuneFinished(true);
            };
        },
        [self](const QString& error, bool cancelled) {
            if (!self)
                return;
            self->m_tuneTask = nullptr;
            self->m_tuneButton->setEnabled(true);
            self->m_tuneCancel->setEnabled(false);
            self->m_tuneResult->setText(cancelled ? tr("Tuning cancelled.") : QString());
            if (!cancelled)
                self->showError(error);
            emit self->tuneFinished(false);
        });
    connect(m_tuneTask->feedback(), &QtFeedback::progressChanged, m_tuneProgress, [this](double f) {
        m_tuneProgress->setValue(static_cast<int>(std::lround(f * 1000)));
    });
}

void VesselEditor::cancelTune()
{
    if (m_tuneTask)
        m_tuneTask->cancel();
}

} // namespace davit::ui
