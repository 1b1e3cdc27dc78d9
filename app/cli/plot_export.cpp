#include "cli/plot_export.h"

#include "base/error.h"

#ifdef DAVIT_CLI_HAVE_PLOT
#include "polar_painter.h"
#include "polar_policy.h"

#include <QGuiApplication>

#include <cstdlib>
#endif

namespace davit::cli {

#ifdef DAVIT_CLI_HAVE_PLOT
namespace {
void ensureGuiApplication()
{
    if (QGuiApplication::instance())
        return;
    // Headless: never needs a display.
    if (!std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    static int argc = 1;
    static char name[] = "davit-cli";
    static char* argv[] = {name, nullptr};
    // Deliberately never destroyed: a QGuiApplication destroyed among the static destructors,
    // after Qt's own, crashes at exit. The process ends right after the run anyway.
    new QGuiApplication(argc, argv);
}
} // namespace

void exportPolarPlot(const PolarGrid& grid, const std::vector<PolarGrid>& run,
                     const std::filesystem::path& path)
{
    ensureGuiApplication();
    QString error;
    const ui::PolarPaintOptions options = ui::colourPolicy(grid, ui::colourPartners(grid, run));
    if (!ui::exportPolar(grid, QString::fromStdString(path.string()), &error, options))
        throw FileError(path.string(), 0, "could not write the polar plot: " + error.toStdString(),
                        "check that the folder is writable");
}
#else
void exportPolarPlot(const PolarGrid&, const std::vector<PolarGrid>&,
                     const std::filesystem::path& path)
{
    throw InputError("this davit-cli was built without Qt, so it cannot draw plots", path.string(),
                     {}, "use --no-plots, or build with DAVIT_BUILD_GUI=ON");
}
#endif

} // namespace davit::cli
