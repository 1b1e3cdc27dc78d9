#include "motion/vessel.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/input_file.h"
#include "base/json_reader.h"
#include "base/text.h"
#include "base/units.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <utility>

namespace davit {

namespace {

using nlohmann::json;

constexpr const char* kHelp = "see docs/cli.md, \"Vessel files\" (format in core/motion/vessel.h)";

using Reader = JsonReader;

Eigen::Vector3d vec3(Reader& r, const std::string& k)
{
    Eigen::VectorXd v = r.vector(k, 3);
    return Eigen::Vector3d(v(0), v(1), v(2));
}

Foil readFoil(Reader& r, bool isFin)
{
    Foil f;
    f.area = r.positive("area");
    f.span = r.positive("span");
    f.position = vec3(r, "position");
    if (isFin)
        f.dihedral = degToRad(r.number("dihedral_deg", 0.0));
    r.finish();
    return f;
}

json toJson(const Eigen::Vector3d& v)
{
    return json::array({v(0), v(1), v(2)});
}
json toJson(const Eigen::MatrixXd& m)
{
    json a = json::array();
    for (int r = 0; r < m.rows(); ++r) {
        json row = json::array();
        for (int c = 0; c < m.cols(); ++c)
            row.push_back(m(r, c));
        a.push_back(row);
    }
    return a;
}
json foilJson(const Foil& f, bool isFin)
{
    json j = {{"area", f.area}, {"span", f.span}, {"position", toJson(f.position)}};
    if (isFin)
        j["dihedral_deg"] = radToDeg(f.dihedral);
    return j;
}

const char* modelName(RollDampingModel m)
{
    switch (m) {
    case RollDampingModel::None: return "none";
    case RollDampingModel::PercentCritical: return "percent_critical";
    case RollDampingModel::Ikeda: return "ikeda";
    }
    return "none";
}

} // namespace

std::filesystem::path Vessel::hullPath() const
{
    if (hullFile.is_absolute() || baseDir.empty())
        return hullFile;
    return baseDir / hullFile;
}

std::filesystem::path Vessel::lidPath() const
{
    if (lidFile.empty() || lidFile.is_absolute() || baseDir.empty())
        return lidFile;
    return baseDir / lidFile;
}

Eigen::Matrix3d Vessel::inertiaAboutCog() const
{
    if (inertiaTensor)
        return *inertiaTensor;
    Eigen::Vector3d r = radiiOfGyration.value_or(Eigen::Vector3d::Zero());
    return mass * r.cwiseProduct(r).asDiagonal();
}

Eigen::Matrix3d Vessel::bodyToWater() const
{
    // Heel about +x (positive = starboard down = positive roll), then trim about +y (positive =
    // bow down = positive pitch): R = Ry(trim) Rx(heel), the order of mesh's heelTrimRotation.
    const Eigen::Matrix3d rx = Eigen::AngleAxisd(heel, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d ry = Eigen::AngleAxisd(trim, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return ry * rx;
}

Eigen::Vector3d Vessel::point(const std::string& pointName) const
{
    auto it = points.find(pointName);
    if (it == points.end()) {
        std::string names;
        for (const auto& [n, p] : points)
            names += (names.empty() ? "" : ", ") + n;
        throw InputError("vessel '" + name + "' has no point '" + pointName + "'", {}, {},
                         names.empty() ? "add it under \"points\" in the vessel file"
                                       : "use one of: " + names);
    }
    return bodyToWater() * it->second;
}

void Vessel::validate(const std::string& source) const
{
    const auto fail = [&](const std::string& key, const std::string& problem, double v,
                          const std::string& limit) {
        throw InputError(source + ": key '" + key + "' " + problem, formatNumber(v), limit,
                         "correct the vessel file (format in core/motion/vessel.h)");
    };
    const auto inRange = [&](const std::string& key, double v, double lo, double hi,
                             const std::string& unit, bool lowOpen = true) {
        if (!(std::isfinite(v) && (lowOpen ? v > lo : v >= lo) && v <= hi))
            fail(key, "is out of range", v,
                 formatNumber(lo) + (lowOpen ? " < x <= " : " <= x <= ") + formatNumber(hi) +
                     (unit.empty() ? "" : " " + unit));
    };
    const auto position = [&](const std::string& key, const Eigen::Vector3d& p) {
        for (int i = 0; i < 3; ++i)
            inRange(key + "[" + std::to_string(i) + "]", p(i), -kMaxVesselLength, kMaxVesselLength,
                    "m", false);
    };
    inRange("mass", mass, 0.0, 1e10, "kg");
    position("centre_of_gravity", centreOfGravity);
    for (int i = 0; i < 2; ++i)
        inRange("reference_point[" + std::to_string(i) + "]", referencePoint(i), -1e5, 1e5, "m",
                false);
    if (radiiOfGyration) {
        for (int i = 0; i < 3; ++i)
            inRange("radii_of_gyration[" + std::to_string(i) + "]", (*radiiOfGyration)(i), 0.0, 1e3,
                    "m");
    } else if (inertiaTensor) {
        const Eigen::Matrix3d& t = *inertiaTensor;
        if (!(t.allFinite() && t.cwiseAbs().maxCoeff() <= 1e18))
            fail("inertia_tensor", "has an entry out of range", t.cwiseAbs().maxCoeff(),
                 "|I| <= 1e18 kg m²");
        if ((t - t.transpose()).cwiseAbs().maxCoeff() > 1e-9 * t.cwiseAbs().maxCoeff())
            fail("inertia_tensor", "must be symmetric; largest asymmetry",
                 (t - t.transpose()).cwiseAbs().maxCoeff(), "0");
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(t);
        if (!(es.eigenvalues().minCoeff() > 0.0))
            fail("inertia_tensor", "must be positive definite; smallest eigenvalue",
                 es.eigenvalues().minCoeff(), "> 0");
    } else {
        throw InputError(source + ": neither 'radii_of_gyration' nor 'inertia_tensor' is given", {},
                         {}, "give exactly one of them");
    }
    inRange("trim_deg", radToDeg(trim), -10.0, 10.0, "deg", false);
    inRange("heel_deg", radToDeg(heel), -20.0, 20.0, "deg", false);
    inRange("draft", draft, 1e-3, 1e3, "m", false);
    const HullParticulars& p = particulars;
    inRange("particulars.lpp", p.lpp, 0.0, kMaxVesselLength, "m");
    inRange("particulars.beam", p.beam, 0.0, kMaxVesselLength, "m");
    inRange("particulars.draft", p.draft, 1e-3, 1e3, "m", false);
    inRange("particulars.cb", p.cb, 0.0, 1.0, "");
    inRange("particulars.cm", p.cm, 0.0, 1.0, "");
    inRange("particulars.bilge_radius", p.bilgeRadius, 0.0, 0.5 * p.beam, "m (beam/2)", false);
    for (std::size_t i = 0; i < appendages.bilgeKeels.size(); ++i) {
        const std::string k = "appendages.bilge_keels[" + std::to_string(i) + "]";
        inRange(k + ".length", appendages.bilgeKeels[i].length, 0.0, kMaxVesselLength, "m");
        inRange(k + ".breadth", appendages.bilgeKeels[i].breadth, 0.0, 100.0, "m");
        position(k + ".position", appendages.bilgeKeels[i].position);
    }
    const auto foils = [&](const std::string& k, const Foil& f) {
        inRange(k + ".area", f.area, 0.0, 1e4, "m²");
        inRange(k + ".span", f.span, 0.0, 1e3, "m");
        inRange(k + ".dihedral_deg", radToDeg(f.dihedral), -360.0, 360.0, "deg", false);
        position(k + ".position", f.position);
    };
    if (appendages.skeg)
        foils("appendages.skeg", *appendages.skeg);
    for (std::size_t i = 0; i < appendages.rudders.size(); ++i)
        foils("appendages.rudders[" + std::to_string(i) + "]", appendages.rudders[i]);
    for (std::size_t i = 0; i < appendages.fins.size(); ++i)
        foils("appendages.fins[" + std::to_string(i) + "]", appendages.fins[i]);
    for (std::size_t i = 0; i < appendages.propellers.size(); ++i) {
        const std::string k = "appendages.propellers[" + std::to_string(i) + "]";
        inRange(k + ".diameter", appendages.propellers[i].diameter, 0.0, 100.0, "m");
        position(k + ".position", appendages.propellers[i].position);
    }
    for (const auto& [n, pt] : points)
        position("points." + printable(n, 60), pt);
    const std::pair<const char*, const Matrix6d*> matrices[] = {
        {"external_stiffness", &externalStiffness},
        {"external_damping", &externalDamping},
        {"alongside_stiffness", &alongsideStiffness},
        {"alongside_damping", &alongsideDamping}};
    for (const auto& [key, m] : matrices)
        if (!(m->allFinite() && m->cwiseAbs().maxCoeff() <= 1e20))
            fail(key, "has an entry out of range", m->cwiseAbs().maxCoeff(), "|entry| <= 1e20");
    if (!(rollDamping.percentCritical >= 0.0 && rollDamping.percentCritical < 100.0))
        fail("roll_damping.percent_critical", "is out of range", rollDamping.percentCritical,
             "0 <= x < 100 %");
    inRange("roll_damping.reference_roll_amplitude_deg",
            radToDeg(rollDamping.referenceRollAmplitude), 0.0, 45.0, "deg");
    if (targetRollPeriod)
        inRange("target_roll_period", *targetRollPeriod, 0.0, 100.0, "s");
}

namespace {

void readAppendages(Reader& r, Vessel& v)
{
    auto a = r.optionalObject("appendages");
    if (!a)
        return;
    for (Reader& b : a->objects("bilge_keels")) {
        BilgeKeel k;
        k.length = b.positive("length");
        k.breadth = b.positive("breadth");
        k.position = vec3(b, "position");
        b.finish();
        v.appendages.bilgeKeels.push_back(k);
    }
    if (auto s = a->optionalObject("skeg"))
        v.appendages.skeg = readFoil(*s, false);
    for (Reader& f : a->objects("rudders"))
        v.appendages.rudders.push_back(readFoil(f, false));
    for (Reader& f : a->objects("fins"))
        v.appendages.fins.push_back(readFoil(f, true));
    for (Reader& p : a->objects("propellers")) {
        Propeller pr;
        pr.diameter = p.positive("diameter");
        pr.position = vec3(p, "position");
        p.finish();
        v.appendages.propellers.push_back(pr);
    }
    a->finish();
}

void readRollDamping(Reader& r, Vessel& v)
{
    auto d = r.optionalObject("roll_damping");
    if (!d)
        return;
    const std::string model = d->string("model", "none");
    if (model == "none")
        v.rollDamping.model = RollDampingModel::None;
    else if (model == "percent_critical")
        v.rollDamping.model = RollDampingModel::PercentCritical;
    else if (model == "ikeda")
        v.rollDamping.model = RollDampingModel::Ikeda;
    else
        d->fail("model", "is not a known roll damping model", "\"" + printable(model) + "\"", {},
                "use \"none\", \"percent_critical\" or \"ikeda\"");
    if (v.rollDamping.model == RollDampingModel::PercentCritical && !d->has("percent_critical"))
        d->fail("percent_critical", "is missing (model percent_critical)");
    v.rollDamping.percentCritical = d->number("percent_critical", 0.0);
    v.rollDamping.referenceRollAmplitude = degToRad(d->number("reference_roll_amplitude_deg", 5.0));
    d->finish();
}

std::filesystem::path fileKey(Reader& r, const std::string& key)
{
    const std::string p = r.string(key);
    if (p.empty())
        r.fail(key, "is empty", {}, {}, "give a mesh file path relative to the vessel file");
    if (p.find('\0') != std::string::npos)
        r.fail(key, "contains a NUL character", {}, {}, "give a plain file path");
    return p;
}

} // namespace

Vessel parseVessel(const std::string& jsonText, const std::string& source,
                   const std::filesystem::path& baseDir)
{
    const json doc = parseStrictJson(jsonText, source);
    Reader r(doc, source, kHelp);
    r.requireFormat("davit-vessel", 1, false);
    Vessel v;
    v.baseDir = baseDir;
    v.name = r.string("name");
    v.hullFile = fileKey(r, "hull");
    if (r.has("lid"))
        v.lidFile = fileKey(r, "lid");
    v.draft = r.positive("draft");
    Eigen::VectorXd ref = r.vector("reference_point", 2);
    v.referencePoint = Eigen::Vector2d(ref(0), ref(1));
    v.trim = degToRad(r.number("trim_deg", 0.0));
    v.heel = degToRad(r.number("heel_deg", 0.0));
    v.mass = r.positive("mass");
    v.centreOfGravity = vec3(r, "centre_of_gravity");
    const bool hasRadii = r.has("radii_of_gyration");
    const bool hasTensor = r.has("inertia_tensor");
    if (hasRadii == hasTensor)
        r.fail("radii_of_gyration",
               hasRadii ? "and 'inertia_tensor' are both given"
                        : "(or 'inertia_tensor') is missing",
               {}, {}, "give exactly one of 'radii_of_gyration' and 'inertia_tensor'");
    if (hasRadii)
        v.radiiOfGyration = vec3(r, "radii_of_gyration");
    else
        v.inertiaTensor = Eigen::Matrix3d(r.matrix("inertia_tensor", 3, 3));
    {
        Reader p = r.object("particulars");
        v.particulars.lpp = p.positive("lpp");
        v.particulars.beam = p.positive("beam");
        v.particulars.draft = p.positive("draft");
        v.particulars.cb = p.positive("cb");
        v.particulars.cm = p.positive("cm");
        v.particulars.bilgeRadius = p.number("bilge_radius");
        p.finish();
    }
    readAppendages(r, v);
    if (auto pts = r.optionalObject("points"))
        for (const std::string& name : pts->keys())
            v.points[name] = vec3(*pts, name);
    const std::pair<const char*, Matrix6d*> matrices[] = {
        {"external_stiffness", &v.externalStiffness},
        {"external_damping", &v.externalDamping},
        {"alongside_stiffness", &v.alongsideStiffness},
        {"alongside_damping", &v.alongsideDamping}};
    for (const auto& [key, m] : matrices)
        if (r.has(key))
            *m = r.matrix(key, 6, 6);
    readRollDamping(r, v);
    if (r.has("target_roll_period"))
        v.targetRollPeriod = r.positive("target_roll_period");
    r.finish();
    v.validate(source);
    return v;
}

Vessel readVessel(const std::filesystem::path& path)
{
    const std::string text = readInputFile(path, "vessel file", kJsonFileLimit);
    return parseVessel(text, path.string(), path.parent_path());
}

std::string vesselToJson(const Vessel& v)
{
    json j;
    j["format"] = "davit-vessel";
    j["version"] = 1;
    j["name"] = v.name;
    j["hull"] = v.hullFile.generic_string();
    if (!v.lidFile.empty())
        j["lid"] = v.lidFile.generic_string();
    j["draft"] = v.draft;
    j["reference_point"] = json::array({v.referencePoint(0), v.referencePoint(1)});
    j["trim_deg"] = radToDeg(v.trim);
    j["heel_deg"] = radToDeg(v.heel);
    j["mass"] = v.mass;
    j["centre_of_gravity"] = toJson(v.centreOfGravity);
    if (v.inertiaTensor)
        j["inertia_tensor"] = toJson(Eigen::MatrixXd(*v.inertiaTensor));
    else
        j["radii_of_gyration"] = toJson(v.radiiOfGyration.value_or(Eigen::Vector3d::Zero()));
    const HullParticulars& p = v.particulars;
    j["particulars"] = {{"lpp", p.lpp}, {"beam", p.beam}, {"draft", p.draft},
                        {"cb", p.cb},   {"cm", p.cm},     {"bilge_radius", p.bilgeRadius}};
    json a = json::object();
    a["bilge_keels"] = json::array();
    for (const BilgeKeel& k : v.appendages.bilgeKeels)
        a["bilge_keels"].push_back(
            {{"length", k.length}, {"breadth", k.breadth}, {"position", toJson(k.position)}});
    if (v.appendages.skeg)
        a["skeg"] = foilJson(*v.appendages.skeg, false);
    a["rudders"] = json::array();
    for (const Foil& f : v.appendages.rudders)
        a["rudders"].push_back(foilJson(f, false));
    a["fins"] = json::array();
    for (const Foil& f : v.appendages.fins)
        a["fins"].push_back(foilJson(f, true));
    a["propellers"] = json::array();
    for (const Propeller& pr : v.appendages.propellers)
        a["propellers"].push_back({{"diameter", pr.diameter}, {"position", toJson(pr.position)}});
    j["appendages"] = a;
    json pts = json::object();
    for (const auto& [n, pt] : v.points)
        pts[n] = toJson(pt);
    j["points"] = pts;
    if (!v.externalStiffness.isZero())
        j["external_stiffness"] = toJson(Eigen::MatrixXd(v.externalStiffness));
    if (!v.externalDamping.isZero())
        j["external_damping"] = toJson(Eigen::MatrixXd(v.externalDamping));
    if (!v.alongsideStiffness.isZero())
        j["alongside_stiffness"] = toJson(Eigen::MatrixXd(v.alongsideStiffness));
    if (!v.alongsideDamping.isZero())
        j["alongside_damping"] = toJson(Eigen::MatrixXd(v.alongsideDamping));
    json rd = {{"model", modelName(v.rollDamping.model)},
               {"reference_roll_amplitude_deg", radToDeg(v.rollDamping.referenceRollAmplitude)}};
    // Kept also under another model (where it is not used) so that switching the model back
    // and forth in the vessel editor does not lose the user's value.
    if (v.rollDamping.model == RollDampingModel::PercentCritical ||
        v.rollDamping.percentCritical != 0.0)
        rd["percent_critical"] = v.rollDamping.percentCritical;
    j["roll_damping"] = rd;
    if (v.targetRollPeriod)
        j["target_roll_period"] = *v.targetRollPeriod;
    return j.dump(2) + "\n";
}

void writeVessel(const Vessel& vessel, const std::filesystem::path& path)
{
    writeFileAtomically(path, vesselToJson(vessel));
}

} // namespace davit
