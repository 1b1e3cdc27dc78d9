#include "study/study.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/input_file.h"
#include "base/json_reader.h"
#include "base/paths.h"
#include "base/text.h"
#include "base/units.h"
#include "ops/lar_parameters.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace davit {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kHelp = "see docs/cli.md, \"Study files\"";
constexpr std::size_t kMaxGridValues = 100000;

/// A list of numbers, or {"from": a, "to": b, "step": s} (inclusive of b within 1e-9 s); at
/// most kMaxGridValues values either way.
std::vector<double> grid(JsonReader& r, const std::string& key)
{
    const json& v = r.raw(key);
    if (v.is_array())
        return r.numbers(key, kMaxGridValues);
    if (!v.is_object())
        r.fail(key, "must be a list of numbers or {\"from\": a, \"to\": b, \"step\": s}",
               describeJson(v));
    JsonReader g = r.object(key);
    const double a = g.number("from"), b = g.number("to"), step = g.number("step");
    g.finish();
    if (!(step > 0))
        g.fail("step", "must be positive", formatNumber(step), "> 0");
    if (b < a)
        g.fail("to", "must not be below 'from'", formatNumber(b), ">= " + formatNumber(a));
    const double count = std::floor((b - a) / step + 1e-9) + 1;
    if (!(count <= static_cast<double>(kMaxGridValues)))
        r.fail(key, "is a range of too many values", formatNumber(count),
               "at most " + std::to_string(kMaxGridValues), "use a larger step");
    std::vector<double> out;
    for (long i = 0; i < static_cast<long>(count); ++i)
        out.push_back(a + static_cast<double>(i) * step);
    return out;
}

fs::path vesselPath(JsonReader& r, const std::string& key, const fs::path& studyFile)
{
    const std::string p = r.string(key);
    if (p.empty())
        r.fail(key, "is empty", {}, {}, "give the vessel definition file, relative to the study");
    if (p.find('\0') != std::string::npos)
        r.fail(key, "contains a NUL character", {}, {}, "give a plain file path");
    const fs::path path(p);
    if (path.is_absolute())
        return path;
    std::error_code ec;
    fs::path abs = fs::weakly_canonical(studyFile.parent_path() / path, ec);
    return ec ? studyFile.parent_path() / path : abs;
}

/// "name" must be one of `allowed`.
std::string choice(JsonReader& r, const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed)
{
    const std::string v = r.string(key, fallback);
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
        const std::string near = closestName(v, allowed);
        r.fail(key, "must be one of " + joinNames(allowed), "\"" + printable(v) + "\"", {},
               near.empty() ? "choose one of them" : "did you mean \"" + near + "\"?");
    }
    return v;
}

void readPlacement(JsonReader& r, Study& s)
{
    auto p = r.optionalObject("placement");
    if (!p)
        return;
    s.placement.side = choice(*p, "side", "starboard", {"starboard", "port"}) == "port"
                           ? BoatSide::Port
                           : BoatSide::Starboard;
    s.placement.gap = p->number("gap_m", s.placement.gap);
    s.placement.longitudinalOffset = p->number("longitudinal_offset_m", 0.0);
    s.placement.yaw = degToRad(p->number("yaw_deg", 0.0));
    p->finish();
}

/// "crane" (CraneSpec): sides, pedestal, outreach [min, max] with max null for no limit, tip
/// height, pinned tip. Absent: both sides, no reach check, the ship's "crane_tip" height.
void readCrane(JsonReader& r, Study& s)
{
    auto c = r.optionalObject("crane");
    if (!c)
        return;
    CraneSpec& k = s.crane;
    if (c->has("sides")) {
        const json& v = c->raw("sides");
        if (!v.is_array() || v.empty())
            c->fail("sides", "must be a list of \"starboard\" and/or \"port\"", describeJson(v));
        k.starboard = k.port = false;
        for (const json& x : v) {
            const std::string side = x.is_string() ? x.get<std::string>() : std::string();
            if (side == "starboard")
                k.starboard = true;
            else if (side == "port")
                k.port = true;
            else
                c->fail("sides", "must list \"starboard\" and/or \"port\"",
                        x.is_string() ? "\"" + printable(side) + "\"" : describeJson(x), {},
                        "e.g. \"sides\": [\"starboard\", \"port\"]");
        }
    }
    const auto point = [&](const std::string& key) {
        const Eigen::VectorXd v = c->vector(key, 3);
        return Eigen::Vector3d(v(0), v(1), v(2));
    };
    if (c->has("pedestal_m"))
        k.pedestal = point("pedestal_m");
    if (c->has("outreach_m")) {
        const json& o = c->raw("outreach_m");
        if (o.is_array() && o.size() == 2 && o[1].is_null()) { // [min, null]: no upper limit
            if (!o[0].is_number())
                c->fail("outreach_m", "must be [min, max] in metres (max null: no limit)",
                        describeJson(o[0]) + " as min");
            k.outreachMin = o[0].get<double>();
            k.outreachMax = std::numeric_limits<double>::infinity();
        } else {
            const Eigen::VectorXd v = c->vector("outreach_m", 2);
            k.outreachMin = v(0);
            k.outreachMax = v(1);
        }
    }
    if (c->has("tip_height_m"))
        k.tipHeight = c->number("tip_height_m");
    if (c->has("tip_m"))
        k.pinnedTip = point("tip_m");
    c->finish();
}

json craneToJson(const CraneSpec& k)
{
    json c;
    json sides = json::array();
    if (k.starboard)
        sides.push_back("starboard");
    if (k.port)
        sides.push_back("port");
    c["sides"] = sides;
    if (k.pedestal)
        c["pedestal_m"] = {k.pedestal->x(), k.pedestal->y(), k.pedestal->z()};
    if (k.outreachMin > 0.0 || std::isfinite(k.outreachMax))
        c["outreach_m"] = {k.outreachMin,
                           std::isfinite(k.outreachMax) ? json(k.outreachMax) : json(nullptr)};
    if (k.tipHeight)
        c["tip_height_m"] = *k.tipHeight;
    if (k.pinnedTip)
        c["tip_m"] = {k.pinnedTip->x(), k.pinnedTip->y(), k.pinnedTip->z()};
    return c;
}

void readSea(JsonReader& r, Study& s)
{
    auto e = r.optionalObject("sea");
    if (!e)
        return;
    s.sea.name = e->string("name", s.sea.name);
    s.sea.spectrum = choice(*e, "spectrum", s.sea.spectrum, {"jonswap", "bretschneider"});
    s.sea.hs = e->number("hs_m", s.sea.hs);
    s.sea.tp = e->number("tp_s", s.sea.tp);
    s.sea.gamma = e->number("gamma", s.sea.gamma);
    s.sea.spreadingS = e->number("spreading_s", 0.0);
    e->finish();
}

void readLimits(JsonReader& r, Study& s)
{
    auto l = r.optionalObject("limits");
    if (!l)
        return;
    std::vector<std::string> names;
    for (const LarParameterInfo& p : larParameters())
        names.emplace_back(p.name);
    for (const std::string& k : l->keys()) {
        if (std::find(names.begin(), names.end(), k) == names.end()) {
            const std::string near = closestName(k, names);
            l->fail(k,
                    near.empty()
                        ? "is not a launch-and-recovery parameter"
                        : "is not a launch-and-recovery parameter (did you mean '" + near + "'?)",
                    {}, {}, "the parameters are " + joinNames(names));
        }
        s.limits[k] = l->number(k);
    }
}

void readHydro(JsonReader& r, Study& s)
{
    auto h = r.optionalObject("hydro");
    if (!h)
        return;
    s.hydro.lids = h->boolean("lids", s.hydro.lids);
    s.hydro.omegaEMax = h->number("omega_e_max_rad_s", s.hydro.omegaEMax);
    s.hydro.omegaEStep = h->number("omega_e_step_rad_s", s.hydro.omegaEStep);
    s.hydro.gapDamping = h->number("gap_damping", s.hydro.gapDamping);
    h->finish();
}

/// InputError "<key>: <what>" with the value, the limit and the fix, unless `ok`.
void check(bool ok, const std::string& key, const std::string& what, const std::string& value,
           const std::string& limit, const std::string& fix)
{
    if (!ok)
        throw InputError("key '" + key + "' " + what, value, limit, fix);
}

} // namespace

void Study::validate() const
{
    check(!ship.empty(), "ship", "is empty: the study has no ship (mother vessel)", {}, {},
          "set \"ship\" to a vessel definition file");
    check(!boat.empty(), "boat", "is empty: the study has no boat (small craft)", {}, {},
          "set \"boat\" to a vessel definition file");
    check(placement.gap > 0 && placement.gap < 1000, "placement.gap_m",
          "(ship side to boat side at the waterline) is out of range",
          formatNumber(placement.gap) + " m", "0 < gap < 1000 m",
          "give the ship-to-boat distance at the waterline");
    check(std::abs(placement.longitudinalOffset) <= 1000, "placement.longitudinal_offset_m",
          "is out of range", formatNumber(placement.longitudinalOffset) + " m",
          "|offset| <= 1000 m", "give the boat's x minus the crane tip's x in metres");
    check(std::abs(placement.yaw) <= degToRad(360), "placement.yaw_deg", "is out of range",
          formatNumber(radToDeg(placement.yaw)) + " deg", "-360 .. 360 deg",
          "give the boat's heading relative to the ship in degrees");
    check(crane.starboard || crane.port, "crane.sides", "lists no side: the crane serves none", {},
          "starboard and/or port", "list the sides in crane.sides");
    check(crane.outreachMin >= 0 && crane.outreachMax > crane.outreachMin, "crane.outreach_m",
          "is an impossible outreach",
          formatNumber(crane.outreachMin) + " .. " + formatNumber(crane.outreachMax) + " m",
          "0 <= min < max", "give [min, max] horizontal reach from the slewing axis in metres");
    check(!crane.tipHeight || (*crane.tipHeight > -50 && *crane.tipHeight < 200),
          "crane.tip_height_m", "is out of range",
          formatNumber(crane.tipHeight.value_or(0.0)) + " m", "-50 .. 200 m",
          "give the tip's height above the calm waterline in metres");
    check(rho >= kRhoMin && rho <= kRhoMax, "environment.rho_kg_m3",
          "(water density) is out of range", formatNumber(rho) + " kg/m³",
          formatNumber(kRhoMin) + " .. " + formatNumber(kRhoMax) + " kg/m³",
          "use 1025 for sea water, 1000 for fresh water");
    check(g >= kGravityMin && g <= kGravityMax, "environment.g_m_s2", "(gravity) is out of range",
          formatNumber(g) + " m/s²",
          formatNumber(kGravityMin) + " .. " + formatNumber(kGravityMax) + " m/s²",
          "use 9.80665 m/s²");
    check(std::isinf(depth) ? depth > 0 : depth > 0 && depth <= 1e4, "environment.depth_m",
          "(water depth) is out of range", formatNumber(depth) + " m", "0 < h <= 10000 m",
          "give the water depth in metres, or leave it out for deep water");
    check(sea.hs > 0 && sea.hs < 30, "sea.hs_m", "(significant wave height) is out of range",
          formatNumber(sea.hs) + " m", "0 < Hs < 30 m", "give Hs in metres");
    check(sea.tp > 0.5 && sea.tp < 40, "sea.tp_s", "(peak period) is out of range",
          formatNumber(sea.tp) + " s", "0.5 < Tp < 40 s", "give Tp in seconds");
    check(sea.spectrum == "jonswap" || sea.spectrum == "bretschneider", "sea.spectrum",
          "is not a known spectrum", sea.spectrum, "jonswap or bretschneider",
          "choose one of the two");
    check(sea.gamma >= 1 && sea.gamma <= 10, "sea.gamma", "(JONSWAP γ) is out of range",
          formatNumber(sea.gamma), "1 <= γ <= 10", "use 3.3 for a standard JONSWAP");
    check(sea.spreadingS >= 0 && sea.spreadingS <= 100, "sea.spreading_s",
          "(spreading exponent) is out of range", formatNumber(sea.spreadingS),
          "0 (long-crested) .. 100", "use 0 or a cos^2s exponent such as 1 or 2");
    check(!speeds.empty(), "speeds_kn", "is missing or empty: the study has no speeds", {}, {},
          "give speeds_kn");
    check(!headings.empty(), "headings_deg", "is missing or empty: the study has no headings", {},
          {}, "give headings_deg");
    check(omegas.size() >= 3, "omega_rad_s", "needs at least 3 wave frequencies",
          std::to_string(omegas.size()), ">= 3", "give omega_rad_s");
    const double cases = static_cast<double>(speeds.size()) * static_cast<double>(headings.size()) *
                         static_cast<double>(omegas.size());
    check(cases <= 1e6, "speeds_kn × headings_deg × omega_rad_s", "are too many motion cases",
          formatNumber(cases), "at most 1e6", "give fewer speeds, headings or frequencies");
    for (std::size_t i = 0; i < speeds.size(); ++i)
        check(speeds[i] >= 0 && speeds[i] <= knotsToMs(60), "speeds_kn[" + std::to_string(i) + "]",
              "(ship speed) is out of range", formatNumber(msToKnots(speeds[i])) + " kn",
              "0 .. 60 kn", "fix speeds_kn");
    for (std::size_t i = 0; i < headings.size(); ++i)
        check(std::abs(headings[i]) <= degToRad(720), "headings_deg[" + std::to_string(i) + "]",
              "is out of range", formatNumber(radToDeg(headings[i])) + " deg", "-720 .. 720 deg",
              "give relative sea directions in degrees (0 following, 180 head seas)");
    for (std::size_t i = 0; i < omegas.size(); ++i) {
        const std::string key = "omega_rad_s[" + std::to_string(i) + "]";
        check(omegas[i] >= kOmegaMin && omegas[i] < kOmegaMax, key,
              "(wave frequency) is out of range", formatNumber(omegas[i]) + " rad/s",
              formatNumber(kOmegaMin) + " <= ω < " + formatNumber(kOmegaMax) + " rad/s",
              "fix omega_rad_s");
        if (i > 0)
            check(omegas[i] > omegas[i - 1], key, "must increase (be larger than the one before)",
                  formatNumber(omegas[i]), "> " + formatNumber(omegas[i - 1]),
                  "sort omega_rad_s and remove repeated values");
    }
    check(statistic == "significant" || statistic == "rms", "statistic", "is not known", statistic,
          "significant or rms", "choose one of the two");
    check(hydro.omegaEMax > 0.2 && hydro.omegaEMax <= 10, "hydro.omega_e_max_rad_s",
          "(highest encounter frequency) is out of range", formatNumber(hydro.omegaEMax),
          "0.2 .. 10 rad/s", "fix hydro.omega_e_max_rad_s");
    check(hydro.omegaEStep > 0.005 && hydro.omegaEStep <= 1, "hydro.omega_e_step_rad_s",
          "(encounter frequency step) is out of range", formatNumber(hydro.omegaEStep),
          "0.005 .. 1 rad/s", "fix hydro.omega_e_step_rad_s");
    check(std::isfinite(hydro.gapDamping) && hydro.gapDamping >= 0 && hydro.gapDamping <= 1,
          "hydro.gap_damping", "is out of range", formatNumber(hydro.gapDamping),
          "0 (off) .. 1, typically 0.01 .. 0.1", "fix hydro.gap_damping");
    for (const auto& [name, value] : limits)
        check(std::isfinite(value) && value > 0 && value < 1e6, "limits." + name,
              "must be a positive limit", formatNumber(value), "0 < limit < 1e6",
              "remove the limit or give a positive value in the parameter's unit");
}

Study studyFromJson(const std::string& text, const fs::path& file)
{
    const std::string src = file.string();
    const json doc = parseStrictJson(text, src);
    JsonReader r(doc, src, kHelp);
    r.requireFormat("davit-study", 1, true);
    Study s;
    s.file = file;
    s.name = r.string("name", file.stem().string());
    s.ship = vesselPath(r, "ship", file);
    s.boat = vesselPath(r, "boat", file);
    readPlacement(r, s);
    readCrane(r, s);
    if (auto e = r.optionalObject("environment")) {
        s.rho = e->number("rho_kg_m3", s.rho);
        s.g = e->number("g_m_s2", s.g);
        s.depth = e->number("depth_m", s.depth);
        e->finish();
    }
    readSea(r, s);
    if (r.has("speeds_kn"))
        for (double kn : grid(r, "speeds_kn"))
            s.speeds.push_back(knotsToMs(kn));
    if (r.has("headings_deg"))
        for (double deg : grid(r, "headings_deg"))
            s.headings.push_back(degToRad(deg));
    if (r.has("omega_rad_s"))
        s.omegas = grid(r, "omega_rad_s");
    s.statistic = choice(r, "statistic", s.statistic, {"significant", "rms"});
    readLimits(r, s);
    readHydro(r, s);
    // Owned by the application (ui/study_document.h: hulls imported into the study); core only
    // checks its type, so that the CLI reads the file the GUI saved.
    if (r.has("imported_hulls") && !r.raw("imported_hulls").is_array())
        r.fail("imported_hulls", "must be a list [ ... ] of imported hulls",
               describeJson(r.raw("imported_hulls")), {}, "remove it or save the study again");
    r.finish();
    try {
        s.validate();
    } catch (const InputError& e) {
        throw FileError(src, 0, e.problem(), e.value(), e.limit(), e.fix());
    }
    return s;
}

Study readStudy(const fs::path& path)
{
    const std::string text = readInputFile(path, "study file", kJsonFileLimit);
    return studyFromJson(text, fs::absolute(path));
}

namespace {
std::string relativePath(const fs::path& p, const fs::path& base)
{
    if (base.empty() || p.empty())
        return p.string();
    std::error_code ec;
    const fs::path rel = fs::relative(p, base, ec);
    return ec || rel.empty() ? p.string() : rel.generic_string();
}

std::vector<double> rounded(const std::vector<double>& v, double scale)
{
    std::vector<double> out;
    for (double x : v) {
        const double y = x * scale;
        const double r = std::round(y * 1e9) / 1e9; // drop conversion noise (e.g. 14.999999999)
        out.push_back(r);
    }
    return out;
}
} // namespace

std::string studyToJson(const Study& s, const fs::path& relativeTo)
{
    json j;
    j["format"] = "davit-study";
    j["version"] = 1;
    j["name"] = s.name;
    j["ship"] = relativePath(s.ship, relativeTo);
    j["boat"] = relativePath(s.boat, relativeTo);
    j["placement"] = {{"side", s.placement.side == BoatSide::Port ? "port" : "starboard"},
                      {"gap_m", s.placement.gap},
                      {"longitudinal_offset_m", s.placement.longitudinalOffset},
                      {"yaw_deg", radToDeg(s.placement.yaw)}};
    j["crane"] = craneToJson(s.crane);
    j["environment"] = {{"rho_kg_m3", s.rho}, {"g_m_s2", s.g}};
    if (std::isfinite(s.depth))
        j["environment"]["depth_m"] = s.depth;
    j["sea"] = {{"name", s.sea.name},   {"spectrum", s.sea.spectrum},
                {"hs_m", s.sea.hs},     {"tp_s", s.sea.tp},
                {"gamma", s.sea.gamma}, {"spreading_s", s.sea.spreadingS}};
    j["speeds_kn"] = rounded(s.speeds, 1.0 / kKnot);
    j["headings_deg"] = rounded(s.headings, 180.0 / kPi);
    j["omega_rad_s"] = s.omegas;
    j["statistic"] = s.statistic;
    j["limits"] = json::object();
    for (const auto& [k, v] : s.limits)
        j["limits"][k] = v;
    j["hydro"] = {{"lids", s.hydro.lids},
                  {"omega_e_max_rad_s", s.hydro.omegaEMax},
                  {"omega_e_step_rad_s", s.hydro.omegaEStep}};
    if (s.hydro.gapDamping != 0.0)
        j["hydro"]["gap_damping"] = s.hydro.gapDamping;
    return j.dump(2) + "\n";
}

void writeStudy(const Study& study, const fs::path& path)
{
    study.validate();
    const fs::path abs = fs::absolute(path);
    writeFileAtomically(abs, studyToJson(study, abs.parent_path()));
}

fs::path demoStudyPath()
{
    return resourceDir() / "demo" / "demo.davit";
}

} // namespace davit
