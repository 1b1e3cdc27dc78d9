// davit-cli vessel: inspect a vessel file (hydrostatics, mass properties, natural periods with
// added mass, roll damping components) and tune its natural roll period.

#include "cli/cli.h"

#include "base/error.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/hydrostatics.h"
#include "motion/coefficients.h"
#include "motion/vessel.h"
#include "motion/vessel_hydro.h"
#include "motion/vessel_model.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

using namespace davit;

namespace {

constexpr const char* kUsage =
    "Usage: davit-cli vessel info VESSEL.json [--json] [--speed-kn U] [--omega LIST] [--quiet]\n"
    "       davit-cli vessel tune VESSEL.json --roll-period T [--by vcg|gyradius]\n"
    "                                         [--out FILE] [--omega LIST] [--quiet]\n"
    "\n"
    "info  hydrostatics of the hull at the vessel's draft/trim/heel, mass properties, natural\n"
    "      periods of heave, roll and pitch INCLUDING added mass at the natural frequency (the\n"
    "      panel method is run at --omega, default 16 frequencies bracketing them), and the\n"
    "      roll damping components (N m s/rad and % of critical) at speed U knots (default 0)\n"
    "      and the file's reference roll amplitude. --json keys: natural_period_heave,\n"
    "      natural_period_roll, natural_period_pitch (s), hydrostatics, mass, roll_damping.\n"
    "tune  sets the centre-of-gravity height (--by vcg, default) or the roll radius of\n"
    "      gyration (--by gyradius) so that the natural roll period including added inertia is\n"
    "      T seconds (default: the file's target_roll_period), and writes the vessel to FILE\n"
    "      (default: VESSEL.json itself).\n"
    "\n"
    "Units: SI; rho = 1025 kg/m³, g = 9.80665 m/s². Exit codes: 0 ok, 1 bad input, 2 usage.";

struct Analysis {
    Vessel vessel;
    PreparedVessel prepared;
    HydroDatabase db;
};

Analysis analyse(const std::string& path, const std::optional<std::string>& omegaText, bool quiet)
{
    Analysis a;
    a.vessel = readVessel(path);
    a.prepared = prepareVessel(a.vessel, kRhoDefault, kGravityDefault);
    for (const std::string& n : a.prepared.notes)
        std::fprintf(stderr, "note: %s\n", n.c_str());
    HydroOptions o;
    o.omegas = omegaText ? cli::parseNumberList(*omegaText, "--omega", &cli::kOmegaRange)
                         : naturalPeriodOmegas(a.vessel, a.prepared, kGravityDefault);
    o.headings = {0.0};
    o.rho = kRhoDefault;
    o.g = kGravityDefault;
    cli::TerminalFeedback fb(quiet);
    a.db =
        solveHydro({HydroBody{a.vessel.name, a.prepared.bem, Eigen::Vector3d::Zero(), 0.0}}, o, fb);
    return a;
}

double percentOfCritical(double b, double critical)
{
    return critical > 0 ? 100.0 * b / critical : 0.0;
}

int runInfo(cli::Args& args)
{
    const bool json = args.flag("--json");
    const bool quiet = cli::quietRequested(args);
    const double speedKn = args.number("--speed-kn", cli::kSpeedKnRange).value_or(0.0);
    const auto omegaText = args.option("--omega");
    auto pos = args.finish();
    if (pos.size() != 1)
        throw cli::UsageError("vessel info needs exactly one VESSEL.json");
    Analysis a = analyse(pos[0], omegaText, quiet);
    const Vessel& v = a.vessel;
    const Hydrostatics& h = a.prepared.hydrostatics;
    VesselDynamics d = makeVesselDynamics(v, a.prepared.buoyancy, a.db, 0);
    const double wRoll = std::isfinite(d.periods.roll) ? 2.0 * kPi / d.periods.roll : 0.0;
    const double c44 = (d.body.stiffness + d.body.externalStiffness)(3, 3);
    const double critical = wRoll > 0 ? 2.0 * std::sqrt(c44 * d.periods.rollInertia) : 0.0;
    RollDampingComponents rd = d.rollDamping;
    if (wRoll > 0.0)
        rd = vesselRollDamping(v, a.db, 0, wRoll, knotsToMs(speedKn),
                               v.rollDamping.referenceRollAmplitude, critical);
    std::vector<std::string> warnings = a.prepared.warnings;
    warnings.insert(warnings.end(), d.warnings.begin(), d.warnings.end());
    warnings.insert(warnings.end(), a.db.checks.warnings.begin(), a.db.checks.warnings.end());
    const auto [wLo, wHi] = frequencyRange(a.db);
    for (auto [name, t] : {std::pair{"heave", d.periods.heave}, std::pair{"roll", d.periods.roll},
                           std::pair{"pitch", d.periods.pitch}})
        if (std::isfinite(t) && (2 * kPi / t < wLo || 2 * kPi / t > wHi))
            warnings.push_back(std::string(name) +
                               " natural frequency is outside the computed range: added mass "
                               "extrapolated (give --omega covering it)");
    const MassProperties mp = vesselMassProperties(v);
    const double gmT = metacentricHeightT(h, mp.cog.z());
    const double gmL = metacentricHeightL(h, mp.cog.z());
    const Eigen::Vector3d radii(std::sqrt(mp.inertiaAtCog(0, 0) / v.mass),
                                std::sqrt(mp.inertiaAtCog(1, 1) / v.mass),
                                std::sqrt(mp.inertiaAtCog(2, 2) / v.mass));
    const char* model = v.rollDamping.model == RollDampingModel::Ikeda ? "ikeda"
                        : v.rollDamping.model == RollDampingModel::PercentCritical
                            ? "percent_critical"
                            : "none";
    if (json) {
        nlohmann::json j;
        j["vessel"] = v.name;
        j["hull"] = v.hullPath().string();
        j["units"] = "SI (m, kg, s, rad, N); periods in s";
        j["hydrostatics"] = {
            {"volume", h.volume},
            {"displacement", kRhoDefault * h.volume},
            {"wetted_area", h.wettedArea},
            {"waterplane_area", h.waterplaneArea},
            {"centre_of_buoyancy",
             {h.centreOfBuoyancy.x(), h.centreOfBuoyancy.y(), h.centreOfBuoyancy.z()}},
            {"centre_of_flotation", {h.waterplaneCentroid.x(), h.waterplaneCentroid.y()}},
            {"bm_t", h.bmT},
            {"bm_l", h.bmL},
            {"gm_t", gmT},
            {"gm_l", gmL},
            {"c33", d.body.stiffness(2, 2)},
            {"c44", d.body.stiffness(3, 3)},
            {"c55", d.body.stiffness(4, 4)},
            {"panels_wet", a.prepared.bem.count(PanelKind::WetHull)},
            {"panels_lid", a.prepared.bem.count(PanelKind::Lid)}};
        j["mass"] = {{"mass", v.mass},
                     {"centre_of_gravity", {mp.cog.x(), mp.cog.y(), mp.cog.z()}},
                     {"radii_of_gyration", {radii.x(), radii.y(), radii.z()}},
                     {"ixx", mp.inertiaAtCog(0, 0)},
                     {"iyy", mp.inertiaAtCog(1, 1)},
                     {"izz", mp.inertiaAtCog(2, 2)}};
        // A mode without positive restoring has no natural period: null, and a warning.
        const auto period = [](double t) {
            return std::isfinite(t) ? nlohmann::json(t) : nlohmann::json(nullptr);
        };
        j["natural_period_heave"] = period(d.periods.heave);
        j["natural_period_roll"] = period(d.periods.roll);
        j["natural_period_pitch"] = period(d.periods.pitch);
        j["lid"] = toString(a.prepared.lidSource);
        j["statically_stable"] = staticStability(v, a.prepared).stable();
        j["natural_periods_converged"] = d.periods.converged;
        j["roll_inertia_with_added"] = d.periods.rollInertia;
        j["roll_damping"] = {
            {"model", model},
            {"speed_kn", speedKn},
            {"roll_amplitude_deg", radToDeg(v.rollDamping.referenceRollAmplitude)},
            {"omega", wRoll},
            {"critical", critical},
            {"friction", rd.friction},
            {"eddy", rd.eddy},
            {"lift", rd.lift},
            {"bilge_keel", rd.bilgeKeel},
            {"wave", rd.wave},
            {"wave_speed_factor", rd.waveSpeedFactor},
            {"appendages", rd.appendages},
            {"percent_critical_model", rd.percentCritical},
            {"additional", rd.additional()},
            {"total", rd.total()},
            {"total_percent_of_critical", percentOfCritical(rd.total(), critical)}};
        j["warnings"] = warnings;
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::printf("vessel %s (hull %s)\n", v.name.c_str(), v.hullPath().string().c_str());
    std::printf("hydrostatics (draft %.3f m, trim %.2f°, heel %.2f°):\n", v.draft, radToDeg(v.trim),
                radToDeg(v.heel));
    std::printf("  volume %.3f m³, displacement %.1f kg, wetted area %.2f m², waterplane %.2f m²\n",
                h.volume, kRhoDefault * h.volume, h.wettedArea, h.waterplaneArea);
    std::printf("  centre of buoyancy (%.3f, %.3f, %.3f) m, BMt %.3f m, BMl %.2f m\n",
                h.centreOfBuoyancy.x(), h.centreOfBuoyancy.y(), h.centreOfBuoyancy.z(), h.bmT,
                h.bmL);
    std::printf("  GMt %.3f m, GMl %.2f m; panels: %d wet, %d lid\n", gmT, gmL,
                a.prepared.bem.count(PanelKind::WetHull), a.prepared.bem.count(PanelKind::Lid));
    std::printf("mass %.1f kg, G (%.3f, %.3f, %.3f) m, radii of gyration (%.3f, %.3f, %.3f) m\n",
                v.mass, mp.cog.x(), mp.cog.y(), mp.cog.z(), radii.x(), radii.y(), radii.z());
    const auto period = [](double t) {
        char b[32];
        if (std::isfinite(t))
            std::snprintf(b, sizeof b, "%.3f s", t);
        else
            std::snprintf(b, sizeof b, "none (no restoring)");
        return std::string(b);
    };
    std::printf("natural periods incl. added mass: heave %s, roll %s, pitch %s%s\n",
                period(d.periods.heave).c_str(), period(d.periods.roll).c_str(),
                period(d.periods.pitch).c_str(), d.periods.converged ? "" : " (NOT converged)");
    std::printf("roll damping (%s) at %.1f kn, %.1f° amplitude, ω = %.3f rad/s "
                "(critical %.4g N m s/rad):\n",
                model, speedKn, radToDeg(v.rollDamping.referenceRollAmplitude), wRoll, critical);
    auto row = [&](const char* name, double b) {
        std::printf("  %-22s %12.5g N m s/rad  %6.2f %% of critical\n", name, b,
                    percentOfCritical(b, critical));
    };
    row("friction", rd.friction);
    row("eddy", rd.eddy);
    row("lift", rd.lift);
    row("bilge keels", rd.bilgeKeel);
    row("wave (panel method)", rd.wave);
    if (rd.waveSpeedFactor != 1.0)
        row("wave speed increment", (rd.waveSpeedFactor - 1.0) * rd.wave);
    row("appendages", rd.appendages);
    if (rd.percentCritical > 0.0)
        row("percent-of-critical", rd.percentCritical);
    row("total", rd.total());
    for (const std::string& w : warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    return 0;
}

int runTune(cli::Args& args)
{
    const bool quiet = cli::quietRequested(args);
    const auto target =
        args.number("--roll-period",
                    cli::Range{0.0, 100.0, "s", "give the natural roll period in seconds", true});
    const std::string by = args.option("--by").value_or("vcg");
    const auto out = args.option("--out");
    const auto omegaText = args.option("--omega");
    auto pos = args.finish();
    if (pos.size() != 1)
        throw cli::UsageError("vessel tune needs exactly one VESSEL.json");
    if (by != "vcg" && by != "gyradius")
        throw cli::UsageError("--by must be vcg or gyradius");
    Analysis a = analyse(pos[0], omegaText, quiet);
    const double t = target ? *target : a.vessel.targetRollPeriod.value_or(-1.0);
    if (!(t > 0.0))
        throw cli::UsageError("give --roll-period T or target_roll_period in the vessel file");
    const auto [wLo, wHi] = frequencyRange(a.db);
    if (2 * kPi / t < wLo || 2 * kPi / t > wHi)
        throw InputError("the target roll frequency is outside the computed frequencies",
                         std::to_string(2 * kPi / t) + " rad/s",
                         std::to_string(wLo) + " .. " + std::to_string(wHi) + " rad/s",
                         "give --omega covering it");
    const RollTuningResult r = tuneRollPeriod(a.vessel, a.prepared.buoyancy, a.db, 0, t,
                                              by == "vcg" ? RollTuning::CentreOfGravityHeight
                                                          : RollTuning::RollRadiusOfGyration);
    const std::string target_path = out ? *out : pos[0];
    writeVessel(a.vessel, target_path);
    std::printf("%s: %s = %.4f m gives a natural roll period of %.4f s (GMt %.3f m); written to "
                "%s\n",
                a.vessel.name.c_str(), by == "vcg" ? "zG" : "r44", r.value, r.period,
                r.metacentricHeight, target_path.c_str());
    return 0;
}

int runVessel(cli::Args& args)
{
    auto& t = args.tokens();
    if (t.empty() || t[0] == "--help")
        throw cli::UsageError("vessel needs a subcommand: info or tune");
    const std::string sub = t[0];
    t.erase(t.begin());
    if (sub == "info")
        return runInfo(args);
    if (sub == "tune")
        return runTune(args);
    throw cli::UsageError("unknown vessel subcommand '" + sub + "'");
}

} // namespace

DAVIT_CLI_COMMAND({"vessel", "vessel hydrostatics, mass, natural periods, roll damping; tuning",
                   kUsage, &runVessel});
