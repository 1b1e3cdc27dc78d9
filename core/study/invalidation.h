#pragma once
// The one rule of what an edit of a study invalidates in results computed before it (issue 18).
// The study session (study/study_session.h), the pipeline's what-if recomputes
// (study/pipeline.h recomputeStatistics, recomputeGrids) and through them the GUI and
// `davit-cli run` all decide "what changed, what to recompute" here and nowhere else.
//
// Inputs compared: the study (its name and file aside: they title nothing computed) and the
// two vessel definitions (core/motion/vessel.h, compared as their JSON plus the resolved hull
// and lid paths). From the least to the most work:
//   None        nothing that enters a result changed;
//   Limits      only the operator limits or the study statistic: the polar grids are redone
//               from the kept statistics (milliseconds; no motions);
//   Statistics  also the sea state (spectrum, Hs, Tp, γ, spreading, name): motions (a roll
//               damping linearised for the sea depends on it; motions whose content key is
//               unchanged are kept) and statistics; no panel solve;
//   Motions     also vessel fields that do not enter the panel method (mass, centre of
//               gravity, radii of gyration or inertia, hull particulars, appendages, external
//               and alongside matrices, roll damping, target roll period): a run whose panel
//               solutions are unchanged (served by the cache of the run);
//   Hydro       anything else (placement, crane, hulls, draft, trim, heel, reference point,
//               named points, grids, environment, hydro settings): a run, new panel
//               solutions where their content keys change.
// Never throws.

#include "motion/vessel.h"
#include "study/study.h"

namespace davit {

enum class Invalidation { None, Limits, Statistics, Motions, Hydro };

/// "none", "limits", "statistics", "motions", "hydro".
const char* toString(Invalidation i);

/// What a study run depends on: the study and the vessel definitions it used.
struct StudyInputs {
    Study study;
    Vessel ship, boat;
};

/// What changing `before` into `after` invalidates (rule above).
Invalidation invalidation(const StudyInputs& before, const StudyInputs& after);

} // namespace davit
