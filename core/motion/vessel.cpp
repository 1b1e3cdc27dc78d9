#include "motion/vessel.h"

#include "base/error.h"
#include "base/units.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace davit {

namespace {

using nlohmann::json;

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

/// Reads values from a JSON object while tracking the key path for error messages and
/// rejecting unknown keys.
class Reader {
public:
    Reader(const json& j, std::string source, std::string path)
        : m_j(j), m_source(std::move(source)), m_path(std::move(path))
    {
        if (!m_j.is_object())
            fail(m_path.empty() ? "the document" : m_path, "must be a JSON object", typeName(m_j));
    }

    [[noreturn]] void fail(const std::string& key, const std::string& problem,
                           const std::string& value = {}, const std::string& fix = {}) const
    {
        throw InputError(m_source + ": key '" + key + "' " + problem, value, {},
                         fix.empty() ? "correct the vessel file (format in core/motion/vessel.h)"
                                     : fix);
    }

    std::string key(const std::string& k) const { return m_path.empty() ? k : m_path + "." + k; }
    bool has(const std::string& k)
    {
        m_seen.insert(k);
        return m_j.contains(k) && !m_j.at(k).is_null();
    }
    const json& raw(const std::string& k)
    {
        m_seen.insert(k);
        if (!m_j.contains(k))
            fail(key(k), "is missing");
        return m_j.at(k);
    }
    Reader child(const std::string& k) { return Reader(raw(k), m_source, key(k)); }

    double number(const std::string& k)
    {
        const json& v = raw(k);
        if (!v.is_number())
            fail(key(k), "must be a number", typeName(v));
        double d = v.get<double>();
        if (!std::isfinite(d))
            fail(key(k), "must be finite", num(d));
        return d;
    }
    double number(const std::string& k, double fallback) { return has(k) ? number(k) : fallback; }
    double positive(const std::string& k)
    {
        double d = number(k);
        if (!(d > 0.0))
            fail(key(k), "must be > 0", num(d));
        return d;
    }
    std::string string(const std::string& k)
    {
        const json& v = raw(k);
        if (!v.is_string())
            fail(key(k), "must be a string", typeName(v));
        return v.get<std::string>();
    }
    Eigen::VectorXd vector(const std::string& k, int n) { return vectorOf(raw(k), key(k), n); }
    Eigen::MatrixXd matrix(const std::string& k, int rows, int cols)
    {
        const json& v = raw(k);
        if (!v.is_array() || static_cast<int>(v.size()) != rows)
            fail(key(k), "must be an array of " + std::to_string(rows) + " rows", typeName(v));
        Eigen::MatrixXd m(rows, cols);
        for (int r = 0; r < rows; ++r)
            m.row(r) = vectorOf(v[static_cast<std::size_t>(r)],
                                key(k) + "[" + std::to_string(r) + "]", cols)
                           .transpose();
        return m;
    }
    Eigen::VectorXd vectorOf(const json& v, const std::string& k, int n) const
    {
        if (!v.is_array() || static_cast<int>(v.size()) != n)
            fail(k, "must be an array of " + std::to_string(n) + " numbers", typeName(v));
        Eigen::VectorXd out(n);
        for (int i = 0; i < n; ++i) {
            const json& e = v[static_cast<std::size_t>(i)];
            if (!e.is_number() || !std::isfinite(e.get<double>()))
                fail(k + "[" + std::to_string(i) + "]", "must be a finite number", typeName(e));
            out(i) = e.get<double>();
        }
        return out;
    }
    /// Each element of an array of objects.
    std::vector<Reader> list(const std::string& k)
    {
        std::vector<Reader> out;
        if (!has(k))
            return out;
        const json& v = raw(k);
        if (!v.is_array())
            fail(key(k), "must be an array", typeName(v));
        for (std::size_t i = 0; i < v.size(); ++i)
            out.emplace_back(v[i], m_source, key(k) + "[" + std::to_string(i) + "]");
        return out;
    }
    /// Unknown keys are an error (a typo must not silently fall back to a default).
    void finish() const
    {
        for (auto it = m_j.begin(); it != m_j.end(); ++it)
            if (!m_seen.count(it.key()))
                fail(key(it.key()), "is not a known key", {},
                     "remove it or fix its spelling (format in core/motion/vessel.h)");
    }
    const json& json_() const { return m_j; }

    static std::string typeName(const json& v) { return std::string(v.type_name()); }

private:
    const json& m_j;
    std::string m_source;
    std::string m_path;
    std::set<std::string> m_seen;
};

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
    auto fail = [&](const std::string& key, const std::string& problem, double v) {
        throw InputError(source + ": key '" + key + "' " + problem, num(v), {},
                         "correct the vessel file (format in core/motion/vessel.h)");
    };
    if (!(mass > 0.0))
        fail("mass", "must be > 0 kg", mass);
    if (radiiOfGyration) {
        for (int i = 0; i < 3; ++i)
            if (!((*radiiOfGyration)(i) > 0.0))
                fail("radii_of_gyration[" + std::to_string(i) + "]", "must be > 0 m",
                     (*radiiOfGyration)(i));
    } else if (inertiaTensor) {
        const Eigen::Matrix3d& t = *inertiaTensor;
        if ((t - t.transpose()).cwiseAbs().maxCoeff() > 1e-9 * t.cwiseAbs().maxCoeff())
            fail("inertia_tensor", "must be symmetric; largest asymmetry",
                 (t - t.transpose()).cwiseAbs().maxCoeff());
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(t);
        if (!(es.eigenvalues().minCoeff() > 0.0))
            fail("inertia_tensor", "must be positive definite; smallest eigenvalue",
                 es.eigenvalues().minCoeff());
    } else {
        throw InputError(source + ": neither 'radii_of_gyration' nor 'inertia_tensor' is given", {},
                         {}, "give exactly one of them");
    }
    if (std::abs(trim) > degToRad(10.0))
        fail("trim_deg", "must be within ±10°", radToDeg(trim));
    if (std::abs(heel) > degToRad(20.0))
        fail("heel_deg", "must be within ±20°", radToDeg(heel));
    if (!(draft > 0.0))
        fail("draft", "must be > 0 m", draft);
    const HullParticulars& p = particulars;
    if (!(p.cb > 0.0 && p.cb <= 1.0))
        fail("particulars.cb", "must be in (0, 1]", p.cb);
    if (!(p.cm > 0.0 && p.cm <= 1.0))
        fail("particulars.cm", "must be in (0, 1]", p.cm);
    if (!(p.bilgeRadius >= 0.0 && p.bilgeRadius <= 0.5 * p.beam))
        fail("particulars.bilge_radius", "must be in [0, beam/2]", p.bilgeRadius);
    if (rollDamping.model == RollDampingModel::PercentCritical &&
        !(rollDamping.percentCritical >= 0.0 && rollDamping.percentCritical < 100.0))
        fail("roll_damping.percent_critical", "must be in [0, 100)", rollDamping.percentCritical);
    if (!(rollDamping.referenceRollAmplitude > 0.0 &&
          rollDamping.referenceRollAmplitude < degToRad(45.0)))
        fail("roll_damping.reference_roll_amplitude_deg", "must be in (0, 45)",
             radToDeg(rollDamping.referenceRollAmplitude));
    if (targetRollPeriod && !(*targetRollPeriod > 0.0))
        fail("target_roll_period", "must be > 0 s", *targetRollPeriod);
}

Vessel parseVessel(const std::string& jsonText, const std::string& source,
                   const std::filesystem::path& baseDir)
{
    json doc;
    try {
        doc = json::parse(jsonText);
    } catch (const json::parse_error& e) {
        // e.byte is the offset of the error; turn it into a line number.
        long line = 1;
        for (std::size_t i = 0; i < std::min<std::size_t>(e.byte, jsonText.size()); ++i)
            line += jsonText[i] == '\n';
        throw FileError(source, line, std::string("not valid JSON: ") + e.what(),
                        "fix the JSON syntax");
    }
    Reader r(doc, source, "");
    Vessel v;
    v.baseDir = baseDir;
    if (r.has("format") && r.string("format") != "davit-vessel")
        r.fail("format", "must be \"davit-vessel\"", r.string("format"));
    if (r.has("version") && r.number("version") != 1.0)
        r.fail("version", "is not supported", num(r.number("version")), "use version 1");
    v.name = r.string("name");
    v.hullFile = r.string("hull");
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
               {}, "give exactly one of 'radii_of_gyration' and 'inertia_tensor'");
    if (hasRadii)
        v.radiiOfGyration = vec3(r, "radii_of_gyration");
    else
        v.inertiaTensor = Eigen::Matrix3d(r.matrix("inertia_tensor", 3, 3));

    {
        Reader p = r.child("particulars");
        v.particulars.lpp = p.positive("lpp");
        v.particulars.beam = p.positive("beam");
        v.particulars.draft = p.positive("draft");
        v.particulars.cb = p.positive("cb");
        v.particulars.cm = p.positive("cm");
        v.particulars.bilgeRadius = p.number("bilge_radius");
        p.finish();
    }
    if (r.has("appendages")) {
        Reader a = r.child("appendages");
        for (Reader& b : a.list("bilge_keels")) {
            BilgeKeel k;
            k.length = b.positive("length");
            k.breadth = b.positive("breadth");
            k.position = vec3(b, "position");
            b.finish();
            v.appendages.bilgeKeels.push_back(k);
        }
        if (a.has("skeg")) {
            Reader s = a.child("skeg");
            v.appendages.skeg = readFoil(s, false);
        }
        for (Reader& f : a.list("rudders"))
            v.appendages.rudders.push_back(readFoil(f, false));
        for (Reader& f : a.list("fins"))
            v.appendages.fins.push_back(readFoil(f, true));
        for (Reader& p : a.list("propellers")) {
            Propeller pr;
            pr.diameter = p.positive("diameter");
            pr.position = vec3(p, "position");
            p.finish();
            v.appendages.propellers.push_back(pr);
        }
        a.finish();
    }
    if (r.has("points")) {
        const json& pts = r.raw("points");
        if (!pts.is_object())
            r.fail("points", "must be an object of name: [x, y, z]", Reader::typeName(pts));
        Reader pr(pts, source, "points");
        for (auto it = pts.begin(); it != pts.end(); ++it)
            v.points[it.key()] = vec3(pr, it.key());
    }
    if (r.has("external_stiffness"))
        v.externalStiffness = r.matrix("external_stiffness", 6, 6);
    if (r.has("external_damping"))
        v.externalDamping = r.matrix("external_damping", 6, 6);
    if (r.has("alongside_stiffness"))
        v.alongsideStiffness = r.matrix("alongside_stiffness", 6, 6);
    if (r.has("alongside_damping"))
        v.alongsideDamping = r.matrix("alongside_damping", 6, 6);
    if (r.has("roll_damping")) {
        Reader d = r.child("roll_damping");
        const std::string model = d.has("model") ? d.string("model") : "none";
        if (model == "none")
            v.rollDamping.model = RollDampingModel::None;
        else if (model == "percent_critical")
            v.rollDamping.model = RollDampingModel::PercentCritical;
        else if (model == "ikeda")
            v.rollDamping.model = RollDampingModel::Ikeda;
        else
            d.fail("roll_damping.model", "is not a known model", model,
                   "use \"none\", \"percent_critical\" or \"ikeda\"");
        v.rollDamping.percentCritical = d.number("percent_critical", 0.0);
        if (v.rollDamping.model == RollDampingModel::PercentCritical &&
            !d.json_().contains("percent_critical"))
            d.fail("roll_damping.percent_critical", "is missing (model percent_critical)");
        v.rollDamping.referenceRollAmplitude =
            degToRad(d.number("reference_roll_amplitude_deg", 5.0));
        d.finish();
    }
    if (r.has("target_roll_period"))
        v.targetRollPeriod = r.positive("target_roll_period");
    r.finish();
    v.validate(source);
    return v;
}

Vessel readVessel(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw FileError(path.string(), 0, "cannot open the vessel file",
                        "check the path and permissions");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseVessel(ss.str(), path.string(), path.parent_path());
}

std::string vesselToJson(const Vessel& v)
{
    json j;
    j["format"] = "davit-vessel";
    j["version"] = 1;
    j["name"] = v.name;
    j["hull"] = v.hullFile.generic_string();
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
    const std::string text = vesselToJson(vessel);
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw FileError(path.string(), 0, "cannot write the vessel file",
                            "check the folder exists and is writable");
        out << text;
        out.close();
        if (!out) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw FileError(path.string(), 0, "writing the vessel file failed",
                            "check free disk space");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw FileError(path.string(), 0, "cannot replace the vessel file: " + ec.message());
    }
}

} // namespace davit
