// The exporters of the polar painter (polar_painter.h): PNG, SVG and PDF through the one paint
// routine, CSV through core's writer (study/results_io.h).
#include "polar_painter.h"

#include "base/error.h"
#include "study/results_io.h"

#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

namespace davit::ui {

namespace {
QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}
} // namespace

bool exportPolar(const PolarGrid& grid, const QString& path, QString* error,
                 const PolarPaintOptions& options, QSize size)
{
    auto fail = [&](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext != QLatin1String("png") && ext != QLatin1String("svg") && ext != QLatin1String("pdf"))
        return fail(QStringLiteral("cannot export %1: unknown format '%2' (use .png, .svg or .pdf)")
                        .arg(path, ext));
    if (size.width() < 50 || size.height() < 50)
        return fail(QStringLiteral("cannot export %1: size %2x%3 too small (at least 50x50)")
                        .arg(path)
                        .arg(size.width())
                        .arg(size.height()));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(QStringLiteral("cannot write %1: %2").arg(path, file.errorString()));
    const QRectF rect(QPointF(0, 0), QSizeF(size));
    if (ext == QLatin1String("png")) {
        QImage img(size, QImage::Format_ARGB32_Premultiplied);
        img.fill(options.background);
        {
            QPainter p(&img);
            PolarPainter::paint(p, rect, grid, options);
        }
        if (!img.save(&file, "PNG"))
            return fail(QStringLiteral("cannot write %1: PNG encoder failed").arg(path));
    } else if (ext == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(size);
        svg.setViewBox(rect);
        svg.setResolution(96);
        svg.setTitle(qs(grid.label.empty() ? grid.parameter : grid.label));
        svg.setDescription(qs(grid.statistic + " [" + grid.unit + "], " + grid.seaState + ", " +
                              grid.configuration));
        QPainter p;
        if (!p.begin(&svg))
            return fail(QStringLiteral("cannot write %1: SVG generator failed").arg(path));
        PolarPainter::paint(p, rect, grid, options);
        p.end();
    } else {
        QPdfWriter pdf(&file);
        // Page of the requested size at 96 px per inch (1 px = 0.75 pt), drawn at 300 dpi.
        pdf.setPageSize(QPageSize(QSizeF(size.width() * 0.75, size.height() * 0.75),
                                  QPageSize::Point, QString(), QPageSize::ExactMatch));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setResolution(300);
        pdf.setTitle(qs(grid.label.empty() ? grid.parameter : grid.label));
        pdf.setCreator(QStringLiteral("Davit"));
        QPainter p;
        if (!p.begin(&pdf))
            return fail(QStringLiteral("cannot write %1: PDF writer failed").arg(path));
        PolarPainter::paint(p, QRectF(0, 0, pdf.width(), pdf.height()), grid, options);
        p.end();
    }
    if (!file.commit())
        return fail(QStringLiteral("cannot write %1: %2").arg(path, file.errorString()));
    return true;
}

bool exportPolarCsv(const PolarGrid& grid, const QString& path, QString* error)
{
    // One CSV format for the app and the CLI: core/study/results_io.h.
    if (grid.speeds.empty() || grid.headings.empty() ||
        grid.values.rows() != static_cast<Eigen::Index>(grid.speeds.size()) ||
        grid.values.cols() != static_cast<Eigen::Index>(grid.headings.size())) {
        if (error)
            *error =
                QStringLiteral("cannot export %1: the grid is empty or inconsistent").arg(path);
        return false;
    }
    try {
        writePolarCsv(grid, std::filesystem::path(path.toStdString()));
    } catch (const davit::Error& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
    return true;
}

} // namespace davit::ui
