#include "limits_editor.h"

#include "study_document.h"

#include "ops/lar_parameters.h"
#include "study/pipeline.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace davit::ui {

LimitsEditor::LimitsEditor(StudyDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("limitsEditor"));
    auto* v = new QVBoxLayout(this);
    m_header = new QLabel(this);
    m_header->setWordWrap(true);
    v->addWidget(m_header);
    auto* grid = new QGridLayout;
    int row = 0;
    for (const LarParameterInfo& info : larParameters()) {
        const std::string name = info.name;
        Row r;
        auto* label = new QLabel(QString::fromLatin1(info.label), this);
        label->setWordWrap(true);
        label->setToolTip(QString::fromLatin1(info.name));
        r.value = new QDoubleSpinBox(this);
        r.value->setObjectName(QStringLiteral("limit_") + QString::fromLatin1(info.name));
        r.value->setRange(0.001, 1e5);
        r.value->setDecimals(3);
        r.value->setSingleStep(0.05);
        r.value->setKeyboardTracking(false);
        r.value->setSuffix(QStringLiteral(" ") + QString::fromUtf8(info.unit));
        r.statistic = new QLabel(this);
        r.source = new QLabel(this);
        r.reset = new QPushButton(tr("Default"), this);
        r.reset->setToolTip(tr("Use the default limit of ops/limits.h again"));
        grid->addWidget(label, row, 0);
        grid->addWidget(r.value, row, 1);
        grid->addWidget(r.statistic, row, 2);
        grid->addWidget(r.source, row, 3);
        grid->addWidget(r.reset, row, 4);
        ++row;
        connect(r.value, &QDoubleSpinBox::valueChanged, this, [this, name](double value) {
            if (!m_refreshing)
                setLimit(name, value);
        });
        connect(r.reset, &QPushButton::clicked, this, [this, name] { resetLimit(name); });
        m_rows[name] = r;
    }
    grid->setColumnStretch(0, 1);
    v->addLayout(grid);
    v->addStretch(1);
    connect(m_doc, &StudyDocument::changed, this, &LimitsEditor::refresh);
    refresh();
}

bool LimitsEditor::setLimit(const std::string& parameter, double valueEdge)
{
    if (!m_doc->hasStudy() || !m_rows.count(parameter))
        return false;
    try {
        m_doc->edit(tr("Change limit of %1").arg(QString::fromStdString(parameter)),
                    QStringLiteral("limits.") + QString::fromStdString(parameter),
                    [parameter, valueEdge](Study& s) { s.limits[parameter] = valueEdge; });
        return true;
    } catch (const std::exception& e) {
        emit editRejected(QString::fromUtf8(e.what()));
        refresh(); // back to the study's value
        return false;
    }
}

void LimitsEditor::resetLimit(const std::string& parameter)
{
    if (!m_doc->hasStudy() || !m_doc->study().limits.count(parameter))
        return;
    // Own field (not merged with value edits of the same limit).
    m_doc->edit(tr("Default limit of %1").arg(QString::fromStdString(parameter)),
                QStringLiteral("limits.default.") + QString::fromStdString(parameter),
                [parameter](Study& s) { s.limits.erase(parameter); });
}

QDoubleSpinBox* LimitsEditor::spinBox(const std::string& parameter) const
{
    const auto it = m_rows.find(parameter);
    return it == m_rows.end() ? nullptr : it->second.value;
}

QString LimitsEditor::sourceText(const std::string& parameter) const
{
    const auto it = m_rows.find(parameter);
    return it == m_rows.end() ? QString() : it->second.source->toolTip();
}

void LimitsEditor::refresh()
{
    m_refreshing = true;
    const bool has = m_doc->hasStudy();
    setEnabled(has);
    if (!has) {
        m_header->setText(tr("No study open."));
        m_refreshing = false;
        return;
    }
    const Study& s = m_doc->study();
    const Statistic st = studyStatistic(s);
    OperatorLimits limits;
    try {
        limits = studyLimits(s);
    } catch (const std::exception& e) { // an unknown parameter name in the study file
        m_header->setText(QString::fromUtf8(e.what()));
        m_refreshing = false;
        return;
    }
    m_header->setText(tr("Operator limits as <b>%1</b> values (the study's statistic; "
                         "significant = 2 × RMS). A cell is operable when every limit holds.")
                          .arg(QString::fromLatin1(toString(st))));
    for (const LarParameterInfo& info : larParameters()) {
        Row& r = m_rows[info.name];
        r.value->setValue(limits.edgeLimit(info.id, st));
        r.statistic->setText(QString::fromLatin1(toString(st)));
        const bool fromStudy = s.limits.count(info.name) > 0;
        const QString source = QString::fromStdString(limits[info.id].source);
        r.source->setToolTip(source);
        // Short text; the reference (ops/limits.h) in the tooltip.
        r.source->setText(fromStudy ? tr("study") : tr("default"));
        r.reset->setEnabled(fromStudy);
    }
    m_refreshing = false;
}

namespace {

QDoubleSpinBox* omegaSpin(QWidget* parent, const char* name, double lo, double hi, double step)
{
    auto* b = new QDoubleSpinBox(parent);
    b->setObjectName(QString::fromLatin1(name));
    b->setRange(lo, hi);
    b->setDecimals(3);
    b->setSingleStep(step);
    b->setSuffix(QStringLiteral(" rad/s"));
    b->setKeyboardTracking(false);
    return b;
}

} // namespace

FrequencyGridEditor::FrequencyGridEditor(StudyDocument* doc, QWidget* parent)
    : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("frequencyGridEditor"));
    auto* f = new QFormLayout(this);
    m_from = omegaSpin(this, "omegaFrom", 0.01, 10, 0.05);
    m_to = omegaSpin(this, "omegaTo", 0.01, 10, 0.05);
    m_step = omegaSpin(this, "omegaStep", 0.005, 5, 0.01);
    m_eMax = omegaSpin(this, "omegaEMax", 0.2, 10, 0.1);
    m_eStep = omegaSpin(this, "omegaEStep", 0.005, 1, 0.01);
    m_from->setToolTip(tr("Lowest wave (absolute) frequency of the statistics"));
    m_eMax->setToolTip(tr("Highest encounter frequency solved by the panel method"));
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    f->addRow(tr("Wave frequencies ω from"), m_from);
    f->addRow(tr("to"), m_to);
    f->addRow(tr("step"), m_step);
    f->addRow(tr("Panel method ω_e up to"), m_eMax);
    f->addRow(tr("step"), m_eStep);
    f->addRow(m_summary);
    auto wave = [this] {
        if (!m_refreshing)
            setWaveFrequencies(m_from->value(), m_to->value(), m_step->value());
    };
    for (QDoubleSpinBox* b : {m_from, m_to, m_step})
        connect(b, &QDoubleSpinBox::valueChanged, this, wave);
    auto panel = [this] {
        if (!m_refreshing)
            setPanelFrequencies(m_eMax->value(), m_eStep->value());
    };
    for (QDoubleSpinBox* b : {m_eMax, m_eStep})
        connect(b, &QDoubleSpinBox::valueChanged, this, panel);
    connect(m_doc, &StudyDocument::changed, this, &FrequencyGridEditor::refresh);
    refresh();
}

bool FrequencyGridEditor::tryEdit(const QString& text, const QString& field,
                                  const std::function<void(Study&)>& change)
{
    if (!m_doc->hasStudy())
        return false;
    try {
        m_doc->edit(text, field, change);
        return true;
    } catch (const std::exception& e) {
        emit editRejected(QString::fromUtf8(e.what()));
        refresh();
        return false;
    }
}

bool FrequencyGridEditor::setWaveFrequencies(double from, double to, double step)
{
    std::vector<double> w;
    if (step > 0 && to >= from) {
        const int n = static_cast<int>(std::floor((to - from) / step + 0.5));
        for (int i = 0; i <= n; ++i)
            w.push_back(std::round((from + i * step) * 1e9) / 1e9); // no 0.30000000000000004
    }
    return tryEdit(tr("Change wave frequencies"), QStringLiteral("omegas"),
                   [w](Study& s) { s.omegas = w; }); // empty: refused by validate()
}

bool FrequencyGridEditor::setPanelFrequencies(double omegaEMax, double step)
{
    return tryEdit(tr("Change panel-method frequencies"), QStringLiteral("hydro.omegas"),
                   [omegaEMax, step](Study& s) {
                       s.hydro.omegaEMax = omegaEMax;
                       s.hydro.omegaEStep = step;
                   });
}

QString FrequencyGridEditor::summaryText() const
{
    return m_summary->text();
}

void FrequencyGridEditor::refresh()
{
    m_refreshing = true;
    setEnabled(m_doc->hasStudy());
    if (m_doc->hasStudy() && !m_doc->study().omegas.empty()) {
        const Study& s = m_doc->study();
        const std::vector<double>& w = s.omegas;
        m_from->setValue(w.front());
        m_to->setValue(w.back());
        bool uniform = true;
        if (w.size() > 1) {
            const double h = w[1] - w[0];
            m_step->setValue(h);
            for (std::size_t i = 2; i < w.size(); ++i)
                uniform = uniform && std::abs(w[i] - w[i - 1] - h) <= 1e-6 * h;
        }
        m_eMax->setValue(s.hydro.omegaEMax);
        m_eStep->setValue(s.hydro.omegaEStep);
        const std::vector<double> hydro = hydroFrequencyGrid(s);
        m_summary->setText(
            tr("%1 wave frequencies %2–%3 rad/s%4; panel method at %5 frequencies up to %6 "
               "rad/s. A change here needs a new run (panel solutions already in the cache "
               "are reused).")
                .arg(w.size())
                .arg(w.front(), 0, 'g', 4)
                .arg(w.back(), 0, 'g', 4)
                .arg(uniform ? QString() : tr(" (not uniform: editing makes it uniform)"))
                .arg(hydro.size())
                .arg(hydro.empty() ? 0.0 : hydro.back(), 0, 'g', 4));
    }
    m_refreshing = false;
}

} // namespace davit::ui
