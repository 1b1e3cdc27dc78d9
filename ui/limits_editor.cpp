#include "limits_editor.h"

#include "study_document.h"

#include "ops/lar_parameters.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace davit::ui {

Statistic studyStatistic(const Study& study)
{
    return study.statistic == "rms" ? Statistic::Rms : Statistic::Significant;
}

OperatorLimits studyLimits(const Study& study)
{
    OperatorLimits limits = OperatorLimits::defaults();
    for (const auto& [name, value] : study.limits)
        limits.setEdge(name, value, studyStatistic(study), "study");
    return limits;
}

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
        r.source->setMaximumWidth(220);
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
        r.source->setText(fromStudy ? tr("study")
                                    : tr("default: %1").arg(source.left(24) + QStringLiteral("…")));
        r.reset->setEnabled(fromStudy);
    }
    m_refreshing = false;
}

} // namespace davit::ui
