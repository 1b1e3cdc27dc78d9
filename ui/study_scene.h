#pragma once
// The GUI's bridge to core/study's pipeline (core/study/pipeline.h): turns a Study into what the
// 3D view shows (placed hulls, appendages, P and Q) and runs the study. Both are meant to run on
// a worker thread (BackgroundTask); they never touch widgets.

#include "base/feedback.h"
#include "hull_view.h"
#include "ops/polar_grid.h"
#include "study/study.h"

#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

namespace davit {
struct StudyResults;
}

namespace davit::ui {

struct SceneData {
    std::vector<HullObject> objects; ///< study frame (ship axes)
    std::optional<Eigen::Vector3d> craneTip, liftingPoint;
    QStringList warnings;
    /// The crane placement's warnings (study/setup.h placeCrane), also among `warnings`.
    QStringList craneWarnings;
    QString error; ///< non-empty: the study cannot be set up (missing file, overlap, ...)
};

/// Loads vessels and hulls and places the boat (prepareStudy). Never throws: problems go to
/// SceneData::error. Honours feedback cancellation between stages.
SceneData buildScene(const Study& study, Feedback& feedback);

/// Runs the whole pipeline (throws davit::Error, CancelledError).
std::shared_ptr<StudyResults> runStudyPipeline(const Study& study, Feedback& feedback);

/// Grids of a run in the chosen statistic ("RMS" or "significant"): parameter-major,
/// alone, interaction, free_floating, difference.
std::vector<PolarGrid> resultGrids(const StudyResults& results, bool significant);

struct CellCurves {
    QString title;
    std::vector<double> omega;                              ///< rad/s
    std::vector<double> raoAlone, raoInteraction;           ///< |H|, parameter unit per m of wave
    std::vector<double> spectrumAlone, spectrumInteraction; ///< response spectrum, unit²·s
    QString unit;
};
/// RAO magnitude and response spectrum behind one polar cell (parameter index 0..8).
CellCurves cellCurves(const StudyResults& results, int parameter, int speed, int heading);

/// False when this build has no pipeline yet.
bool pipelineAvailable();

} // namespace davit::ui
