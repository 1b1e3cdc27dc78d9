#include "cache_view.h"

#include "store/sqlite_db.h"

#include <QDateTime>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace davit::ui {

namespace {

QString utc(std::int64_t seconds)
{
    if (seconds <= 0)
        return QStringLiteral("—");
    return QDateTime::fromSecsSinceEpoch(seconds, Qt::UTC)
        .toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'"));
}

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

enum Column { Kind, Description, Entries, Size, Created, LastUsed, State, ColumnCount };

} // namespace

QString formatBytes(std::int64_t bytes)
{
    const double b = static_cast<double>(bytes);
    if (b < 1024.0)
        return QStringLiteral("%1 B").arg(bytes);
    if (b < 1024.0 * 1024.0)
        return QStringLiteral("%1 KB").arg(b / 1024.0, 0, 'f', 1);
    if (b < 1024.0 * 1024.0 * 1024.0)
        return QStringLiteral("%1 MB").arg(b / (1024.0 * 1024.0), 0, 'f', 1);
    return QStringLiteral("%1 GB").arg(b / (1024.0 * 1024.0 * 1024.0), 0, 'f', 2);
}

CacheView::CacheView(std::filesystem::path cachePath, QWidget* parent)
    : QDialog(parent), m_path(std::move(cachePath))
{
    setObjectName(QStringLiteral("cacheView"));
    setWindowTitle(tr("Results cache"));
    auto* v = new QVBoxLayout(this);
    m_location = new QLabel(this);
    m_location->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_location->setWordWrap(true);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("cacheSummary"));
    m_summary->setWordWrap(true);
    v->addWidget(m_location);
    v->addWidget(m_summary);
    m_entries = new QTreeWidget(this);
    m_entries->setObjectName(QStringLiteral("cacheEntries"));
    m_entries->setColumnCount(ColumnCount);
    m_entries->setHeaderLabels({tr("Kind"), tr("Description / key"), tr("Entries"), tr("Size"),
                                tr("Created"), tr("Last used"), tr("State")});
    m_entries->setRootIsDecorated(false);
    m_entries->setAlternatingRowColors(true);
    m_entries->header()->setSectionResizeMode(Description, QHeaderView::Stretch);
    v->addWidget(m_entries, 1);

    auto* tools = new QHBoxLayout;
    m_days = new QSpinBox(this);
    m_days->setObjectName(QStringLiteral("pruneDays"));
    m_days->setRange(0, 3650);
    m_days->setValue(30);
    m_days->setSuffix(tr(" days"));
    m_prune = new QPushButton(tr("Prune older than"), this);
    m_prune->setToolTip(tr("Remove entries not used for longer than this"));
    m_clear = new QPushButton(tr("Clear…"), this);
    auto* checkButton = new QPushButton(tr("Check"), this);
    auto* refresh = new QPushButton(tr("Refresh"), this);
    tools->addWidget(m_prune);
    tools->addWidget(m_days);
    tools->addStretch(1);
    tools->addWidget(checkButton);
    tools->addWidget(refresh);
    tools->addWidget(m_clear);
    v->addLayout(tools);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    v->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_prune, &QPushButton::clicked, this, [this] { prune(m_days->value()); });
    connect(m_clear, &QPushButton::clicked, this, [this] { clearCache(true); });
    connect(checkButton, &QPushButton::clicked, this, [this] { check(); });
    connect(refresh, &QPushButton::clicked, this, &CacheView::reload);
    resize(900, 420);
    reload();
}

void CacheView::reload()
{
    m_entries->clear();
    m_info = {};
    m_location->setText(
        tr("<b>Cache file</b>: %1").arg(QString::fromStdString(m_path.string()).toHtmlEscaped()));
    try {
        store::CacheOptions o;
        o.quickCheckOnOpen = false; // the viewer only reads; Check runs the full scan
        store::Cache cache = store::Cache::open(m_path, o);
        m_info = cache.info();
        for (const store::HydroRunInfo& r : cache.hydroRuns()) {
            auto* it = new QTreeWidgetItem(m_entries);
            it->setText(Kind, tr("panel solution"));
            it->setText(Description,
                        r.description.empty() ? qs(r.key.substr(0, 12)) : qs(r.description));
            it->setToolTip(Description, qs(r.key));
            it->setText(Entries, r.nFrequencies > 0 ? tr("%1 ω, %2–%3 rad/s")
                                                          .arg(r.nFrequencies)
                                                          .arg(r.omegaMin, 0, 'g', 3)
                                                          .arg(r.omegaMax, 0, 'g', 3)
                                                    : tr("0 ω"));
            it->setText(Size, formatBytes(r.bytes));
            it->setData(Size, Qt::UserRole, QVariant::fromValue<qlonglong>(r.bytes));
            it->setText(Created, utc(r.created));
            it->setText(LastUsed, utc(r.lastUsed));
            it->setText(State, r.complete ? tr("complete") : tr("incomplete"));
        }
        store::Statement st(cache.database(),
                            "SELECT kind, key, length(data), meta, created, last_used "
                            "FROM result_blob ORDER BY last_used DESC");
        while (st.step()) {
            auto* it = new QTreeWidgetItem(m_entries);
            it->setText(Kind, qs(st.columnText(0)));
            const std::string meta = st.columnText(3);
            it->setText(Description, meta.empty() ? qs(st.columnText(1).substr(0, 12)) : qs(meta));
            it->setToolTip(Description, qs(st.columnText(1)));
            it->setText(Entries, QStringLiteral("1"));
            it->setText(Size, formatBytes(st.columnInt(2)));
            it->setData(Size, Qt::UserRole, QVariant::fromValue<qlonglong>(st.columnInt(2)));
            it->setText(Created, utc(st.columnInt(4)));
            it->setText(LastUsed, utc(st.columnInt(5)));
        }
        for (int c = 0; c < ColumnCount; ++c)
            if (c != Description)
                m_entries->resizeColumnToContents(c);
        QStringList blobs;
        for (const store::BlobKindStats& b : m_info.blobs)
            blobs << tr("%1 %2 (%3)").arg(b.count).arg(qs(b.kind), formatBytes(b.bytes));
        m_summary->setText(
            tr("%1 panel-method runs (%2 complete, %3 frequencies, %4)%5. Total stored: %6; "
               "file on disk %7 (%8 free pages). Schema version %9.")
                .arg(m_info.hydroRuns)
                .arg(m_info.hydroRunsComplete)
                .arg(m_info.hydroFrequencies)
                .arg(formatBytes(m_info.hydroBytes))
                .arg(blobs.isEmpty() ? QString() : QStringLiteral("; ") + blobs.join(", "))
                .arg(formatBytes(m_info.payloadBytes()))
                .arg(formatBytes(m_info.fileBytes))
                .arg(formatBytes(m_info.freeBytes))
                .arg(m_info.schemaVersion));
    } catch (const std::exception& e) {
        m_summary->setText(tr("Cannot read the cache: %1").arg(QString::fromUtf8(e.what())));
    }
}

bool CacheView::clearCache(bool askFirst)
{
    if (askFirst &&
        QMessageBox::question(
            this, tr("Clear the cache"),
            tr("Remove every stored panel solution and result from\n%1?\n\nThe next run of each "
               "study computes its hydrodynamics again.")
                .arg(QString::fromStdString(m_path.string())),
            QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Yes)
        return false;
    try {
        store::CacheOptions o;
        o.quickCheckOnOpen = false;
        store::Cache::open(m_path, o).clear();
    } catch (const std::exception& e) {
        reload();
        m_summary->setText(tr("Clear failed: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    reload();
    return true;
}

store::PruneResult CacheView::prune(double days)
{
    store::PruneResult r;
    try {
        store::CacheOptions o;
        o.quickCheckOnOpen = false;
        store::PruneOptions p;
        p.maxAgeDays = days;
        r = store::Cache::open(m_path, o).prune(p);
    } catch (const std::exception& e) {
        reload();
        m_summary->setText(tr("Prune failed: %1").arg(QString::fromUtf8(e.what())));
        return r;
    }
    reload();
    m_summary->setText(tr("Pruned %1 panel-method runs and %2 results (%3) not used for %4 days. ")
                           .arg(r.hydroRunsRemoved)
                           .arg(r.blobsRemoved)
                           .arg(formatBytes(r.bytesRemoved))
                           .arg(days) +
                       m_summary->text());
    return r;
}

store::CheckReport CacheView::check()
{
    store::CheckReport rep;
    try {
        store::CacheOptions o;
        o.quickCheckOnOpen = false;
        rep = store::Cache::open(m_path, o).check();
    } catch (const std::exception& e) {
        rep.problems.push_back(e.what());
    }
    QStringList problems;
    for (const std::string& p : rep.problems)
        problems << qs(p);
    reload();
    m_summary->setText((rep.ok() ? tr("Check: the cache is sound. ")
                                 : tr("Check found problems: %1. ").arg(problems.join("; "))) +
                       m_summary->text());
    return rep;
}

void CacheView::setMaintenanceEnabled(bool enabled, const QString& reason)
{
    m_clear->setEnabled(enabled);
    m_prune->setEnabled(enabled);
    m_clear->setToolTip(enabled ? QString() : reason);
    m_prune->setToolTip(enabled ? tr("Remove entries not used for longer than this") : reason);
}

QString CacheView::summaryText() const
{
    return m_summary->text();
}

} // namespace davit::ui
