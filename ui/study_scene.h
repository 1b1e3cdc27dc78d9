#pragma once
// What the 3D view shows of a study (placed hulls, appendages, P and Q; prepareStudy of
// core/study/setup.h) and the curves behind one polar cell. buildScene is meant to run on a
// worker thread (BackgroundTask); neither touches widgets. Running the study and its grids are
// the study session's (ui/session_adapter.h over core/study/study_session.h).

#include "base/feedback.h"
#include "hull_view.h"
#include "ops/polar_grid.h"
#include "study/setup.h"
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

/// Loads vessels and hulls and places the boat (prepareStudy; `vessels`: edited definitions in
/// memory instead of the files). Never throws: problems go to SceneData::error. Honours
/// feedback cancellation between stages.
SceneData buildScene(const Study& study, const VesselOverrides& vessels, Feedback& feedback);

struct CellCurves {
    QString title;
    std::vector<double> omega;                              ///< rad/s
    std::vector<double> raoAlone, raoInteraction;           ///< |H|, parameter unit per m of wave
    std::vector<double> spectrumAlone, spectrumInteraction; ///< response spectrum, unit²·s
    QString unit;
};
/// RAO magnitude and response spectrum behind one polar cell (parameter index 0..8).
CellCurves cellCurves(const StudyResults& results, int parameter, int speed, int heading);

} // namespace davit::ui
