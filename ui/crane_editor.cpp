#include "crane_editor.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>

#include <cmath>
#include <limits>

namespace davit::ui {

namespace {

QDoubleSpinBox* metres(QWidget* parent, double lo, double hi)
{
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(lo, hi);
    s->setSingleStep(0.1);
    s->setDecimals(2);
    s->setSuffix(QStringLiteral(" m"));
    s->setKeyboardTracking(false);
    return s;
}

QWidget* row(QWidget* parent, std::initializer_list<QWidget*> widgets)
{
    auto* w = new QWidget(parent);
    auto* h = new QHBoxLayout(w);
    h->setContentsMargins(0, 0, 0, 0);
    for (QWidget* x : widgets)
        h->addWidget(x);
    return w;
}

// The editor's "unlimited" outreach: a crane reaching 1 km is no limit for a davit.
constexpr double kNoReachLimit = 999.0;

} // namespace

CraneEditor::CraneEditor(QWidget* parent)
    : QGroupBox(tr("Crane (tip over the lifting point)"), parent)
{
    setObjectName(QStringLiteral("craneEditor"));
    auto* f = new QFormLayout(this);
    m_starboard = new QCheckBox(tr("starboard"), this);
    m_port = new QCheckBox(tr("port"), this);
    f->addRow(tr("Serves"), row(this, {m_starboard, m_port}));
    m_hasPedestal = new QCheckBox(tr("pedestal at"), this);
    m_hasPedestal->setToolTip(tr("Slewing axis (x, |y|, z), ship axes; mirrored to the served "
                                 "side. Without it there is no reach check."));
    for (auto*& s : m_pedestal)
        s = metres(this, -500, 500);
    f->addRow(tr("Slewing axis"),
              row(this, {m_hasPedestal, m_pedestal[0], m_pedestal[1], m_pedestal[2]}));
    m_reachMin = metres(this, 0, kNoReachLimit);
    m_reachMax = metres(this, 0, kNoReachLimit);
    m_reachMax->setToolTip(
        tr("Horizontal outreach from the slewing axis; %1 m: no limit").arg(kNoReachLimit));
    f->addRow(tr("Outreach min .. max"), row(this, {m_reachMin, m_reachMax}));
    m_hasHeight = new QCheckBox(tr("set"), this);
    m_hasHeight->setToolTip(tr("Unset: the z of the ship's crane_tip point"));
    m_height = metres(this, -50, 200);
    f->addRow(tr("Tip height"), row(this, {m_hasHeight, m_height}));
    m_pinned = new QCheckBox(tr("pinned at"), this);
    m_pinned->setToolTip(tr("A fixed tip position (x, y, z), ship axes, instead of over the "
                            "lifting point; a warning says how far it is from over the boat"));
    for (auto*& s : m_tip)
        s = metres(this, -500, 500);
    f->addRow(tr("Tip"), row(this, {m_pinned, m_tip[0], m_tip[1], m_tip[2]}));
    m_warnings = new QLabel(this);
    m_warnings->setObjectName(QStringLiteral("craneWarnings"));
    m_warnings->setWordWrap(true);
    f->addRow(m_warnings);
    for (QCheckBox* c : {m_starboard, m_port, m_hasPedestal, m_hasHeight, m_pinned})
        connect(c, &QCheckBox::toggled, this, &CraneEditor::emitEdited);
    for (QDoubleSpinBox* s : {m_pedestal[0], m_pedestal[1], m_pedestal[2], m_reachMin, m_reachMax,
                              m_height, m_tip[0], m_tip[1], m_tip[2]})
        connect(s, &QDoubleSpinBox::valueChanged, this, &CraneEditor::emitEdited);
    setCrane(CraneSpec{});
}

void CraneEditor::setCrane(const CraneSpec& c)
{
    m_setting = true;
    m_starboard->setChecked(c.starboard);
    m_port->setChecked(c.port);
    m_hasPedestal->setChecked(c.pedestal.has_value());
    const Eigen::Vector3d ped = c.pedestal.value_or(Eigen::Vector3d::Zero());
    for (int k = 0; k < 3; ++k)
        m_pedestal[k]->setValue(ped[k]);
    m_reachMin->setValue(c.outreachMin);
    m_reachMax->setValue(std::isfinite(c.outreachMax) ? c.outreachMax : kNoReachLimit);
    m_hasHeight->setChecked(c.tipHeight.has_value());
    m_height->setValue(c.tipHeight.value_or(0.0));
    m_pinned->setChecked(c.pinnedTip.has_value());
    const Eigen::Vector3d tip = c.pinnedTip.value_or(Eigen::Vector3d::Zero());
    for (int k = 0; k < 3; ++k)
        m_tip[k]->setValue(tip[k]);
    updateEnabled();
    m_setting = false;
}

CraneSpec CraneEditor::crane() const
{
    CraneSpec c;
    c.starboard = m_starboard->isChecked();
    c.port = m_port->isChecked();
    if (m_hasPedestal->isChecked())
        c.pedestal =
            Eigen::Vector3d(m_pedestal[0]->value(), m_pedestal[1]->value(), m_pedestal[2]->value());
    c.outreachMin = m_reachMin->value();
    c.outreachMax = m_reachMax->value() >= kNoReachLimit ? std::numeric_limits<double>::infinity()
                                                         : m_reachMax->value();
    if (m_hasHeight->isChecked())
        c.tipHeight = m_height->value();
    if (m_pinned->isChecked())
        c.pinnedTip = Eigen::Vector3d(m_tip[0]->value(), m_tip[1]->value(), m_tip[2]->value());
    return c;
}

void CraneEditor::setWarnings(const QStringList& warnings)
{
    if (warnings.isEmpty()) {
        m_warnings->setStyleSheet(QString());
        m_warnings->setText(tr("The crane tip is over the lifting point."));
    } else {
        m_warnings->setStyleSheet(QStringLiteral("color: #b35900;"));
        m_warnings->setText(warnings.join(QLatin1Char('\n')));
    }
}

QString CraneEditor::warningText() const
{
    return m_warnings->text();
}

void CraneEditor::updateEnabled()
{
    for (auto* s : m_pedestal)
        s->setEnabled(m_hasPedestal->isChecked());
    m_reachMin->setEnabled(m_hasPedestal->isChecked());
    m_reachMax->setEnabled(m_hasPedestal->isChecked());
    m_height->setEnabled(m_hasHeight->isChecked());
    for (auto* s : m_tip)
        s->setEnabled(m_pinned->isChecked());
}

void CraneEditor::emitEdited()
{
    updateEnabled();
    if (!m_setting)
        emit edited(crane());
}

} // namespace davit::ui
