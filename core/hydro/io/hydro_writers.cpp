// Writers of hydro/io/hydro_files.h. Numbers are written with 12 significant digits in the CSVs
// (round trip to ~1e-12 relative) and 9 in the WAMIT files (WAMIT itself writes 7).

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/units.h"
#include "base/version.h"
#include "hydro/io/hydro_files.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <limits>
#include <optional>

namespace davit {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isRotation(int mode)
{
    return mode % 6 >= 3;
}

/// Exponent of L in WAMIT's nondimensionalisation of A and B (WAMIT manual, ch. 4).
int radiationLengthExponent(int i, int j)
{
    return 3 + isRotation(i) + isRotation(j);
}
int excitationLengthExponent(int i)
{
    return 2 + isRotation(i);
}
int stiffnessLengthExponent(int i, int j)
{
    return 2 + isRotation(i) + isRotation(j);
}

double matrixEntry(const Eigen::MatrixXd& m, int n, int i, int j)
{
    return (m.rows() == n && m.cols() == n) ? m(i, j) : kNaN;
}

std::complex<double> complexEntry(const Eigen::MatrixXcd& m, int n, int nH, int i, int h)
{
    return (m.rows() == n && m.cols() == nH) ? m(i, h) : std::complex<double>(kNaN, kNaN);
}

bool frequencyUsable(const HydroFrequencyResult& f, int n, int nH)
{
    if (!f.ok || f.addedMass.rows() != n || f.addedMass.cols() != n || f.damping.rows() != n ||
        f.damping.cols() != n || f.froudeKrylov.rows() != n || f.froudeKrylov.cols() != nH ||
        f.diffraction.rows() != n || f.diffraction.cols() != nH)
        return false;
    return f.addedMass.allFinite() && f.damping.allFinite() && f.froudeKrylov.allFinite() &&
           f.diffraction.allFinite();
}

std::string num(double v)
{
    if (std::isnan(v))
        return "nan";
    if (std::isinf(v))
        return v > 0 ? "inf" : "-inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

std::string headingsText(const HydroDatabase& db)
{
    std::string s;
    for (std::size_t h = 0; h < db.headings.size(); ++h) {
        if (h)
            s += ',';
        s += num(radToDeg(db.headings[h]));
    }
    return s;
}

/// The comment header every CSV starts with: what the file is, the conventions, and the
/// machine-readable "# key = value" lines that readHydroCsv() uses.
std::string csvHeader(const HydroDatabase& db, const std::string& kind, const std::string& what,
                      const std::string& columns)
{
    std::string h;
    const auto line = [&h](const std::string& s) { h += "# " + s + "\n"; };
    line(std::string(kProjectName) + " " + kVersion + ": " + what);
    line("Conventions: time factor e^{i omega t} (real quantity = Re{X e^{i omega t}}), phases "
         "are leads,");
    line("relative to the incident wave crest at the study origin; incident wave eta = "
         "Re{A e^{i(omega t - k(x cos mu + y sin mu))}},");
    line(std::isinf(db.depth)
             ? std::string("k = omega^2/g (deep water). Heading mu = direction the waves "
                           "travel, from +x counter-clockwise seen from above:")
             : "k tanh(k h) = omega^2/g (water depth h = " + num(db.depth) +
                   " m). Heading mu = direction the waves travel, from +x counter-clockwise "
                   "seen from above:");
    line("0 deg following seas, 90 deg travelling to port (from starboard), 180 deg head seas.");
    line("Axes: x forward, y to port, z up. Modes i = 1..6N: body b has 6(b-1)+1..6(b-1)+6 = "
         "surge, sway, heave, roll, pitch, yaw");
    line("about its own reference point, along the study axes. Radiation force "
         "F_i = -(-omega^2 A_ij + i omega B_ij) xi_j.");
    line("Units SI: omega rad/s, A kg | kg m | kg m^2, B N s/m | N s | N m s, excitation per "
         "unit wave amplitude N/m | N m/m.");
    line("Columns: " + columns);
    line("davit_file = " + kind);
    line("rho = " + num(db.rho) + "  (kg/m^3)");
    line("g = " + num(db.g) + "  (m/s^2)");
    line(std::string("depth = ") + (std::isinf(db.depth) ? "infinite" : num(db.depth)));
    line(std::string("lids = ") + (db.lids ? "true" : "false"));
    line("n_bodies = " + std::to_string(db.nBodies()));
    for (int b = 0; b < db.nBodies(); ++b) {
        const auto& body = db.bodies[static_cast<std::size_t>(b)];
        line("body = " + std::to_string(b + 1) + " " + num(body.referencePoint.x()) + " " +
             num(body.referencePoint.y()) + " " + num(body.referencePoint.z()) + " " +
             num(radToDeg(body.yaw)) + " " + std::to_string(body.nWetPanels) + " " +
             std::to_string(body.nLidPanels) + " " + body.name +
             "   (index, reference point x y z m, yaw deg, wet panels, lid panels, name)");
    }
    line("headings_deg = " + headingsText(db));
    return h;
}

void requireConsistent(const HydroDatabase& db)
{
    DAVIT_REQUIRE(db.nBodies() >= 1, "the hydrodynamic database has no bodies",
                  std::to_string(db.nBodies()), ">= 1",
                  "solve at least one body before writing results");
    DAVIT_REQUIRE(db.rho > 0 && db.g > 0, "water density and gravity must be positive",
                  "rho = " + num(db.rho) + ", g = " + num(db.g), "> 0", "check --rho and --g");
}

void writeMatrixCsv(AtomicFile& f, const HydroDatabase& db, bool damping)
{
    const int n = db.nModes();
    for (const auto& fr : db.frequencies) {
        const auto& m = damping ? fr.damping : fr.addedMass;
        const std::string w = num(fr.omega);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                f.print("%s,%d,%d,%s\n", w.c_str(), i + 1, j + 1,
                        num(fr.ok ? matrixEntry(m, n, i, j) : kNaN).c_str());
    }
}

void addedMassCsv(AtomicFile& f, const HydroDatabase& db)
{
    f.write(csvHeader(db, "added_mass", "added mass A_ij(omega)", "omega,i,j,value"));
    f.write("omega,i,j,value\n");
    writeMatrixCsv(f, db, false);
}

void dampingCsv(AtomicFile& f, const HydroDatabase& db)
{
    f.write(csvHeader(db, "damping", "radiation damping B_ij(omega)", "omega,i,j,value"));
    f.write("omega,i,j,value\n");
    writeMatrixCsv(f, db, true);
}

void limitsCsv(AtomicFile& f, const HydroDatabase& db)
{
    f.write(csvHeader(db, "added_mass_limits",
                      "added mass limits A_ij(omega -> 0) (limit = zero) and A_ij(omega -> "
                      "infinity) (limit = infinity); empty when not computed",
                      "limit,i,j,value"));
    f.write("limit,i,j,value\n");
    const int n = db.nModes();
    const auto rows = [&](const Eigen::MatrixXd& m, const char* name) {
        if (m.rows() != n || m.cols() != n)
            return;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                f.print("%s,%d,%d,%s\n", name, i + 1, j + 1, num(m(i, j)).c_str());
    };
    rows(db.addedMassZero, "zero");
    rows(db.addedMassInfinity, "infinity");
}

void excitationCsv(AtomicFile& f, const HydroDatabase& db)
{
    f.write(csvHeader(db, "excitation",
                      "wave excitation per unit wave amplitude: froude_krylov + diffraction = "
                      "total",
                      "omega,heading_deg,i,component,re,im"));
    f.write("omega,heading_deg,i,component,re,im\n");
    const int n = db.nModes();
    const int nH = static_cast<int>(db.headings.size());
    for (const auto& fr : db.frequencies) {
        const std::string w = num(fr.omega);
        for (int h = 0; h < nH; ++h) {
            const std::string hd = num(radToDeg(db.headings[static_cast<std::size_t>(h)]));
            for (int i = 0; i < n; ++i) {
                std::complex<double> fk = complexEntry(fr.froudeKrylov, n, nH, i, h);
                std::complex<double> df = complexEntry(fr.diffraction, n, nH, i, h);
                if (!fr.ok)
                    fk = df = {kNaN, kNaN};
                const std::pair<const char*, std::complex<double>> parts[] = {
                    {"froude_krylov", fk}, {"diffraction", df}, {"total", fk + df}};
                for (const auto& [name, v] : parts)
                    f.print("%s,%s,%d,%s,%s,%s\n", w.c_str(), hd.c_str(), i + 1, name,
                            num(v.real()).c_str(), num(v.imag()).c_str());
            }
        }
    }
}

void hydrostaticsCsv(AtomicFile& f, const HydroDatabase& db,
                     const std::vector<BodyHydrostatics>& hs)
{
    f.write(csvHeader(
        db, "hydrostatics",
        "hydrostatics of each body in its own axes (origin = reference point on the calm "
        "waterline). Quantities: volume m^3 (i=j=0), centre_of_buoyancy m (i=1..3 = x,y,z), "
        "waterplane_area m^2, centre_of_flotation m (i=1..3), stiffness C_ij (i,j = 1..6 of "
        "that body; N/m, N, N m) = buoyancy + waterplane restoring about the reference point, "
        "WITHOUT the gravity term of the body's mass",
        "body,quantity,i,j,value"));
    f.write("body,quantity,i,j,value\n");
    for (std::size_t b = 0; b < hs.size(); ++b) {
        const auto& h = hs[b];
        const int bi = static_cast<int>(b) + 1;
        f.print("%d,volume,0,0,%s\n", bi, num(h.volume).c_str());
        for (int k = 0; k < 3; ++k)
            f.print("%d,centre_of_buoyancy,%d,0,%s\n", bi, k + 1,
                    num(h.centreOfBuoyancy[k]).c_str());
        f.print("%d,waterplane_area,0,0,%s\n", bi, num(h.waterplaneArea).c_str());
        for (int k = 0; k < 3; ++k)
            f.print("%d,centre_of_flotation,%d,0,%s\n", bi, k + 1,
                    num(h.centreOfFlotation[k]).c_str());
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                f.print("%d,stiffness,%d,%d,%s\n", bi, i + 1, j + 1,
                        num(h.stiffness(i, j)).c_str());
    }
}

// ---- WAMIT -------------------------------------------------------------------------------

constexpr double kUlen = 1.0; // ULEN = 1 m: L^k = 1, but the exponents are kept for clarity

void wamit1(AtomicFile& f, const HydroDatabase& db)
{
    const int n = db.nModes();
    const double rho = db.rho;
    const auto limit = [&](const Eigen::MatrixXd& m, double per) {
        if (m.rows() != n || m.cols() != n || !m.allFinite())
            return;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                f.print("%15.8E %5d %5d %16.8E\n", per, i + 1, j + 1,
                        m(i, j) / (rho * std::pow(kUlen, radiationLengthExponent(i, j))));
    };
    limit(db.addedMassZero, -1.0);    // PER = -1: infinite period, omega -> 0
    limit(db.addedMassInfinity, 0.0); // PER = 0: zero period, omega -> infinity
    const int nH = static_cast<int>(db.headings.size());
    for (const auto& fr : db.frequencies) {
        if (!frequencyUsable(fr, n, nH))
            continue;
        const double per = 2.0 * kPi / fr.omega;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const double scale = rho * std::pow(kUlen, radiationLengthExponent(i, j));
                f.print("%15.8E %5d %5d %16.8E %16.8E\n", per, i + 1, j + 1,
                        fr.addedMass(i, j) / scale, fr.damping(i, j) / (scale * fr.omega));
            }
    }
}

enum class ExcitationPart { Total, FroudeKrylov, Diffraction };

void wamit3(AtomicFile& f, const HydroDatabase& db, ExcitationPart part)
{
    const int n = db.nModes();
    const int nH = static_cast<int>(db.headings.size());
    for (const auto& fr : db.frequencies) {
        if (!frequencyUsable(fr, n, nH))
            continue;
        const double per = 2.0 * kPi / fr.omega;
        for (int h = 0; h < nH; ++h) {
            const double betaDeg = radToDeg(db.headings[static_cast<std::size_t>(h)]);
            for (int i = 0; i < n; ++i) {
                std::complex<double> x = part == ExcitationPart::FroudeKrylov
                                             ? fr.froudeKrylov(i, h)
                                         : part == ExcitationPart::Diffraction
                                             ? fr.diffraction(i, h)
                                             : fr.froudeKrylov(i, h) + fr.diffraction(i, h);
                // Same time convention as WAMIT (e^{+i omega t}): no conjugation.
                x /= db.rho * db.g * std::pow(kUlen, excitationLengthExponent(i));
                f.print("%15.8E %12.6f %5d %16.8E %12.6f %16.8E %16.8E\n", per, betaDeg, i + 1,
                        std::abs(x), radToDeg(std::arg(x)), x.real(), x.imag());
            }
        }
    }
}

void wamitHst(AtomicFile& f, const HydroDatabase& db, const std::vector<BodyHydrostatics>& hs)
{
    const int n = 6 * static_cast<int>(hs.size());
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double c = (i / 6 == j / 6)
                                 ? hs[static_cast<std::size_t>(i / 6)].stiffness(i % 6, j % 6)
                                 : 0.0;
            f.print("%5d %5d %16.8E\n", i + 1, j + 1,
                    c / (db.rho * db.g * std::pow(kUlen, stiffnessLengthExponent(i, j))));
        }
}

std::string wamitReadme(const HydroDatabase& db, const std::string& base, bool withHst)
{
    std::string s;
    s += std::string(kProjectName) + " " + kVersion + ": WAMIT-style numeric output " + base +
         ".1, " + base + ".3, " + base + ".3fk, " + base + ".3sc" +
         (withHst ? ", " + base + ".hst" : std::string()) + "\n\n";
    s += "ULEN = L = 1 m, rho = " + num(db.rho) + " kg/m^3, g = " + num(db.g) +
         " m/s^2, depth = " + (std::isinf(db.depth) ? std::string("infinite") : num(db.depth)) +
         ", bodies = " + std::to_string(db.nBodies()) + ", lids = " + (db.lids ? "yes" : "no") +
         "\n\n";
    s +=
        "Files (WAMIT User Manual, chapter 4, 'Output files'; no comment lines, so that\n"
        "OpenFAST/HydroDyn, BEMRosetta and other WAMIT readers take them as they are):\n"
        "  .1    PER  I  J  Abar  Bbar        Abar = A/(rho L^k), Bbar = B/(rho omega L^k)\n"
        "        k = 3 (translation-translation), 4 (translation-rotation), 5 (rotation-rotation)\n"
        "        PER = -1: omega -> 0 limit (infinite period); PER = 0: omega -> infinity limit\n"
        "        (zero period); those lines carry Abar only. PER = 2 pi/omega in s otherwise.\n"
        "  .3    PER  BETA  I  |Xbar|  phase  Re(Xbar)  Im(Xbar)   Xbar = X/(rho g A L^m),\n"
        "        m = 2 (force), 3 (moment), A = wave amplitude, phase in degrees.\n"
        "        .3 = total excitation, .3fk = Froude-Krylov part, .3sc = diffraction\n"
        "        (scattering) part; .3 = .3fk + .3sc.\n"
        "  .hst  I  J  Cbar                  Cbar = C/(rho g L^k), k = 2 + number of rotational\n"
        "        indices; buoyancy + waterplane restoring only, WITHOUT the gravity term of the\n"
        "        body mass (-m g z_G in C44, C55 etc. must be added by the user).\n\n";
    s += "Conventions. Time factor e^{+i omega t} in Davit AND in WAMIT: the complex values are\n"
         "written as Davit computes them, without conjugation. The incident wave is\n"
         "eta = Re{A e^{i(omega t - k x cos(beta) - k y sin(beta))}} in both (WAMIT's incident\n"
         "potential (i g A/omega) e^{kz} e^{-ik(x cos beta + y sin beta)}, at finite depth h\n"
         "with cosh k(z+h)/cosh kh for e^{kz} and k tanh kh = omega^2/g), so phases are leads\n"
         "relative to the incident wave crest at the global (study) origin, in both. BETA = the\n"
         "direction in which the waves travel, from +x counter-clockwise (0 deg following,\n"
         "90 deg travelling to +y = port, 180 deg head seas) = WAMIT's beta = Davit's mu.\n"
         "(Nemoh, Capytaine and HAMS use e^{-i omega t}: their excitation is the complex\n"
         "conjugate of these values.)\n\n";
    s += "Modes I, J = 1..6N: body b has 6(b-1)+1 .. 6(b-1)+6 = surge, sway, heave, roll, pitch,\n"
         "yaw about its own reference point; forces and motions are along the STUDY axes (as a\n"
         "WAMIT run whose bodies all have XBODY(4) = 0, origins at each reference point).\n"
         "Axes x forward, y to port, z up.\n";
    for (int b = 0; b < db.nBodies(); ++b) {
        const auto& body = db.bodies[static_cast<std::size_t>(b)];
        s += "  body " + std::to_string(b + 1) + " '" + body.name + "': reference point (" +
             num(body.referencePoint.x()) + ", " + num(body.referencePoint.y()) + ", " +
             num(body.referencePoint.z()) + ") m, yaw " + num(radToDeg(body.yaw)) + " deg, modes " +
             std::to_string(6 * b + 1) + ".." + std::to_string(6 * b + 6) + "\n";
    }
    int failed = 0;
    for (const auto& fr : db.frequencies)
        failed += !frequencyUsable(fr, db.nModes(), static_cast<int>(db.headings.size()));
    if (failed)
        s += "\n" + std::to_string(failed) +
             " frequency(ies) failed (NaN) and are left out of these files; see run.json.\n";
    s += "\nReaders: OpenFAST/HydroDyn and BEMRosetta read .1/.3/.hst as written here. WEC-Sim's\n"
         "BEMIO reads WAMIT .out files, which Davit does not write (not supported yet); use\n"
         "the CSVs there. The same numbers in SI units with headers: added_mass.csv, damping.csv,\n"
         "excitation.csv, hydrostatics.csv in this folder.\n";
    return s;
}

std::string utcNow()
{
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

nlohmann::ordered_json finiteOrNull(double v)
{
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

std::string runJsonText(const HydroDatabase& db, const HydroRunInfo& info)
{
    using json = nlohmann::ordered_json;
    json j;
    j["davit_file"] = "hydro_run";
    j["davit_version"] = kVersion;
    j["created_utc"] = utcNow();
    j["command"] = info.commandLine;
    j["conventions"] = {
        {"time_factor", "exp(+i omega t); real quantity = Re{X exp(i omega t)}"},
        {"phase_reference", "incident wave crest at the study origin; phases are leads"},
        {"heading", "mu = direction the waves travel, from +x counter-clockwise: 0 following, "
                    "90 to port, 180 head seas"},
        {"modes", "i = 1..6N, body b: 6(b-1)+1..6(b-1)+6 = surge, sway, heave, roll, pitch, "
                  "yaw about its reference point, study axes"},
        {"units", "SI"}};
    j["rho_kg_m3"] = db.rho;
    j["g_m_s2"] = db.g;
    j["depth_m"] = std::isinf(db.depth) ? json("infinite") : json(db.depth);
    j["lids"] = db.lids;
    json bodies = json::array();
    for (int b = 0; b < db.nBodies(); ++b) {
        const auto& body = db.bodies[static_cast<std::size_t>(b)];
        json jb = {{"index", b + 1},
                   {"name", body.name},
                   {"reference_point_m",
                    {body.referencePoint.x(), body.referencePoint.y(), body.referencePoint.z()}},
                   {"yaw_deg", radToDeg(body.yaw)},
                   {"wet_panels", body.nWetPanels},
                   {"lid_panels", body.nLidPanels},
                   {"modes", {6 * b + 1, 6 * b + 6}}};
        if (static_cast<std::size_t>(b) < info.bodies.size()) {
            jb["source"] = info.bodies[static_cast<std::size_t>(b)].source;
            jb["mesh_hash"] = info.bodies[static_cast<std::size_t>(b)].meshHash;
        }
        bodies.push_back(jb);
    }
    j["bodies"] = bodies;
    json omegas = json::array();
    for (const auto& fr : db.frequencies)
        omegas.push_back(fr.omega);
    j["omegas_rad_s"] = omegas;
    json headings = json::array();
    for (double h : db.headings)
        headings.push_back(radToDeg(h));
    j["headings_deg"] = headings;
    j["limits_computed"] = {{"zero", db.addedMassZero.size() > 0},
                            {"infinity", db.addedMassInfinity.size() > 0}};
    json settings = json::object();
    for (const auto& [k, v] : info.settings)
        settings[k] = v;
    j["settings"] = settings;
    json timings = json::object();
    for (const auto& [k, v] : info.timings)
        timings[k] = v;
    j["timings_s"] = timings;
    j["checks"] = {
        {"added_mass_asymmetry", finiteOrNull(db.checks.addedMassAsymmetry)},
        {"damping_asymmetry", finiteOrNull(db.checks.dampingAsymmetry)},
        {"damping_min_eigen_ratio", finiteOrNull(db.checks.dampingMinEigenRatio)},
        {"haskind_max_rel_error", finiteOrNull(db.checks.haskindMaxRelError)},
        {"definitions",
         "asymmetry = max |A - A^T| / max |A| over frequencies; min_eigen_ratio = min "
         "eigenvalue of B / max |eigenvalue| (>= 0 up to round-off); haskind = max |F_haskind - "
         "F_direct| / max |F_direct|"}};
    json failed = json::array();
    for (const auto& fr : db.frequencies)
        if (!fr.ok)
            failed.push_back({{"omega", fr.omega}, {"reason", fr.failure}});
    j["failed_frequencies"] = failed;
    json warnings = json::array();
    for (const auto& w : db.checks.warnings)
        warnings.push_back(w);
    for (const auto& w : info.warnings)
        warnings.push_back(w);
    j["warnings"] = warnings;
    return j.dump(2) + "\n";
}

template <class Fn> void writeOne(const std::filesystem::path& file, Fn&& fn)
{
    AtomicFile f(file);
    fn(f);
    f.commit();
}

} // namespace

std::string hydroMeshHash(const PanelMesh& mesh)
{
    std::uint64_t h = 1469598103934665603ULL; // FNV-1a 64 offset basis
    const auto feed = [&h](const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < n; ++k) {
            h ^= p[k];
            h *= 1099511628211ULL;
        }
    };
    for (const auto& v : mesh.vertices()) {
        const double xyz[3] = {v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}; // -0.0 -> +0.0
        feed(xyz, sizeof xyz);
    }
    for (const auto& p : mesh.panels()) {
        const std::int32_t rec[6] = {p.vertices[0],
                                     p.vertices[1],
                                     p.vertices[2],
                                     p.vertices[3],
                                     static_cast<std::int32_t>(p.kind),
                                     p.body};
        feed(rec, sizeof rec);
    }
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void writeAddedMassCsv(const std::filesystem::path& file, const HydroDatabase& db)
{
    requireConsistent(db);
    writeOne(file, [&](AtomicFile& f) { addedMassCsv(f, db); });
}

void writeDampingCsv(const std::filesystem::path& file, const HydroDatabase& db)
{
    requireConsistent(db);
    writeOne(file, [&](AtomicFile& f) { dampingCsv(f, db); });
}

void writeAddedMassLimitsCsv(const std::filesystem::path& file, const HydroDatabase& db)
{
    requireConsistent(db);
    writeOne(file, [&](AtomicFile& f) { limitsCsv(f, db); });
}

void writeExcitationCsv(const std::filesystem::path& file, const HydroDatabase& db)
{
    requireConsistent(db);
    writeOne(file, [&](AtomicFile& f) { excitationCsv(f, db); });
}

void writeHydrostaticsCsv(const std::filesystem::path& file, const HydroDatabase& db,
                          const std::vector<BodyHydrostatics>& hydrostatics)
{
    requireConsistent(db);
    writeOne(file, [&](AtomicFile& f) { hydrostaticsCsv(f, db, hydrostatics); });
}

void writeRunJson(const std::filesystem::path& file, const HydroDatabase& db,
                  const HydroRunInfo& info)
{
    requireConsistent(db);
    writeOne(file, [&](AtomicFile& f) { f.write(runJsonText(db, info)); });
}

namespace {
std::vector<AtomicFile> wamitFiles(const std::filesystem::path& base, const HydroDatabase& db,
                                   const std::vector<BodyHydrostatics>& hs)
{
    std::vector<AtomicFile> files;
    const auto make = [&](const std::string& ext) -> AtomicFile& {
        std::filesystem::path p = base;
        p += ext;
        files.emplace_back(p);
        return files.back();
    };
    wamit1(make(".1"), db);
    wamit3(make(".3"), db, ExcitationPart::Total);
    wamit3(make(".3fk"), db, ExcitationPart::FroudeKrylov);
    wamit3(make(".3sc"), db, ExcitationPart::Diffraction);
    if (!hs.empty())
        wamitHst(make(".hst"), db, hs);
    std::filesystem::path readme = base;
    readme += "_wamit_README.txt";
    files.emplace_back(readme);
    files.back().write(wamitReadme(db, base.filename().string(), !hs.empty()));
    return files;
}

void checkHydrostaticsCount(const HydroDatabase& db, const std::vector<BodyHydrostatics>& hs)
{
    DAVIT_REQUIRE(hs.empty() || static_cast<int>(hs.size()) == db.nBodies(),
                  "hydrostatics must be given for every body or for none",
                  std::to_string(hs.size()) + " entries", std::to_string(db.nBodies()) + " bodies",
                  "pass one BodyHydrostatics per body");
}
} // namespace

void writeWamitFiles(const std::filesystem::path& wamitBase, const HydroDatabase& db,
                     const std::vector<BodyHydrostatics>& hydrostatics)
{
    requireConsistent(db);
    checkHydrostaticsCount(db, hydrostatics);
    auto files = wamitFiles(wamitBase, db, hydrostatics);
    for (auto& f : files)
        f.close();
    for (auto& f : files)
        f.commit();
}

void writeHydroResults(const std::filesystem::path& dir, const HydroDatabase& db,
                       const std::vector<BodyHydrostatics>& hydrostatics, const HydroRunInfo& info)
{
    requireConsistent(db);
    checkHydrostaticsCount(db, hydrostatics);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw FileError(dir.string(), 0, "cannot create the output folder (" + ec.message() + ")",
                        "give a writable folder with --out");

    // Everything goes to temporary files first; only when all are complete are they renamed.
    std::vector<AtomicFile> files;
    files.reserve(16);
    const auto make = [&](const char* name) -> AtomicFile& {
        files.emplace_back(dir / name);
        return files.back();
    };
    addedMassCsv(make("added_mass.csv"), db);
    dampingCsv(make("damping.csv"), db);
    limitsCsv(make("added_mass_limits.csv"), db);
    excitationCsv(make("excitation.csv"), db);
    if (!hydrostatics.empty())
        hydrostaticsCsv(make("hydrostatics.csv"), db, hydrostatics);
    for (auto& f : wamitFiles(dir / "davit", db, hydrostatics))
        files.push_back(std::move(f));
    make("run.json").write(runJsonText(db, info));
    for (auto& f : files)
        f.close();
    for (auto& f : files)
        f.commit();
}

} // namespace davit
