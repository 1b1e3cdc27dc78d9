#pragma once
// Tools > Cache…: what the results cache (core/store/cache.h) holds. The file's location, its
// size on disk, and one row per entry: panel-method runs ("panel solution": description,
// stored frequencies and their ω range, complete or not, payload size, created and last used,
// UTC) and result blobs (motions, polar grids) by kind with their sizes and dates. Total
// payload. "Clear…" empties the cache after a confirmation; "Prune" drops entries not used for
// more than N days (Cache::prune). The cache opens without the quick_check scan (the viewer
// only reads); "Check" runs Cache::check() on demand.
//
// A running study may write the same file at once (WAL, busy timeout): clearing then only
// costs that run its cached frequencies; maintenance is disabled while a run is in progress.

#include "store/cache.h"

#include <QDialog>

#include <filesystem>

class QLabel;
class QPushButton;
class QSpinBox;
class QTreeWidget;

namespace davit::ui {

class CacheView : public QDialog {
    Q_OBJECT
public:
    explicit CacheView(std::filesystem::path cachePath, QWidget* parent = nullptr);

    /// Re-reads the cache. Errors (e.g. a file locked beyond the busy timeout) are shown in the
    /// summary line, never thrown.
    void reload();
    /// Empties the cache; with askFirst a confirmation dialog comes first. True when cleared.
    bool clearCache(bool askFirst = true);
    /// Drops entries not used for more than `days` days; returns what was removed.
    store::PruneResult prune(double days);
    /// Runs the integrity check; returns its report (shown in the summary line too).
    store::CheckReport check();
    /// Disables Clear and Prune (e.g. while a study run writes to the cache) with a reason.
    void setMaintenanceEnabled(bool enabled, const QString& reason = {});

    QTreeWidget* entries() const { return m_entries; }
    QString summaryText() const;
    const store::CacheInfo& info() const { return m_info; }

private:
    std::filesystem::path m_path;
    store::CacheInfo m_info;
    QLabel* m_location = nullptr;
    QLabel* m_summary = nullptr;
    QTreeWidget* m_entries = nullptr;
    QSpinBox* m_days = nullptr;
    QPushButton* m_clear = nullptr;
    QPushButton* m_prune = nullptr;
};

/// "1.2 MB" style size (powers of 1024, one decimal).
QString formatBytes(std::int64_t bytes);

} // namespace davit::ui
