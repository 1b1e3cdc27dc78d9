// davit-cli mesh: information, conversion and generation of hull panel meshes (core/mesh).
#include "cli/cli.h"

#include "base/error.h"
#include "base/text.h"
#include "base/units.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_io.h"
#include "mesh/waterline.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

using namespace davit;
using davit::cli::Args;
using davit::cli::UsageError;

namespace {

const char* kUsage =
    "Usage:\n"
    "  davit-cli mesh info FILE [--draft T] [--trim DEG] [--heel DEG] [--vcg Z] [--rho R]\n"
    "                           [--scale S] [--json]\n"
    "      Panel counts, extents, checks and hydrostatics about the origin. The hull is clipped\n"
    "      at the waterline: with --draft T (m) the keel is put at z = -T, otherwise the file's\n"
    "      z = 0 is the waterline. --vcg: z of the centre of gravity above the waterline (m);\n"
    "      without it GM is given for G at the centre of buoyancy (say so in 'vcg_source').\n"
    "      Positive --trim is bow down, positive --heel starboard down (degrees). Panels of the\n"
    "      file on z = 0 inside the waterline are a lid: reported, not counted as hull.\n"
    "  davit-cli mesh convert IN OUT [--scale S] [--translate X,Y,Z]\n"
    "      Formats by extension: .gdf (WAMIT), .dat (NEMOH), .stl (ASCII; .stlb: binary STL).\n"
    "  davit-cli mesh generate KIND [--radius R] [--length L] [--beam B] [--draft T]\n"
    "                           [--freeboard F] [--panels N] -o FILE\n"
    "                           [--grade H [--grade-x X] [--grade-half-length L]\n"
    "                            [--grade-depth D] [--grade-growth Q]]\n"
    "      KIND: hemisphere, cylinder, box, wigley, s175, frigate, rhib. --panels is the\n"
    "      approximate number of wet panels. frigate, rhib and s175 without options give the\n"
    "      demo and reference vessels at their design drafts.\n"
    "      Grading toward a gap (box, wigley, frigate, rhib): panels of at most H m over\n"
    "      |x - X| <= L and from the waterline down to z = -D, on both sides, growing by at most\n"
    "      Q from one to the next away from there (defaults X 0, L 7.5, D 1, Q 1.5; H 0 = none).\n"
    "      The frigate is graded by default (the demo mesh: H 0.6); --grade 0 gives it uniform.\n";

std::string jsonString(const std::string& s)
{
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            o += std::string("\\") + c;
        else if (static_cast<unsigned char>(c) < 32) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else
            o += c;
    }
    return o + "\"";
}

std::string num(double v)
{
    if (!std::isfinite(v))
        return "null";
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::string vec(const Eigen::Vector3d& v)
{
    return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

const cli::Range kScaleRange{0.0, 1e6, "",
                             "give the factor from file units to metres (0.001 for mm)", true};
const cli::Range kFreeboardRange{0.0, 1e4, "m", "give a freeboard in metres"};

int runInfo(Args& args)
{
    const bool json = args.flag("--json");
    const auto draft = args.number("--draft", cli::kLengthRange);
    const double trim = args.number("--trim", cli::kAngleRange).value_or(0.0);
    const double heel = args.number("--heel", cli::kAngleRange).value_or(0.0);
    const auto vcg = args.number("--vcg", cli::kPositionRange);
    const double rho = args.number("--rho", cli::kRhoRange).value_or(kRhoDefault);
    MeshLoadOptions lo;
    lo.scale = args.number("--scale", kScaleRange).value_or(1.0);
    const auto pos = args.finish();
    if (pos.size() != 1)
        throw UsageError("mesh info needs exactly one FILE");
    MeshFileInfo fi;
    const PanelMesh hull = readMesh(pos[0], lo, &fi);
    HullPosition hp;
    if (draft)
        hp.draft = *draft;
    hp.trimRad = degToRad(trim);
    hp.heelRad = degToRad(heel);
    const PanelMesh clipped = positionAndClip(hull, hp);
    // Lid panels found in the file (mesh/waterline.h) are reported, never checked as hull.
    const int lidPanels = clipped.count(PanelKind::Lid);
    PanelMesh m = clipped.select({PanelKind::WetHull, PanelKind::DryHull});
    DAVIT_REQUIRE(m.count(PanelKind::WetHull) > 0,
                  "'" + pos[0] + "' has no panels below the waterline", "0 wet panels", "> 0",
                  "give --draft (the waterline's height above the keel), or check the z axis");
    const MeshCheckReport rep = checkMesh(m);
    std::vector<std::string> warnings = rep.warnings();
    const Hydrostatics h = computeHydrostatics(m);
    DAVIT_REQUIRE(h.volume > 0, "the wetted surface of '" + pos[0] + "' encloses no volume",
                  formatNumber(h.volume) + " m³", "> 0",
                  "check the draft and that the hull is closed below the waterline");
    const std::string lidText =
        lidPanels > 0 ? std::to_string(lidPanels) +
                            " lid panels at z = 0 in the file: used as the lid by hydro, vessel "
                            "and run (not part of the hull)"
                      : std::string("none in the file (hydro, vessel and run pave their own)");
    const double zG = vcg ? *vcg : h.centreOfBuoyancy.z();
    const std::string vcgSource = vcg ? "given (--vcg)" : "centre of buoyancy (no --vcg given)";
    const double gm = metacentricHeightT(h, zG), gml = metacentricHeightL(h, zG);
    const auto [lo3, hi3] = m.bounds();
    if (h.closureError > 1e-6)
        warnings.push_back("the three volume integrals disagree by " + num(h.closureError * 100) +
                           " % (wetted surface not closed at the waterline?)");
    if (json) {
        std::ostringstream o;
        o << "{\n  \"file\": " << jsonString(pos[0]) << ",\n  \"panels\": " << hull.nPanels()
          << ",\n  \"panels_after_clipping\": " << m.nPanels() + lidPanels
          << ",\n  \"wet_panels\": " << m.count(PanelKind::WetHull)
          << ",\n  \"dry_panels\": " << m.count(PanelKind::DryHull)
          << ",\n  \"lid_panels\": " << lidPanels << ",\n  \"vertices\": " << m.nVertices()
          << ",\n  \"extents\": {\"min\": " << vec(lo3) << ", \"max\": " << vec(hi3)
          << "},\n  \"volume\": " << num(h.volume)
          << ",\n  \"volumes_xyz\": " << vec({h.volumeX, h.volumeY, h.volumeZ})
          << ",\n  \"closure_error\": " << num(h.closureError)
          << ",\n  \"displacement_kg\": " << num(rho * h.volume)
          << ",\n  \"centre_of_buoyancy\": " << vec(h.centreOfBuoyancy)
          << ",\n  \"wetted_area\": " << num(h.wettedArea)
          << ",\n  \"waterplane_area\": " << num(h.waterplaneArea)
          << ",\n  \"waterplane_centroid\": [" << num(h.waterplaneCentroid.x()) << ", "
          << num(h.waterplaneCentroid.y()) << "],\n  \"bm_t\": " << num(h.bmT)
          << ",\n  \"bm_l\": " << num(h.bmL) << ",\n  \"vcg\": " << num(zG)
          << ",\n  \"vcg_source\": " << jsonString(vcgSource) << ",\n  \"gm\": " << num(gm)
          << ",\n  \"gm_l\": " << num(gml) << ",\n  \"rho\": " << num(rho)
          << ",\n  \"warnings\": [";
        for (std::size_t i = 0; i < warnings.size(); ++i)
            o << (i ? ", " : "") << jsonString(warnings[i]);
        o << "]\n}\n";
        std::fputs(o.str().c_str(), stdout);
        return 0;
    }
    std::printf("file               %s\n", pos[0].c_str());
    std::printf("panels             %d in the file, %d after clipping (%d wet, %d dry)\n",
                hull.nPanels(), m.nPanels() + lidPanels, m.count(PanelKind::WetHull),
                m.count(PanelKind::DryHull));
    std::printf("lid                %s\n", lidText.c_str());
    std::printf("extents            x %.4f .. %.4f, y %.4f .. %.4f, z %.4f .. %.4f m\n", lo3.x(),
                hi3.x(), lo3.y(), hi3.y(), lo3.z(), hi3.z());
    std::printf("volume             %.6g m³ (x/y/z integrals %.8g / %.8g / %.8g, spread %.2e)\n",
                h.volume, h.volumeX, h.volumeY, h.volumeZ, h.closureError);
    std::printf("displacement       %.6g t (rho %.1f kg/m³)\n", rho * h.volume / 1000, rho);
    std::printf("centre of buoyancy (%.4f, %.4f, %.4f) m\n", h.centreOfBuoyancy.x(),
                h.centreOfBuoyancy.y(), h.centreOfBuoyancy.z());
    std::printf("waterplane         area %.6g m², centroid (%.4f, %.4f) m\n", h.waterplaneArea,
                h.waterplaneCentroid.x(), h.waterplaneCentroid.y());
    std::printf("BM                 transverse %.4f m, longitudinal %.4f m\n", h.bmT, h.bmL);
    std::printf("GM                 transverse %.4f m, longitudinal %.4f m for VCG %.4f m (%s)\n",
                gm, gml, zG, vcgSource.c_str());
    for (const auto& w : warnings)
        std::printf("warning: %s\n", w.c_str());
    return 0;
}

int runConvert(Args& args)
{
    MeshLoadOptions lo;
    lo.scale = args.number("--scale", kScaleRange).value_or(1.0);
    if (const auto t = args.option("--translate")) {
        const auto v = cli::parseNumberList(*t, "--translate", &cli::kPositionRange);
        if (v.size() != 3)
            throw UsageError("--translate needs X,Y,Z");
        lo.translation = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    const auto pos = args.finish();
    if (pos.size() != 2)
        throw UsageError("mesh convert needs IN and OUT");
    const PanelMesh m = readMesh(pos[0], lo);
    std::string out = pos[1];
    if (out.size() > 5 && out.substr(out.size() - 5) == ".stlb")
        writeStl(m, out, true);
    else
        writeMesh(m, out);
    std::printf("wrote %s (%d panels, %d vertices)\n", out.c_str(), m.nPanels(), m.nVertices());
    return 0;
}

/// The --grade options of `mesh generate`, applied over a kind's default grading.
struct GradingOptions {
    std::optional<double> h, x, l, d, q;
    explicit GradingOptions(Args& a)
        : h(a.number("--grade")), x(a.number("--grade-x")), l(a.number("--grade-half-length")),
          d(a.number("--grade-depth")), q(a.number("--grade-growth"))
    {
    }
    bool given() const { return h || x || l || d || q; }
    GapGrading over(GapGrading g) const
    {
        g.panelSize = h.value_or(g.panelSize);
        if (g.panelSize == 0 && (x || l || d || q))
            throw UsageError("--grade-x, --grade-half-length, --grade-depth and --grade-growth "
                             "need --grade H (H > 0)");
        g.centreX = x.value_or(g.centreX);
        g.halfLength = l.value_or(g.halfLength);
        g.depth = d.value_or(g.depth);
        g.growth = q.value_or(g.growth);
        return g;
    }
};

int runGenerate(Args& args)
{
    auto out = args.option("-o");
    if (!out)
        out = args.option("--output");
    const auto radius = args.number("--radius", cli::kLengthRange),
               length = args.number("--length", cli::kLengthRange),
               beam = args.number("--beam", cli::kLengthRange),
               draft = args.number("--draft", cli::kLengthRange),
               freeboard = args.number("--freeboard", kFreeboardRange),
               panels = args.number("--panels", cli::kPanelsRange);
    const GradingOptions gradingArgs(args);
    const auto pos = args.finish();
    if (pos.size() != 1)
        throw UsageError("mesh generate needs one KIND");
    if (!out)
        throw UsageError("mesh generate needs -o FILE");
    const std::string kind = pos[0];
    auto n = [&](int def) { return panels ? static_cast<int>(std::lround(*panels)) : def; };
    auto only = [&](bool ok) {
        if (!ok)
            throw UsageError("option not used by '" + kind + "'");
    };
    PanelMesh m;
    if (gradingArgs.given())
        only(kind == "box" || kind == "wigley" || kind == "frigate" || kind == "rhib");
    const GapGrading grading =
        gradingArgs.over(kind == "frigate" ? demoFrigateGrading() : GapGrading{});
    if (kind == "hemisphere") {
        only(!length && !beam && !draft && !freeboard);
        m = makeHemisphere(radius.value_or(5.0), n(1000));
    } else if (kind == "cylinder") {
        only(!length && !beam);
        const double T = draft.value_or(10.0);
        m = makeCylinder(radius.value_or(5.0), T, freeboard.value_or(0.5 * T), n(600));
    } else if (kind == "box") {
        only(!radius);
        const double T = draft.value_or(2.0);
        m = makeBox(length.value_or(10.0), beam.value_or(5.0), T, freeboard.value_or(T), n(600),
                    grading);
    } else if (kind == "wigley") {
        only(!radius);
        WigleyParameters w;
        w.length = length.value_or(w.length);
        w.beam = beam.value_or(w.length / 10.0);
        w.draft = draft.value_or(w.beam / 1.6);
        w.freeboard = freeboard.value_or(0.5 * w.draft);
        m = makeWigley(w, n(1000), grading);
    } else if (kind == "s175") {
        only(!radius && !length && !beam && !freeboard);
        m = makeS175(draft.value_or(9.5), n(1500));
    } else if (kind == "frigate" || kind == "rhib") {
        only(!radius && !length && !beam && !draft && !freeboard);
        DemoHullParameters p;
        p.grading = grading;
        m = kind == "frigate" ? makeFrigate(n(1400), p) : makeRhib(n(400), p);
    } else {
        throw UsageError("unknown KIND '" + kind +
                         "' (hemisphere, cylinder, box, wigley, s175, frigate, rhib)");
    }
    if (out->size() > 5 && out->substr(out->size() - 5) == ".stlb")
        writeStl(m, *out, true);
    else
        writeMesh(m, *out);
    std::printf("wrote %s: %s, %d panels (%d wet, %d dry)\n", out->c_str(), m.name.c_str(),
                m.nPanels(), m.count(PanelKind::WetHull), m.count(PanelKind::DryHull));
    return 0;
}

int runMesh(Args& args)
{
    auto& t = args.tokens();
    if (t.empty())
        throw UsageError("mesh needs a subcommand: info, convert or generate");
    const std::string sub = t.front();
    t.erase(t.begin());
    if (sub == "info")
        return runInfo(args);
    if (sub == "convert")
        return runConvert(args);
    if (sub == "generate")
        return runGenerate(args);
    throw UsageError("unknown mesh subcommand '" + sub + "'");
}

} // namespace

DAVIT_CLI_COMMAND({"mesh", "hull panel meshes: info, convert, generate", kUsage, &runMesh});
