#include "study/invalidation.h"

namespace davit {

namespace {

/// The study as it enters results: name and file aside.
std::string studyText(Study s)
{
    s.name.clear();
    s.file.clear();
    return studyToJson(s);
}

/// The vessel definition with its resolved files (a relative hull path names another file
/// when the base folder differs).
std::string vesselText(const Vessel& v)
{
    return vesselToJson(v) + '\n' + v.hullPath().lexically_normal().string() + '\n' +
           v.lidPath().lexically_normal().string();
}

/// `v` with every field that does not enter the panel method taken from `from`.
Vessel withMotionFields(Vessel v, const Vessel& from)
{
    v.mass = from.mass;
    v.centreOfGravity = from.centreOfGravity;
    v.radiiOfGyration = from.radiiOfGyration;
    v.inertiaTensor = from.inertiaTensor;
    v.particulars = from.particulars;
    v.appendages = from.appendages;
    v.externalStiffness = from.externalStiffness;
    v.externalDamping = from.externalDamping;
    v.alongsideStiffness = from.alongsideStiffness;
    v.alongsideDamping = from.alongsideDamping;
    v.rollDamping = from.rollDamping;
    v.targetRollPeriod = from.targetRollPeriod;
    return v;
}

} // namespace

const char* toString(Invalidation i)
{
    switch (i) {
    case Invalidation::None: return "none";
    case Invalidation::Limits: return "limits";
    case Invalidation::Statistics: return "statistics";
    case Invalidation::Motions: return "motions";
    case Invalidation::Hydro: return "hydro";
    }
    return "?";
}

Invalidation invalidation(const StudyInputs& before, const StudyInputs& after)
{
    try {
        const bool sameVessels = vesselText(before.ship) == vesselText(after.ship) &&
                                 vesselText(before.boat) == vesselText(after.boat);
        Study a = before.study;
        const Study& b = after.study;
        if (sameVessels && studyText(a) == studyText(b))
            return Invalidation::None;
        a.limits = b.limits;
        a.statistic = b.statistic;
        if (sameVessels && studyText(a) == studyText(b))
            return Invalidation::Limits;
        a.sea = b.sea;
        if (studyText(a) != studyText(b))
            return Invalidation::Hydro;
        if (sameVessels)
            return Invalidation::Statistics;
        const bool samePanels =
            vesselText(withMotionFields(before.ship, after.ship)) == vesselText(after.ship) &&
            vesselText(withMotionFields(before.boat, after.boat)) == vesselText(after.boat);
        return samePanels ? Invalidation::Motions : Invalidation::Hydro;
    } catch (const std::exception&) {
        return Invalidation::Hydro; // a definition that cannot be written: run everything
    }
}

} // namespace davit
