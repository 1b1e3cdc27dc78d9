#include "study/study.h"

#include "base/error.h"
#include "base/paths.h"
#include "base/units.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace davit {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& key, const std::string& why)
{
    throw FileError(file.string(), 0, "study key '" + key + "': " + why,
                    "fix the study file (see docs/cli.md, study format)");
}

double number(const json& j, const char* key, double fallback, const fs::path& file,
              const std::string& ctx)
{
    if (!j.contains(key))
        return fallback;
    const json& v = j.at(key);
    if (!v.is_number())
        fail(file, ctx + key, "expected a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d))
        fail(file, ctx + key, "not a finite number");
    return d;
}

/// A list of numbers, or {"from": a, "to": b, "step": s} (inclusive of b within 1e-9 s).
std::vector<double> grid(const json& j, const std::string& key, const fs::path& file)
{
    std::vector<double> out;
    if (j.is_array()) {
        for (const auto& v : j) {
            if (!v.is_number())
                fail(file, key, "list entries must be numbers, got " + v.dump());
            out.push_back(v.get<double>());
        }
        return out;
    }
    if (j.is_object()) {
        const double a = number(j, "from", NAN, file, key + ".");
        const double b = number(j, "to", NAN, file, key + ".");
        const double s = number(j, "step", NAN, file, key + ".");
        if (std::isnan(a) || std::isnan(b) || std::isnan(s))
            fail(file, key, "a range needs from, to and step");
        if (s <= 0 || b < a)
            fail(file, key, "a range needs step > 0 and to >= from");
        const long n = std::lround(std::floor((b - a) / s + 1e-9)) + 1;
        if (n > 100000)
            fail(file, key, "more than 100000 values");
        for (long i = 0; i < n; ++i)
            out.push_back(a + static_cast<double>(i) * s);
        return out;
    }
    fail(file, key, "expected a list of numbers or {from, to, step}");
}

std::string str(const json& j, const char* key, const std::string& fallback, const fs::path& file,
                const std::string& ctx)
{
    if (!j.contains(key))
        return fallback;
    if (!j.at(key).is_string())
        fail(file, ctx + key, "expected a string");
    return j.at(key).get<std::string>();
}

/// A JSON array of exactly n numbers.
std::vector<double> numbers(const json& j, const char* key, std::size_t n, const fs::path& file,
                            const std::string& ctx)
{
    const json& v = j.at(key);
    if (!v.is_array() || v.size() != n)
        fail(file, ctx + key, "expected " + std::to_string(n) + " numbers, got " + v.dump());
    std::vector<double> out;
    for (const auto& x : v) {
        if (!x.is_number() || !std::isfinite(x.get<double>()))
            fail(file, ctx + key, "expected finite numbers, got " + v.dump());
        out.push_back(x.get<double>());
    }
    return out;
}

CraneSpec craneFromJson(const json& c, const fs::path& file)
{
    if (!c.is_object())
        fail(file, "crane", "expected an object");
    CraneSpec k;
    if (c.contains("sides")) {
        const json& sides = c.at("sides");
        if (!sides.is_array() || sides.empty())
            fail(file, "crane.sides", "expected a list of \"starboard\" and/or \"port\"");
        k.starboard = k.port = false;
        for (const auto& v : sides) {
            const std::string side = v.is_string() ? v.get<std::string>() : v.dump();
            if (side == "starboard")
                k.starboard = true;
            else if (side == "port")
                k.port = true;
            else
                fail(file, "crane.sides", "expected \"starboard\" or \"port\", got " + side);
        }
    }
    if (c.contains("pedestal_m")) {
        const auto v = numbers(c, "pedestal_m", 3, file, "crane.");
        k.pedestal = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (c.contains("outreach_m")) {
        // [min, max], max null for no upper limit.
        const json& o = c.at("outreach_m");
        const bool open = o.is_array() && o.size() == 2 && o[1].is_null();
        const auto v = open ? numbers(json{{"outreach_m", json::array({o[0]})}}, "outreach_m", 1,
                                      file, "crane.")
                            : numbers(c, "outreach_m", 2, file, "crane.");
        k.outreachMin = v[0];
        k.outreachMax = open ? std::numeric_limits<double>::infinity() : v[1];
    }
    if (c.contains("tip_height_m"))
        k.tipHeight = number(c, "tip_height_m", 0.0, file, "crane.");
    if (c.contains("tip_m")) {
        const auto v = numbers(c, "tip_m", 3, file, "crane.");
        k.pinnedTip = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    return k;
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

fs::path resolve(const fs::path& p, const fs::path& studyFile)
{
    if (p.empty() || p.is_absolute())
        return p;
    return fs::weakly_canonical(studyFile.parent_path() / p);
}

} // namespace

void Study::validate() const
{
    DAVIT_REQUIRE(!ship.empty(), "the study has no ship (mother vessel)", {}, {},
                  "set \"ship\" to a vessel definition file");
    DAVIT_REQUIRE(!boat.empty(), "the study has no boat (small craft)", {}, {},
                  "set \"boat\" to a vessel definition file");
    DAVIT_REQUIRE(placement.gap > 0 && placement.gap < 1000, "the boat gap must be positive",
                  std::to_string(placement.gap) + " m", "0 < gap < 1000 m",
                  "give the ship-to-boat distance at the waterline");
    DAVIT_REQUIRE(crane.starboard || crane.port, "the crane serves no side", {},
                  "starboard and/or port", "list the sides in crane.sides");
    DAVIT_REQUIRE(crane.outreachMin >= 0 && crane.outreachMax > crane.outreachMin,
                  "impossible crane outreach",
                  std::to_string(crane.outreachMin) + " .. " + std::to_string(crane.outreachMax) +
                      " m",
                  "0 <= min < max", "fix crane.outreach_m");
    DAVIT_REQUIRE(!crane.tipHeight || (*crane.tipHeight > -50 && *crane.tipHeight < 200),
                  "crane tip height out of range",
                  std::to_string(crane.tipHeight.value_or(0.0)) + " m", "-50 .. 200 m",
                  "fix crane.tip_height_m (m above the calm waterline)");
    DAVIT_REQUIRE(rho > 0 && rho < 5000, "water density out of range", std::to_string(rho),
                  "0 < ρ < 5000 kg/m³", "use 1025 for sea water");
    DAVIT_REQUIRE(g > 0 && g < 100, "gravity out of range", std::to_string(g), "0 < g < 100",
                  "use 9.80665 m/s²");
    DAVIT_REQUIRE(sea.hs > 0 && sea.hs < 30, "significant wave height out of range",
                  std::to_string(sea.hs) + " m", "0 < Hs < 30 m", "give Hs in metres");
    DAVIT_REQUIRE(sea.tp > 0.5 && sea.tp < 40, "peak period out of range",
                  std::to_string(sea.tp) + " s", "0.5 < Tp < 40 s", "give Tp in seconds");
    DAVIT_REQUIRE(sea.spectrum == "jonswap" || sea.spectrum == "bretschneider", "unknown spectrum",
                  sea.spectrum, "jonswap or bretschneider", "choose one of the two");
    DAVIT_REQUIRE(sea.gamma >= 1 && sea.gamma <= 10, "JONSWAP γ out of range",
                  std::to_string(sea.gamma), "1 <= γ <= 10", "use 3.3 for a standard JONSWAP");
    DAVIT_REQUIRE(sea.spreadingS >= 0 && sea.spreadingS <= 100, "spreading exponent out of range",
                  std::to_string(sea.spreadingS), "0 (long-crested) .. 100",
                  "use 0 or a cos^2s exponent such as 1 or 2");
    DAVIT_REQUIRE(!speeds.empty(), "the study has no speeds", {}, {}, "give speeds_kn");
    DAVIT_REQUIRE(!headings.empty(), "the study has no headings", {}, {}, "give headings_deg");
    DAVIT_REQUIRE(omegas.size() >= 3, "the study needs at least 3 wave frequencies",
                  std::to_string(omegas.size()), ">= 3", "give omega_rad_s");
    for (double u : speeds)
        DAVIT_REQUIRE(u >= 0 && u < knotsToMs(60), "ship speed out of range",
                      std::to_string(msToKnots(u)) + " kn", "0..60 kn", "fix speeds_kn");
    for (std::size_t i = 0; i < omegas.size(); ++i) {
        DAVIT_REQUIRE(omegas[i] > 0 && omegas[i] < 20, "wave frequency out of range",
                      std::to_string(omegas[i]) + " rad/s", "0 < ω < 20 rad/s", "fix omega_rad_s");
        if (i > 0)
            DAVIT_REQUIRE(omegas[i] > omegas[i - 1], "wave frequencies must increase",
                          std::to_string(omegas[i]), "> " + std::to_string(omegas[i - 1]),
                          "sort omega_rad_s");
    }
    DAVIT_REQUIRE(statistic == "significant" || statistic == "rms", "unknown statistic", statistic,
                  "significant or rms", "choose one of the two");
    DAVIT_REQUIRE(hydro.omegaEMax > 0.2 && hydro.omegaEMax <= 10,
                  "highest encounter frequency out of range", std::to_string(hydro.omegaEMax),
                  "0.2 .. 10 rad/s", "fix hydro.omega_e_max_rad_s");
    DAVIT_REQUIRE(hydro.omegaEStep > 0.005 && hydro.omegaEStep <= 1,
                  "encounter frequency step out of range", std::to_string(hydro.omegaEStep),
                  "0.005 .. 1 rad/s", "fix hydro.omega_e_step_rad_s");
    DAVIT_REQUIRE(std::isfinite(hydro.gapDamping) && hydro.gapDamping >= 0 && hydro.gapDamping <= 1,
                  "gap damping out of range", std::to_string(hydro.gapDamping),
                  "0 (off) .. 1, typically 0.01 .. 0.1", "fix hydro.gap_damping");
    for (const auto& [name, value] : limits)
        DAVIT_REQUIRE(std::isfinite(value) && value > 0, "limit must be positive",
                      name + " = " + std::to_string(value), "> 0",
                      "remove the limit or give a positive value");
}

Study studyFromJson(const std::string& text, const fs::path& file)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        throw FileError(file.string(), 0, std::string("not valid JSON: ") + e.what(),
                        "fix the JSON syntax of the study file");
    }
    if (!j.is_object())
        fail(file, "(top level)", "expected a JSON object");
    if (j.value("format", std::string()) != "davit-study")
        fail(file, "format", "expected \"davit-study\" (is this a Davit study file?)");
    if (j.value("version", 0) != 1)
        fail(file, "version", "this Davit reads version 1 study files");

    Study s;
    s.file = file;
    s.name = str(j, "name", file.stem().string(), file, "");
    s.ship = resolve(str(j, "ship", "", file, ""), file);
    s.boat = resolve(str(j, "boat", "", file, ""), file);
    if (j.contains("placement")) {
        const json& p = j.at("placement");
        const std::string side = str(p, "side", "starboard", file, "placement.");
        if (side != "starboard" && side != "port")
            fail(file, "placement.side",
                 "expected \"starboard\" or \"port\", got \"" + side + "\"");
        s.placement.side = side == "port" ? BoatSide::Port : BoatSide::Starboard;
        s.placement.gap = number(p, "gap_m", s.placement.gap, file, "placement.");
        s.placement.longitudinalOffset =
            number(p, "longitudinal_offset_m", 0.0, file, "placement.");
        s.placement.yaw = degToRad(number(p, "yaw_deg", 0.0, file, "placement."));
    }
    if (j.contains("crane"))
        s.crane = craneFromJson(j.at("crane"), file);
    if (j.contains("environment")) {
        const json& e = j.at("environment");
        s.rho = number(e, "rho_kg_m3", s.rho, file, "environment.");
        s.g = number(e, "g_m_s2", s.g, file, "environment.");
    }
    if (j.contains("sea")) {
        const json& e = j.at("sea");
        s.sea.name = str(e, "name", s.sea.name, file, "sea.");
        s.sea.spectrum = str(e, "spectrum", s.sea.spectrum, file, "sea.");
        s.sea.hs = number(e, "hs_m", s.sea.hs, file, "sea.");
        s.sea.tp = number(e, "tp_s", s.sea.tp, file, "sea.");
        s.sea.gamma = number(e, "gamma", s.sea.gamma, file, "sea.");
        s.sea.spreadingS = number(e, "spreading_s", 0.0, file, "sea.");
    }
    if (j.contains("speeds_kn"))
        for (double kn : grid(j.at("speeds_kn"), "speeds_kn", file))
            s.speeds.push_back(knotsToMs(kn));
    if (j.contains("headings_deg"))
        for (double deg : grid(j.at("headings_deg"), "headings_deg", file))
            s.headings.push_back(degToRad(deg));
    if (j.contains("omega_rad_s"))
        s.omegas = grid(j.at("omega_rad_s"), "omega_rad_s", file);
    s.statistic = str(j, "statistic", s.statistic, file, "");
    if (j.contains("limits")) {
        if (!j.at("limits").is_object())
            fail(file, "limits", "expected an object of parameter: value");
        for (const auto& [k, v] : j.at("limits").items()) {
            if (!v.is_number())
                fail(file, "limits." + k, "expected a number");
            s.limits[k] = v.get<double>();
        }
    }
    if (j.contains("hydro")) {
        const json& h = j.at("hydro");
        if (h.contains("lids")) {
            if (!h.at("lids").is_boolean())
                fail(file, "hydro.lids", "expected true or false");
            s.hydro.lids = h.at("lids").get<bool>();
        }
        s.hydro.omegaEMax = number(h, "omega_e_max_rad_s", s.hydro.omegaEMax, file, "hydro.");
        s.hydro.omegaEStep = number(h, "omega_e_step_rad_s", s.hydro.omegaEStep, file, "hydro.");
        s.hydro.gapDamping = number(h, "gap_damping", s.hydro.gapDamping, file, "hydro.");
    }
    try {
        s.validate();
    } catch (const InputError& e) {
        throw FileError(file.string(), 0, e.what(), "fix the study file");
    }
    return s;
}

Study readStudy(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw FileError(path.string(), 0, "cannot open the study file",
                        "check the path and permissions");
    std::ostringstream ss;
    ss << in.rdbuf();
    return studyFromJson(ss.str(), fs::absolute(path));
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
    const std::string text = studyToJson(study, abs.parent_path());
    const fs::path tmp = abs.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw FileError(abs.string(), 0, "cannot write the study file",
                            "check the folder exists and is writable");
        out << text;
        out.close();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw FileError(abs.string(), 0, "writing the study file failed",
                            "check free disk space");
        }
    }
    std::error_code ec;
    fs::rename(tmp, abs, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw FileError(abs.string(), 0, "could not replace the study file: " + ec.message(),
                        "check permissions");
    }
}

fs::path demoStudyPath()
{
    return resourceDir() / "demo" / "demo.davit";
}

} // namespace davit
