// davit-cli hydro: the panel method from the command line, for one body or several bodies with
// full interaction. Writes the files of hydro/io/hydro_files.h into --out.

#include "cli/cli.h"

#include "base/error.h"
#include "base/log.h"
#include "base/text.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "hydro/io/hydro_files.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "mesh/mesh_io.h"
#include "mesh/waterline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

using namespace davit;

namespace {

const char* kUsage =
    "Usage: davit-cli hydro MESH [BODY OPTIONS] [MESH [BODY OPTIONS] ...] --omega LIST|a:b:n\n"
    "                        [--headings DEGLIST] [--no-lid] [--no-symmetry] [--no-limits]\n"
    "                        [--rho R] [--g G] [--depth H] [--gap-damping EPS [--gap-width W]\n"
    "                        [--gap-panel-size H]] --out DIR [--quiet]\n"
    "\n"
    "Radiation and diffraction of one or more floating bodies at zero speed in deep water or\n"
    "over a flat sea floor (--depth; panel method, e^{i omega t}, conventions of\n"
    "docs/conventions). Several bodies are solved\n"
    "together with full interaction; modes i, j = 1..6N (body 1: 1-6, body 2: 7-12, ...), each\n"
    "body's modes about its own reference point, along the study axes.\n"
    "\n"
    "MESH   a hull file (.gdf, .dat NEMOH, .stl) in body axes (x forward, y port, z up, origin\n"
    "       at the reference point; z = 0 is the waterline unless --draft is given), clipped at\n"
    "       z = 0 and closed by a lid; or a generator NAME[:key=value,...] (lengths in m):\n"
    "         hemisphere[:radius=5]                     draft = radius\n"
    "         cylinder[:radius=5,freeboard=2]           --draft default 10\n"
    "         box[:length=10,beam=10,freeboard=2]       --draft default 5\n"
    "         wigley[:length=100,beam=10,freeboard=3]   --draft default 6.25 (Wigley I)\n"
    "         s175                                      --draft default 9.5 (from the baseline)\n"
    "         frigate | rhib                            the demo hulls at their displacement\n"
    "BODY OPTIONS (apply to the MESH they follow):\n"
    "  --at x,y,z[,yawDeg]  reference point in the study frame (m) and yaw (deg, about +z);\n"
    "                       default 0,0,0,0 for the first body, required for the others\n"
    "  --draft T            draft (m): of a generator, or, for a hull file, the height of the\n"
    "                       waterline above the hull's lowest point\n"
    "  --panels N           about N wet panels for a generator (default: the generator's own,\n"
    "                       600 to 1500)\n"
    "  --lid FILE           the waterplane lid of a hull file as a separate mesh file, in the\n"
    "                       hull file's axes (moved with it by --draft); a hull file whose\n"
    "                       panels on z = 0 inside the waterline form a lid is used with that\n"
    "                       lid (said on stderr); otherwise Davit paves its own\n"
    "OPTIONS:\n"
    "  --omega LIST|a:b:n   wave frequencies, rad/s, > 0 (e.g. 0.2:2.0:37)\n"
    "  --headings DEGLIST   wave headings mu, deg, direction the waves travel (0 following,\n"
    "                       90 travelling to port, 180 head seas); default 0:180:5\n"
    "  --no-lid             no waterplane lids (irregular frequencies appear); refused for a\n"
    "                       hull file that contains a lid\n"
    "  --no-symmetry        do not exploit mirror symmetry\n"
    "  --no-limits          do not compute A(0) and A(inf)\n"
    "  --rho R --g G        water density (kg/m^3, default 1025) and gravity (m/s^2, 9.80665)\n"
    "  --depth H            water depth (m): sea floor at z = -H below the calm waterline\n"
    "                       (finite-depth Green function and dispersion k tanh kH = omega^2/g);\n"
    "                       default: deep water. No panel may reach below the floor\n"
    "  --gap-damping EPS    damping lid on the free surface between the hulls (two or more\n"
    "                       bodies): there dphi/dz = K(1 - i EPS) phi, which dissipates the\n"
    "                       unrealistic gap resonance of potential flow; 0 = off (default),\n"
    "                       typical 0.01..0.1, at most 1\n"
    "  --gap-width W        largest local gap width (m) the damping lid covers (default: the\n"
    "                       smaller waterplane's extent across the gap)\n"
    "  --gap-panel-size H   damping-lid panel size (m; default: the smaller median waterline\n"
    "                       edge of the pair)\n"
    "  --out DIR            output folder: added_mass.csv, damping.csv, excitation.csv,\n"
    "                       hydrostatics.csv, davit.1/.3/.hst (WAMIT, ULEN = 1), run.json\n"
    "\n"
    "Examples:\n"
    "  davit-cli hydro hemisphere --panels 1000 --omega 0.2:2.0:19 --out hemi\n"
    "  davit-cli hydro frigate rhib --at 0,-9.0,0 --omega 0.3:2.5:45 --headings 180,135 "
    "--out pair";

struct BodySpec {
    std::string mesh;              ///< file path or generator text as given
    std::optional<std::string> at; ///< "x,y,z[,yaw]"
    std::optional<double> draft;
    std::optional<int> panels;
    std::optional<std::string> lid; ///< separate lid mesh file (hull file's axes)
};

std::string joinArgs(const std::vector<std::string>& tokens)
{
    std::string s = "davit-cli hydro";
    for (const auto& t : tokens)
        s += " " + t;
    return s;
}

/// A body option's number: not a number is a usage error, not finite or out of range an
/// input error naming the option.
double bodyNumber(const std::string& option, const std::string& text, const cli::Range& range)
{
    char* end = nullptr;
    const double d = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || std::isspace(static_cast<unsigned char>(text[0])))
        throw cli::UsageError("option " + option + " needs a number, got '" + printable(text) +
                              "'");
    cli::checkRange("option " + option, d, range);
    return d;
}

/// Splits the tokens into global options (taken out of `args`) and the bodies with their
/// options, in the order given.
std::vector<BodySpec> parseBodies(std::vector<std::string>& tokens)
{
    std::vector<BodySpec> bodies;
    for (std::size_t k = 0; k < tokens.size(); ++k) {
        const std::string& t = tokens[k];
        const auto value = [&](const std::string& name) -> std::string {
            if (k + 1 >= tokens.size())
                throw cli::UsageError("option " + name + " needs a value");
            return tokens[++k];
        };
        const auto bodyOption = [&](const std::string& name) -> BodySpec& {
            if (bodies.empty())
                throw cli::UsageError(name + " must follow the MESH it applies to");
            return bodies.back();
        };
        std::string name = t, inlineValue;
        bool hasInline = false;
        if (t.rfind("--", 0) == 0 && t.find('=') != std::string::npos) {
            name = t.substr(0, t.find('='));
            inlineValue = t.substr(t.find('=') + 1);
            hasInline = true;
        }
        const auto get = [&](const std::string& n) { return hasInline ? inlineValue : value(n); };
        if (name == "--at") {
            auto& b = bodyOption(name);
            if (b.at)
                throw cli::UsageError("--at given twice for " + b.mesh);
            b.at = get(name);
        } else if (name == "--draft") {
            auto& b = bodyOption(name);
            b.draft = bodyNumber("--draft", get(name), cli::kLengthRange);
        } else if (name == "--lid") {
            auto& b = bodyOption(name);
            if (b.lid)
                throw cli::UsageError("--lid given twice for " + b.mesh);
            b.lid = get(name);
        } else if (name == "--panels") {
            auto& b = bodyOption(name);
            const std::string v = get(name);
            char* end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            if (v.empty() || *end != '\0')
                throw cli::UsageError("option --panels needs a whole number, got '" + printable(v) +
                                      "'");
            cli::checkRange("option --panels", static_cast<double>(n), cli::kPanelsRange);
            b.panels = static_cast<int>(n);
        } else if (t.size() > 1 && t[0] == '-' && !std::isdigit(static_cast<unsigned char>(t[1]))) {
            throw cli::UsageError("unknown option " + t);
        } else {
            bodies.push_back(BodySpec{t, std::nullopt, std::nullopt, std::nullopt, std::nullopt});
        }
    }
    if (bodies.empty())
        throw cli::UsageError("no MESH given");
    return bodies;
}

/// "x,y,z[,yawDeg]" -> position (m) and yaw (rad).
std::pair<Eigen::Vector3d, double> parsePlacement(const std::string& text)
{
    const std::vector<double> v = cli::parseNumberList(text, "--at", &cli::kPositionRange);
    if (v.size() != 3 && v.size() != 4)
        throw cli::UsageError("--at '" + printable(text) + "': give x,y,z or x,y,z,yawDeg");
    DAVIT_REQUIRE(std::abs(v[2]) < 1e3, "--at z is unreasonable", printable(text), "|z| < 1000 m",
                  "the reference point lies on the calm waterline: use z = 0");
    if (v.size() == 4)
        cli::checkRange("--at yaw", v[3], cli::kHeadingRange);
    return {Eigen::Vector3d(v[0], v[1], v[2]), v.size() == 4 ? degToRad(v[3]) : 0.0};
}

/// "name:key=value,key=value" -> name and the numeric parameters.
std::pair<std::string, std::map<std::string, double>> parseGenerator(const std::string& text)
{
    const auto colon = text.find(':');
    std::pair<std::string, std::map<std::string, double>> g{text.substr(0, colon), {}};
    if (colon == std::string::npos)
        return g;
    std::size_t start = colon + 1;
    while (start <= text.size()) {
        auto end = text.find(',', start);
        if (end == std::string::npos)
            end = text.size();
        const std::string kv = text.substr(start, end - start);
        const auto eq = kv.find('=');
        char* stop = nullptr;
        const double v = eq == std::string::npos ? 0.0 : std::strtod(kv.c_str() + eq + 1, &stop);
        if (eq == std::string::npos || eq + 1 >= kv.size() || *stop != '\0' || !std::isfinite(v))
            throw InputError("generator parameter '" + printable(kv) + "' of '" + printable(text) +
                                 "' is not key=number",
                             {}, {}, "write e.g. box:length=12,beam=4");
        g.second[kv.substr(0, eq)] = v;
        start = end + 1;
    }
    return g;
}

const std::vector<std::string> kGenerators = {"hemisphere", "cylinder", "box", "wigley",
                                              "s175",       "frigate",  "rhib"};

/// The closed hull of a generator (body axes, waterline at z = 0).
PanelMesh generatorHull(const std::string& name, const std::map<std::string, double>& params,
                        const BodySpec& s, std::string& source)
{
    std::map<std::string, double> p = params;
    const auto take = [&](const std::string& key, double fallback) {
        const auto it = p.find(key);
        const double v = it == p.end() ? fallback : it->second;
        if (it != p.end())
            p.erase(it);
        cli::checkRange(name + " parameter " + key, v, cli::kLengthRange);
        return v;
    };
    const auto noDraft = [&](const char* why) {
        DAVIT_REQUIRE(!s.draft, "--draft does not apply to " + name, formatNumber(*s.draft), {},
                      why);
    };
    DAVIT_REQUIRE(!s.lid, "--lid applies to hull files only", name, {},
                  "generators get Davit's own lid; drop --lid");
    const int panels = s.panels.value_or(0);
    const auto n = [&](int fallback) { return panels > 0 ? panels : fallback; };
    PanelMesh hull;
    char buf[200];
    if (name == "hemisphere") {
        noDraft("a hemisphere's draft is its radius: use hemisphere:radius=R");
        const double r = take("radius", 5.0);
        hull = makeHemisphere(r, n(800));
        std::snprintf(buf, sizeof buf, "hemisphere radius %g m", r);
    } else if (name == "cylinder") {
        const double r = take("radius", 5.0), f = take("freeboard", 2.0);
        const double t = s.draft.value_or(10.0);
        hull = makeCylinder(r, t, f, n(600));
        std::snprintf(buf, sizeof buf, "cylinder radius %g m, draft %g m, freeboard %g m", r, t, f);
    } else if (name == "box") {
        const double l = take("length", 10.0), b = take("beam", 10.0), f = take("freeboard", 2.0);
        const double t = s.draft.value_or(5.0);
        hull = makeBox(l, b, t, f, n(600));
        std::snprintf(buf, sizeof buf, "box %g x %g m, draft %g m, freeboard %g m", l, b, t, f);
    } else if (name == "wigley") {
        WigleyParameters w;
        w.length = take("length", w.length);
        w.beam = take("beam", w.beam);
        w.freeboard = take("freeboard", w.freeboard);
        w.draft = s.draft.value_or(w.draft);
        hull = makeWigley(w, n(1000));
        std::snprintf(buf, sizeof buf, "Wigley I %g x %g m, draft %g m", w.length, w.beam, w.draft);
    } else if (name == "s175") {
        const double t = s.draft.value_or(9.5);
        hull = makeS175(t, n(1500));
        std::snprintf(buf, sizeof buf, "S175, draft %g m from the baseline", t);
    } else if (name == "frigate" || name == "rhib") {
        noDraft("the demo hulls float at their demo displacement");
        hull = name == "frigate" ? makeFrigate(n(1400)) : makeRhib(n(400));
        std::snprintf(buf, sizeof buf, "demo %s", name.c_str());
    }
    if (!p.empty()) {
        const std::vector<std::string> known = {"radius", "length", "beam", "freeboard"};
        const std::string near = closestName(p.begin()->first, known);
        throw InputError("unknown parameter '" + printable(p.begin()->first) + "' for generator " +
                             name + (near.empty() ? "" : " (did you mean '" + near + "'?)"),
                         {}, {}, "see davit-cli hydro --help for each generator's parameters");
    }
    source =
        std::string(buf) + ", " + std::to_string(hull.count(PanelKind::WetHull)) + " wet panels";
    if (hull.name.empty())
        hull.name = name;
    return hull;
}

/// The mesh handed to the solver: WetHull (+ Lid) panels in body axes.
PanelMesh buildBodyMesh(const BodySpec& s, bool lid, std::string& source,
                        std::vector<std::string>& warnings)
{
    const auto [name, params] = parseGenerator(s.mesh);
    const bool isGenerator =
        std::find(kGenerators.begin(), kGenerators.end(), name) != kGenerators.end();
    PanelMesh hull, lidMesh;
    HullPosition position;
    BemBodyOptions options;
    options.makeLid = lid;
    if (isGenerator) {
        hull = generatorHull(name, params, s, source);
    } else {
        DAVIT_REQUIRE(!s.panels, "--panels applies to generators only", s.mesh, {},
                      "re-mesh the hull file, or use a generator (" +
                          std::string("hemisphere, "
                                      "cylinder, box, wigley, s175, frigate, rhib)"));
        const std::filesystem::path path(s.mesh);
        std::error_code ec;
        if (!std::filesystem::exists(path, ec))
            throw InputError("'" + printable(s.mesh) + "' is neither a hull file nor a generator",
                             {}, {},
                             "give an existing .gdf/.dat/.stl file or one of hemisphere, "
                             "cylinder, box, wigley, s175, frigate, rhib");
        hull = readMesh(path);
        if (s.draft)
            position.draft = *s.draft;
        source = "file " + s.mesh + (s.draft ? ", draft " + formatNumber(*s.draft) + " m" : "");
        if (hull.name.empty())
            hull.name = path.stem().string();
        options.hullName = s.mesh;
        if (s.lid) {
            lidMesh = readMesh(*s.lid);
            options.lid = &lidMesh;
            options.lidName = *s.lid;
        }
    }
    BemBody b = prepareBodyForBem(hull, position, options);
    for (const auto& w : b.warnings)
        warnings.push_back(s.mesh + ": " + w);
    for (const auto& n : b.notes)
        std::fprintf(stderr, "note: %s\n", n.c_str());
    if (b.lidSource != LidSource::Generated)
        source += std::string(", lid ") + toString(b.lidSource);
    PanelMesh mesh = std::move(b.mesh);
    DAVIT_REQUIRE(mesh.count(PanelKind::WetHull) > 0, "the hull has no wet panels", s.mesh, {},
                  "check --draft: the hull must reach below the waterline z = 0");
    mesh.name = hull.name;
    return mesh;
}

int runHydro(cli::Args& args)
{
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const std::vector<std::string> allTokens = args.tokens();
    const bool quiet = cli::quietRequested(args);

    const auto omegaText = args.option("--omega");
    if (!omegaText)
        throw cli::UsageError("--omega is required");
    const auto outText = args.option("--out");
    if (!outText)
        throw cli::UsageError("--out is required");
    HydroOptions options;
    options.omegas = cli::parseNumberList(*omegaText, "--omega", &cli::kOmegaRange);
    // (option() consumes the option: read it once, for the run and for run.json's settings)
    const std::string headingsText = args.option("--headings").value_or("0:180:5");
    const std::vector<double> headingsDeg =
        cli::parseNumberList(headingsText, "--headings", &cli::kHeadingRange);
    options.useLids = !args.flag("--no-lid");
    options.useSymmetry = !args.flag("--no-symmetry");
    options.computeLimits = !args.flag("--no-limits");
    options.rho = args.number("--rho", cli::kRhoRange).value_or(kRhoDefault);
    options.g = args.number("--g", cli::kGravityRange).value_or(kGravityDefault);
    const cli::Range depthRange{
        0.0, 1e4, "m", "give the water depth in metres, or leave --depth out for deep water", true};
    const cli::Range gapDampingRange{0.0, 1.0, "",
                                     "give a small value such as 0.05, or 0 for no damping lid"};
    if (const auto h = args.number("--depth", depthRange))
        options.depth = *h;
    options.gapDamping = args.number("--gap-damping", gapDampingRange).value_or(0.0);
    if (const auto w = args.number("--gap-width", cli::kLengthRange))
        options.gapWidth = *w;
    if (const auto h = args.number("--gap-panel-size", cli::kLengthRange))
        options.gapPanelSize = *h;
    for (double h : headingsDeg)
        options.headings.push_back(degToRad(h));

    std::vector<BodySpec> specs = parseBodies(args.tokens());
    std::vector<HydroBody> bodies;
    std::vector<BodyHydrostatics> hydrostatics;
    HydroRunInfo info;
    info.commandLine = joinArgs(allTokens);
    for (std::size_t b = 0; b < specs.size(); ++b) {
        const BodySpec& s = specs[b];
        if (b > 0 && !s.at)
            throw cli::UsageError("body " + std::to_string(b + 1) + " (" + s.mesh +
                                  ") needs --at x,y,z[,yawDeg]");
        HydroBody body;
        std::string source;
        body.mesh = buildBodyMesh(s, options.useLids, source, info.warnings);
        body.name = body.mesh.name.empty() ? s.mesh : body.mesh.name;
        if (s.at)
            std::tie(body.position, body.yaw) = parsePlacement(*s.at);
        const Hydrostatics h = computeHydrostatics(body.mesh);
        BodyHydrostatics bh;
        bh.name = body.name;
        bh.volume = h.volume;
        bh.centreOfBuoyancy = h.centreOfBuoyancy;
        bh.waterplaneArea = h.waterplaneArea;
        bh.centreOfFlotation = {h.waterplaneCentroid.x(), h.waterplaneCentroid.y(), 0.0};
        bh.stiffness = hydrostaticStiffness(h, MassProperties{}, options.rho, options.g);
        hydrostatics.push_back(bh);
        info.bodies.push_back({source, hydroMeshHash(body.mesh)});
        bodies.push_back(std::move(body));
    }
    info.settings = {{"omega", *omegaText},
                     {"headings_deg", headingsText},
                     {"lids", options.useLids ? "true" : "false"},
                     {"symmetry", options.useSymmetry ? "allowed" : "off"},
                     {"limits", options.computeLimits ? "true" : "false"}};
    const auto t1 = Clock::now();

    cli::TerminalFeedback feedback(quiet);
    const HydroDatabase db = solveHydro(bodies, options, feedback);
    const auto t2 = Clock::now();

    const auto seconds = [](auto a, auto b) {
        return std::chrono::duration<double>(b - a).count();
    };
    info.timings = {{"mesh_preparation", seconds(t0, t1)},
                    {"solve", seconds(t1, t2)},
                    {"solver_rankine", db.timings.rankine},
                    {"solver_limits", db.timings.limits},
                    {"solver_wave_assembly", db.timings.waveAssembly},
                    {"solver_factorisation", db.timings.factorisation},
                    {"solver_solves", db.timings.solves},
                    {"solver_total", db.timings.total}};
    info.settings.emplace_back("symmetry_used", db.symmetry);
    info.settings.emplace_back("unknowns", std::to_string(db.nUnknowns));
    if (options.gapDamping > 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.6g", db.gapDamping);
        info.settings.emplace_back("gap_damping", buf);
        info.settings.emplace_back("gap_lid_panels", std::to_string(db.nGapPanels));
    }
    const std::filesystem::path out(*outText);
    writeHydroResults(out, db, hydrostatics, info);
    for (const auto& w : info.warnings)
        logWarning(w);
    int failed = 0;
    for (const auto& f : db.frequencies)
        failed += !f.ok;
    if (!quiet)
        std::printf("%d bodies, %zu frequencies (%d failed), %zu headings in %.1f s; "
                    "A asymmetry %.2g, B asymmetry %.2g, Haskind %.2g; files in %s\n",
                    db.nBodies(), db.frequencies.size(), failed, db.headings.size(),
                    seconds(t0, Clock::now()), db.checks.addedMassAsymmetry,
                    db.checks.dampingAsymmetry, db.checks.haskindMaxRelError, out.string().c_str());
    return 0;
}

} // namespace

DAVIT_CLI_COMMAND({"hydro", "radiation/diffraction of one or more bodies (panel method)", kUsage,
                   &runHydro});
