#include "store/serialize.h"

#include "base/error.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace davit::store {

namespace {
constexpr std::string_view kFrequencyMagic = "DHF1";
// Version 2 added reciprocalCondition (rows) and symmetry, nUnknowns, timings (run data);
// version 1 blobs are still read (those members keep their defaults).
constexpr std::uint16_t kFrequencyVersion = 3; // 3: encounter-frequency scattering set
constexpr std::string_view kRunMagic = "DHR1";
constexpr std::uint16_t kRunVersion = 3; // 3: K = 0 scattering set
constexpr std::string_view kMotionMagic = "DMC1";
constexpr std::uint16_t kMotionVersion = 2; // 2: MotionFlag bits per cell (v1: none)
constexpr std::string_view kStatisticsMagic = "DLS1";
constexpr std::uint16_t kStatisticsVersion = 3; // 2: cell doubts (flags and their numbers);
                                                // 3: their static eigenvalue
constexpr std::string_view kPolarMagic = "DPG1";
constexpr std::uint16_t kPolarVersion = 2; // 2: cell flags and notes
constexpr std::string_view kPolarSetMagic = "DPS1";
constexpr std::uint16_t kPolarSetVersion = 2; // 2: grids of kPolarVersion 2
// A matrix dimension above this is not a Davit result (guards allocation on a damaged blob).
constexpr std::uint32_t kMaxDimension = 1u << 24;

[[noreturn]] void damaged(const std::string& what, const std::string& problem,
                          const std::string& found, const std::string& expected)
{
    throw InputError("the cache entry " + what + " is damaged: " + problem, found, expected,
                     "run 'davit-cli db check'; the entry is recomputed when it is needed");
}

std::string shape(const Eigen::MatrixXd& m)
{
    return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}
std::string shape(const Eigen::MatrixXcd& m)
{
    return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

template <typename M>
void requireShape(const M& m, Eigen::Index rows, Eigen::Index cols, const char* name,
                  const std::string& what)
{
    if (m.rows() != rows || m.cols() != cols)
        damaged(what, std::string(name) + " has the wrong shape", shape(m),
                std::to_string(rows) + " x " + std::to_string(cols));
}

template <typename M> void requireFinite(const M& m, const char* name, const std::string& what)
{
    if (!m.allFinite())
        damaged(what, std::string(name) + " holds a value that is not finite in a solved row",
                "NaN or Inf", "finite values (a failed row has ok = 0)");
}

/// A solved row (ok) has the shapes of HydroFrequencyResult (hydro_result.h) and finite values;
/// a failed row is NaN by definition and is only read.
void validateSolvedRow(const HydroFrequencyResult& f, const std::string& what)
{
    const Eigen::Index n = f.addedMass.rows(), nh = f.froudeKrylov.cols(),
                       np = f.radiatedElevation.rows();
    requireShape(f.addedMass, n, n, "the added-mass matrix", what);
    requireShape(f.damping, n, n, "the damping matrix", what);
    requireShape(f.froudeKrylov, n, nh, "the Froude-Krylov force", what);
    requireShape(f.diffraction, n, nh, "the diffraction force", what);
    requireShape(f.radiatedElevation, np, n, "the radiated elevation", what);
    requireShape(f.diffractedElevation, np, nh, "the diffracted elevation", what);
    requireFinite(f.addedMass, "the added-mass matrix", what);
    requireFinite(f.damping, "the damping matrix", what);
    requireFinite(f.froudeKrylov, "the Froude-Krylov force", what);
    requireFinite(f.diffraction, "the diffraction force", what);
    requireFinite(f.radiatedElevation, "the radiated elevation", what);
    requireFinite(f.diffractedElevation, "the diffracted elevation", what);
    const Eigen::Index nw = static_cast<Eigen::Index>(f.scattering.waves.size());
    if (nw > 0) {
        requireShape(f.scattering.potential, n, nw, "the scattering potential", what);
        requireShape(f.scattering.fieldPotential, np, nw, "the scattering field potential", what);
        requireFinite(f.scattering.potential, "the scattering potential", what);
        requireFinite(f.scattering.fieldPotential, "the scattering field potential", what);
    }
}
} // namespace

// ---- ByteWriter -----------------------------------------------------------------------------

void ByteWriter::u16(std::uint16_t v)
{
    for (int i = 0; i < 2; ++i)
        m_bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void ByteWriter::u32(std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        m_bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void ByteWriter::u64(std::uint64_t v)
{
    for (int i = 0; i < 8; ++i)
        m_bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void ByteWriter::f64(double v)
{
    u64(std::bit_cast<std::uint64_t>(v));
}
void ByteWriter::str(std::string_view s)
{
    u64(s.size());
    raw(s.data(), s.size());
}
void ByteWriter::raw(const void* data, std::size_t size)
{
    const auto* p = static_cast<const std::uint8_t*>(data);
    m_bytes.insert(m_bytes.end(), p, p + size);
}

void ByteWriter::matrix(const Eigen::MatrixXd& m)
{
    u32(static_cast<std::uint32_t>(m.rows()));
    u32(static_cast<std::uint32_t>(m.cols()));
    // Eigen's default storage is column-major and contiguous: on a little-endian machine the
    // coefficients are already in the file's byte order.
    if constexpr (std::endian::native == std::endian::little) {
        raw(m.data(), 8 * static_cast<std::size_t>(m.size()));
    } else {
        for (Eigen::Index k = 0; k < m.size(); ++k)
            f64(m.data()[k]);
    }
}

void ByteWriter::matrix(const Eigen::MatrixXcd& m)
{
    u32(static_cast<std::uint32_t>(m.rows()));
    u32(static_cast<std::uint32_t>(m.cols()));
    // std::complex<double> is laid out as (re, im) (C++ [complex.numbers]).
    if constexpr (std::endian::native == std::endian::little) {
        raw(m.data(), 16 * static_cast<std::size_t>(m.size()));
    } else {
        for (Eigen::Index k = 0; k < m.size(); ++k) {
            f64(m.data()[k].real());
            f64(m.data()[k].imag());
        }
    }
}

void ByteWriter::doubles(const std::vector<double>& v)
{
    u64(v.size());
    for (const double d : v)
        f64(d);
}

void ByteWriter::strings(const std::vector<std::string>& v)
{
    u64(v.size());
    for (const auto& s : v)
        str(s);
}

void ByteWriter::header(std::string_view magic, std::uint16_t version)
{
    raw(magic.data(), magic.size());
    u16(version);
}

// ---- ByteReader -----------------------------------------------------------------------------

ByteReader::ByteReader(const std::uint8_t* data, std::size_t size, std::string what)
    : m_data(data), m_size(size), m_what(std::move(what))
{
}

const std::uint8_t* ByteReader::need(std::size_t n)
{
    if (n > m_size - m_pos)
        throw InputError("the cache entry " + m_what + " is truncated or damaged",
                         std::to_string(m_size) + " bytes",
                         "at least " + std::to_string(m_pos + n) + " bytes",
                         "run 'davit-cli db check', then 'davit-cli db clear' if it fails");
    const std::uint8_t* p = m_data + m_pos;
    m_pos += n;
    return p;
}

std::uint8_t ByteReader::u8()
{
    return *need(1);
}
std::uint16_t ByteReader::u16()
{
    const auto* p = need(2);
    return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t ByteReader::u32()
{
    const auto* p = need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= std::uint32_t(p[i]) << (8 * i);
    return v;
}
std::uint64_t ByteReader::u64()
{
    const auto* p = need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
        v |= std::uint64_t(p[i]) << (8 * i);
    return v;
}
double ByteReader::f64()
{
    return std::bit_cast<double>(u64());
}

std::string ByteReader::str()
{
    const std::uint64_t n = u64();
    const auto* p = need(static_cast<std::size_t>(n));
    return std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n));
}

Eigen::MatrixXd ByteReader::matrix()
{
    const std::uint32_t rows = u32(), cols = u32();
    if (rows > kMaxDimension || cols > kMaxDimension)
        need(m_size + 1); // throws: no sane result has such a shape
    const std::size_t n = std::size_t(rows) * cols;
    const auto* p = need(8 * n);
    Eigen::MatrixXd m(rows, cols);
    if constexpr (std::endian::native == std::endian::little) {
        if (n > 0)
            std::memcpy(m.data(), p, 8 * n);
    } else {
        for (std::size_t k = 0; k < n; ++k) {
            std::uint64_t v = 0;
            for (int i = 0; i < 8; ++i)
                v |= std::uint64_t(p[8 * k + i]) << (8 * i);
            m.data()[k] = std::bit_cast<double>(v);
        }
    }
    return m;
}

Eigen::MatrixXcd ByteReader::complexMatrix()
{
    const std::uint32_t rows = u32(), cols = u32();
    if (rows > kMaxDimension || cols > kMaxDimension)
        need(m_size + 1);
    const std::size_t n = std::size_t(rows) * cols;
    if (16 * n > m_size - m_pos)
        need(16 * n); // throws
    Eigen::MatrixXcd m(rows, cols);
    if constexpr (std::endian::native == std::endian::little) {
        const auto* p = need(16 * n);
        if (n > 0)
            std::memcpy(static_cast<void*>(m.data()), p, 16 * n);
    } else {
        for (std::size_t k = 0; k < n; ++k) {
            const double re = f64();
            const double im = f64();
            m.data()[k] = {re, im};
        }
    }
    return m;
}

std::uint64_t ByteReader::count(std::size_t minBytesEach)
{
    const std::uint64_t n = u64();
    if (minBytesEach > 0 && n > (m_size - m_pos) / minBytesEach)
        throw InputError("the cache entry " + m_what + " is damaged", std::to_string(n) + " items",
                         "a count that fits the entry",
                         "run 'davit-cli db check', then 'davit-cli db clear' if it fails");
    return n;
}

std::vector<double> ByteReader::doubles()
{
    std::vector<double> v(static_cast<std::size_t>(count(8)));
    for (auto& d : v)
        d = f64();
    return v;
}

std::vector<std::string> ByteReader::strings()
{
    std::vector<std::string> v(static_cast<std::size_t>(count(8)));
    for (auto& s : v)
        s = str();
    return v;
}

std::uint16_t ByteReader::header(std::string_view magic, std::uint16_t maxVersion)
{
    const auto* p = need(magic.size());
    if (std::memcmp(p, magic.data(), magic.size()) != 0)
        throw InputError("the cache entry " + m_what + " is not of the expected kind",
                         std::string(reinterpret_cast<const char*>(p), magic.size()),
                         std::string(magic), "run 'davit-cli db clear' to drop damaged entries");
    const std::uint16_t version = u16();
    if (version == 0 || version > maxVersion)
        throw InputError("the cache entry " + m_what + " has a format this Davit does not know",
                         std::to_string(version), "<= " + std::to_string(maxVersion),
                         "use a newer Davit or another cache file (--cache FILE)");
    return version;
}

void ByteReader::expectEnd()
{
    if (!atEnd())
        throw InputError("the cache entry " + m_what + " has unexpected trailing bytes",
                         std::to_string(m_size - m_pos), "0",
                         "run 'davit-cli db clear' to drop damaged entries");
}

// ---- hydro rows -----------------------------------------------------------------------------

namespace {

void writeScattering(ByteWriter& w, const ScatteringSet& s)
{
    w.u64(s.waves.size());
    for (const IncidentWave& x : s.waves) {
        w.f64(x.direction);
        w.f64(x.omega);
    }
    w.matrix(s.potential);
    w.matrix(s.fieldPotential);
}

ScatteringSet readScattering(ByteReader& r, const std::string& what)
{
    ScatteringSet s;
    s.waves.resize(static_cast<std::size_t>(r.count(16)));
    for (IncidentWave& x : s.waves) {
        x.direction = r.f64();
        x.omega = r.f64();
    }
    s.potential = r.complexMatrix();
    s.fieldPotential = r.complexMatrix();
    const auto nw = static_cast<Eigen::Index>(s.waves.size());
    if (s.potential.cols() != nw || s.fieldPotential.cols() != nw)
        throw InputError("the cache entry " + what + " is damaged",
                         std::to_string(s.potential.cols()) + " scattering columns",
                         std::to_string(nw) + " waves", "run 'davit-cli db clear'");
    return s;
}

} // namespace

Bytes encodeHydroFrequency(const HydroFrequencyResult& r)
{
    ByteWriter w;
    w.header(kFrequencyMagic, kFrequencyVersion);
    w.f64(r.omega);
    w.u8(r.ok ? 1 : 0);
    w.str(r.failure);
    w.matrix(r.addedMass);
    w.matrix(r.damping);
    w.matrix(r.froudeKrylov);
    w.matrix(r.diffraction);
    w.matrix(r.radiatedElevation);
    w.matrix(r.diffractedElevation);
    w.f64(r.reciprocalCondition);
    writeScattering(w, r.scattering);
    return w.take();
}

HydroFrequencyResult decodeHydroFrequency(const Bytes& bytes, const std::string& what)
{
    ByteReader r(bytes, what);
    const std::uint16_t version = r.header(kFrequencyMagic, kFrequencyVersion);
    HydroFrequencyResult f;
    f.omega = r.f64();
    const std::uint8_t ok = r.u8();
    if (ok > 1)
        damaged(what, "the ok flag is neither 0 nor 1", std::to_string(ok), "0 or 1");
    f.ok = ok == 1;
    if (f.ok && !(std::isfinite(f.omega) && f.omega > 0.0))
        damaged(what, "the wave frequency is not positive", std::to_string(f.omega), "> 0 rad/s");
    f.failure = r.str();
    f.addedMass = r.matrix();
    f.damping = r.matrix();
    f.froudeKrylov = r.complexMatrix();
    f.diffraction = r.complexMatrix();
    f.radiatedElevation = r.complexMatrix();
    f.diffractedElevation = r.complexMatrix();
    if (version >= 2)
        f.reciprocalCondition = r.f64();
    if (version >= 3)
        f.scattering = readScattering(r, what);
    r.expectEnd();
    if (f.ok)
        validateSolvedRow(f, what);
    return f;
}

Bytes encodeHydroRunData(const HydroDatabase& db)
{
    ByteWriter w;
    w.header(kRunMagic, kRunVersion);
    w.u32(static_cast<std::uint32_t>(db.bodies.size()));
    for (const auto& b : db.bodies) {
        w.str(b.name);
        for (int k = 0; k < 3; ++k)
            w.f64(b.referencePoint[k]);
        w.f64(b.yaw);
        w.u32(static_cast<std::uint32_t>(b.nWetPanels));
        w.u32(static_cast<std::uint32_t>(b.nLidPanels));
    }
    w.doubles(db.headings);
    w.f64(db.rho);
    w.f64(db.g);
    w.f64(db.depth);
    w.u8(db.lids ? 1 : 0);
    w.u64(db.fieldPoints.size());
    for (const auto& p : db.fieldPoints)
        for (int k = 0; k < 3; ++k)
            w.f64(p[k]);
    w.matrix(db.addedMassZero);
    w.matrix(db.addedMassInfinity);
    w.f64(db.checks.addedMassAsymmetry);
    w.f64(db.checks.dampingAsymmetry);
    w.f64(db.checks.dampingMinEigenRatio);
    w.f64(db.checks.haskindMaxRelError);
    w.strings(db.checks.warnings);
    w.str(db.symmetry);
    w.u32(static_cast<std::uint32_t>(db.nUnknowns));
    const HydroTimings& t = db.timings;
    for (const double v : {t.rankine, t.limits, t.waveAssembly, t.factorisation, t.solves, t.total})
        w.f64(v);
    w.u32(static_cast<std::uint32_t>(t.nFrequencies));
    writeScattering(w, db.scatteringZero);
    return w.take();
}

void decodeHydroRunData(const Bytes& bytes, const std::string& what, HydroDatabase& db)
{
    ByteReader r(bytes, what);
    const std::uint16_t version = r.header(kRunMagic, kRunVersion);
    // A body takes at least 48 bytes: name length, reference point, yaw, two panel counts.
    const std::uint32_t nBodies = r.u32();
    if (nBodies > bytes.size() / 48)
        damaged(what, "the body count does not fit the entry", std::to_string(nBodies),
                "<= " + std::to_string(bytes.size() / 48));
    db.bodies.assign(nBodies, {});
    for (auto& b : db.bodies) {
        b.name = r.str();
        for (int k = 0; k < 3; ++k)
            b.referencePoint[k] = r.f64();
        b.yaw = r.f64();
        b.nWetPanels = static_cast<int>(r.u32());
        b.nLidPanels = static_cast<int>(r.u32());
    }
    db.headings = r.doubles();
    db.rho = r.f64();
    db.g = r.f64();
    db.depth = r.f64();
    const std::uint8_t lids = r.u8();
    if (lids > 1)
        damaged(what, "the lids flag is neither 0 nor 1", std::to_string(lids), "0 or 1");
    db.lids = lids == 1;
    const std::uint64_t nPoints = r.count(24);
    db.fieldPoints.assign(static_cast<std::size_t>(nPoints), Eigen::Vector3d::Zero());
    for (auto& p : db.fieldPoints)
        for (int k = 0; k < 3; ++k)
            p[k] = r.f64();
    db.addedMassZero = r.matrix();
    db.addedMassInfinity = r.matrix();
    db.checks.addedMassAsymmetry = r.f64();
    db.checks.dampingAsymmetry = r.f64();
    db.checks.dampingMinEigenRatio = r.f64();
    db.checks.haskindMaxRelError = r.f64();
    db.checks.warnings = r.strings();
    db.symmetry = "none";
    db.nUnknowns = 0;
    db.timings = {};
    if (version >= 2) {
        db.symmetry = r.str();
        db.nUnknowns = static_cast<int>(r.u32());
        HydroTimings& t = db.timings;
        for (double* v :
             {&t.rankine, &t.limits, &t.waveAssembly, &t.factorisation, &t.solves, &t.total})
            *v = r.f64();
        t.nFrequencies = static_cast<int>(r.u32());
    }
    db.scatteringZero = ScatteringSet{};
    if (version >= 3)
        db.scatteringZero = readScattering(r, what);
    r.expectEnd();
    const auto n = static_cast<Eigen::Index>(6 * db.bodies.size());
    if (db.addedMassZero.size() > 0)
        requireShape(db.addedMassZero, n, n, "A(0)", what);
    if (db.addedMassInfinity.size() > 0)
        requireShape(db.addedMassInfinity, n, n, "A(inf)", what);
}

// ---- motion results -------------------------------------------------------------------------

Bytes encodeMotionCells(const MotionCells& m)
{
    DAVIT_REQUIRE(m.xi.size() == m.nCells() && m.elevation.size() == m.nCells() && m.nModes > 0,
                  "motion results do not match their grid", std::to_string(m.xi.size()) + " cells",
                  std::to_string(m.nCells()) + " cells", "fill one entry per cell");
    ByteWriter w;
    w.header(kMotionMagic, kMotionVersion);
    w.doubles(m.speeds);
    w.doubles(m.headings);
    w.doubles(m.omegas);
    w.u32(static_cast<std::uint32_t>(m.nModes));
    // All cells as one 6N x nCells complex matrix, then η as an nCells x 1 matrix.
    Eigen::MatrixXcd xi(m.nModes, static_cast<Eigen::Index>(m.nCells()));
    for (std::size_t c = 0; c < m.nCells(); ++c) {
        DAVIT_REQUIRE(m.xi[c].size() == m.nModes, "a motion vector has the wrong size",
                      std::to_string(m.xi[c].size()), std::to_string(m.nModes),
                      "one entry per mode");
        xi.col(static_cast<Eigen::Index>(c)) = m.xi[c];
    }
    w.matrix(xi);
    w.matrix(Eigen::MatrixXcd(Eigen::Map<const Eigen::VectorXcd>(
        m.elevation.data(), static_cast<Eigen::Index>(m.elevation.size()))));
    DAVIT_REQUIRE(m.flags.empty() || m.flags.size() == m.nCells(),
                  "motion flags do not match their grid", std::to_string(m.flags.size()),
                  std::to_string(m.nCells()) + " or 0", "one entry per cell");
    w.u64(m.flags.size());
    w.raw(m.flags.data(), m.flags.size());
    DAVIT_REQUIRE(m.probeXi.size() == m.nProbeCells() && m.probeElevation.size() == m.nProbeCells(),
                  "motion probes do not match their grid", std::to_string(m.probeXi.size()),
                  std::to_string(m.nProbeCells()), "one entry per probe cell");
    w.doubles(m.probeOmegas);
    Eigen::MatrixXcd px(m.nModes, static_cast<Eigen::Index>(m.nProbeCells()));
    for (std::size_t c = 0; c < m.nProbeCells(); ++c) {
        DAVIT_REQUIRE(m.probeXi[c].size() == m.nModes, "a motion vector has the wrong size",
                      std::to_string(m.probeXi[c].size()), std::to_string(m.nModes),
                      "one entry per mode");
        px.col(static_cast<Eigen::Index>(c)) = m.probeXi[c];
    }
    w.matrix(px);
    w.matrix(Eigen::MatrixXcd(Eigen::Map<const Eigen::VectorXcd>(
        m.probeElevation.data(), static_cast<Eigen::Index>(m.probeElevation.size()))));
    return w.take();
}

MotionCells decodeMotionCells(const Bytes& bytes, const std::string& what)
{
    ByteReader r(bytes, what);
    const std::uint16_t version = r.header(kMotionMagic, kMotionVersion);
    MotionCells m;
    m.speeds = r.doubles();
    m.headings = r.doubles();
    m.omegas = r.doubles();
    const std::uint32_t nModes = r.u32();
    // What encodeMotionCells guarantees (at least one mode), so that a decoded blob encodes
    // again: a damaged count of 0, or one beyond int, is refused here.
    if (nModes == 0 || nModes > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
        throw InputError("the cache entry " + what +
                             " is damaged: its motion results have no "
                             "valid mode count",
                         std::to_string(nModes) + " modes", "at least 1 (6 per body)",
                         "run 'davit-cli db clear' to drop damaged entries");
    m.nModes = static_cast<int>(nModes);
    const Eigen::MatrixXcd xi = r.complexMatrix();
    const Eigen::MatrixXcd eta = r.complexMatrix();
    Eigen::MatrixXcd px, pe;
    if (version >= 2) {
        m.flags.resize(static_cast<std::size_t>(r.count(1)));
        for (auto& f : m.flags)
            f = r.u8();
        m.probeOmegas = r.doubles();
        px = r.complexMatrix();
        pe = r.complexMatrix();
    }
    r.expectEnd();
    const auto n = static_cast<Eigen::Index>(m.nCells());
    if (!m.flags.empty() && m.flags.size() != m.nCells())
        damaged(what, "motion flags of another grid", std::to_string(m.flags.size()),
                std::to_string(m.nCells()));
    if (xi.rows() != m.nModes || xi.cols() != n || eta.rows() != n || eta.cols() != 1)
        throw InputError("the cache entry " + what + " does not match its grid",
                         std::to_string(xi.rows()) + " x " + std::to_string(xi.cols()),
                         std::to_string(m.nModes) + " x " + std::to_string(n),
                         "run 'davit-cli db clear' to drop damaged entries");
    m.xi.resize(m.nCells());
    m.elevation.resize(m.nCells());
    for (Eigen::Index c = 0; c < n; ++c) {
        m.xi[static_cast<std::size_t>(c)] = xi.col(c);
        m.elevation[static_cast<std::size_t>(c)] = eta(c, 0);
    }
    const auto np = static_cast<Eigen::Index>(m.nProbeCells());
    if (version >= 2) {
        if (px.rows() != (np > 0 ? m.nModes : px.rows()) || px.cols() != np || pe.rows() != np ||
            (np > 0 && pe.cols() != 1))
            damaged(what, "motion probes of another grid",
                    std::to_string(px.rows()) + " x " + std::to_string(px.cols()),
                    std::to_string(m.nModes) + " x " + std::to_string(np));
        m.probeXi.resize(m.nProbeCells());
        m.probeElevation.resize(m.nProbeCells());
        for (Eigen::Index c = 0; c < np; ++c) {
            m.probeXi[static_cast<std::size_t>(c)] = px.col(c);
            m.probeElevation[static_cast<std::size_t>(c)] = pe(c, 0);
        }
    }
    return m;
}

// ---- statistics -----------------------------------------------------------------------------

namespace {
/// The numbers of a CellDoubt, in a fixed order (flags first, as a double: exact below 2^53);
/// statistics version 2 had the first 10 (without the static eigenvalue).
constexpr int kDoubtFields = 11;
std::array<double*, kDoubtFields - 1> doubtNumbers(CellDoubt& d)
{
    return {&d.shareAboveGrid,  &d.shareBelowGrid, &d.shareWaveFrequencyDiffraction,
            &d.shareRestraint,  &d.shareGapBand,   &d.truncatedShare,
            &d.froude,          &d.rollAmplitude,  &d.rollLimit,
            &d.staticEigenvalue};
}

/// A doubt grid as its shape and a kDoubtFields x nCells matrix (no cells: an empty grid).
void writeDoubts(ByteWriter& w, const CellDoubtGrid& g)
{
    w.u32(static_cast<std::uint32_t>(g.nSpeeds));
    w.u32(static_cast<std::uint32_t>(g.nHeadings));
    Eigen::MatrixXd m(kDoubtFields, static_cast<Eigen::Index>(g.cells.size()));
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
        CellDoubt d = g.cells[k];
        const auto c = static_cast<Eigen::Index>(k);
        m(0, c) = d.flags;
        int row = 1;
        for (double* v : doubtNumbers(d))
            m(row++, c) = *v;
    }
    w.matrix(m);
}

CellDoubtGrid readDoubts(ByteReader& r, Eigen::Index ns, Eigen::Index nh, const std::string& what,
                         int fields)
{
    CellDoubtGrid g;
    g.nSpeeds = static_cast<int>(r.u32());
    g.nHeadings = static_cast<int>(r.u32());
    const Eigen::MatrixXd m = r.matrix();
    if (m.cols() == 0)
        return CellDoubtGrid{};
    if (g.nSpeeds != ns || g.nHeadings != nh)
        damaged(what, "cell flags of another grid",
                std::to_string(g.nSpeeds) + " x " + std::to_string(g.nHeadings),
                std::to_string(ns) + " x " + std::to_string(nh));
    requireShape(m, fields, ns * nh, "the cell flags", what);
    g.cells.resize(static_cast<std::size_t>(ns * nh));
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
        CellDoubt& d = g.cells[static_cast<std::size_t>(c)];
        const double f = m(0, c);
        if (!(f >= 0.0 && f <= 65535.0 && f == std::floor(f)))
            damaged(what, "a cell flag word out of range", std::to_string(f), "0 .. 65535");
        d.flags = static_cast<std::uint16_t>(f);
        int row = 1;
        for (double* v : doubtNumbers(d))
            if (row < fields)
                *v = m(row++, c);
    }
    return g;
}
} // namespace

Bytes encodeLarStatistics(const LarStatistics& s)
{
    ByteWriter w;
    w.header(kStatisticsMagic, kStatisticsVersion);
    w.doubles(s.speeds);
    w.doubles(s.headings);
    w.str(s.seaState);
    w.f64(s.waveEnergyCoverage);
    w.u32(kConfigurationCount);
    w.u32(kLarParameterCount);
    for (int c = 0; c < kConfigurationCount; ++c)
        for (int p = 0; p < kLarParameterCount; ++p) {
            w.matrix(s.rms[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)]);
            w.matrix(s.tz[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)]);
            writeDoubts(w, s.doubts[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)]);
        }
    return w.take();
}

LarStatistics decodeLarStatistics(const Bytes& bytes, const std::string& what)
{
    ByteReader r(bytes, what);
    const std::uint16_t version = r.header(kStatisticsMagic, kStatisticsVersion);
    LarStatistics s;
    s.speeds = r.doubles();
    s.headings = r.doubles();
    s.seaState = r.str();
    s.waveEnergyCoverage = r.f64();
    const std::uint32_t nc = r.u32(), np = r.u32();
    if (nc != kConfigurationCount || np != kLarParameterCount)
        throw InputError("the cache entry " + what + " has another set of parameters",
                         std::to_string(nc) + " x " + std::to_string(np),
                         std::to_string(kConfigurationCount) + " x " +
                             std::to_string(kLarParameterCount),
                         "it was written by another Davit version; it will be recomputed after "
                         "'davit-cli db clear'");
    const auto ns = static_cast<Eigen::Index>(s.speeds.size()),
               nh = static_cast<Eigen::Index>(s.headings.size());
    for (int c = 0; c < kConfigurationCount; ++c)
        for (int p = 0; p < kLarParameterCount; ++p) {
            auto& rms = s.rms[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
            auto& tz = s.tz[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
            rms = r.matrix();
            tz = r.matrix();
            requireShape(rms, ns, nh, "an RMS matrix", what);
            requireShape(tz, ns, nh, "a Tz matrix", what);
            if (version >= 2)
                s.doubts[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)] =
                    readDoubts(r, ns, nh, what, version >= 3 ? kDoubtFields : 10);
        }
    r.expectEnd();
    return s;
}

// ---- polar grids ----------------------------------------------------------------------------

namespace {
void writeGrid(ByteWriter& w, const PolarGrid& g)
{
    for (const std::string* s :
         {&g.parameter, &g.label, &g.unit, &g.statistic, &g.configuration, &g.seaState})
        w.str(*s);
    w.doubles(g.speeds);
    w.doubles(g.headings);
    w.matrix(g.values);
    w.f64(g.limit);
    w.u64(g.flags.size());
    for (std::uint16_t f : g.flags)
        w.u16(f);
    w.strings(g.notes);
}

PolarGrid readGrid(ByteReader& r, const std::string& what, std::uint16_t version)
{
    PolarGrid g;
    for (std::string* s :
         {&g.parameter, &g.label, &g.unit, &g.statistic, &g.configuration, &g.seaState})
        *s = r.str();
    g.speeds = r.doubles();
    g.headings = r.doubles();
    g.values = r.matrix();
    g.limit = r.f64();
    requireShape(g.values, static_cast<Eigen::Index>(g.speeds.size()),
                 static_cast<Eigen::Index>(g.headings.size()), "a polar grid", what);
    if (version >= 2) {
        g.flags.resize(static_cast<std::size_t>(r.count(2)));
        for (auto& f : g.flags)
            f = r.u16();
        g.notes = r.strings();
        const auto n = static_cast<std::size_t>(g.values.size());
        if ((!g.flags.empty() && g.flags.size() != n) || (!g.notes.empty() && g.notes.size() != n))
            damaged(what, "cell flags of another grid", std::to_string(g.flags.size()),
                    std::to_string(n));
    }
    return g;
}
} // namespace

Bytes encodePolarGrid(const PolarGrid& g)
{
    ByteWriter w;
    w.header(kPolarMagic, kPolarVersion);
    writeGrid(w, g);
    return w.take();
}

PolarGrid decodePolarGrid(const Bytes& bytes, const std::string& what)
{
    ByteReader r(bytes, what);
    const std::uint16_t version = r.header(kPolarMagic, kPolarVersion);
    PolarGrid g = readGrid(r, what, version);
    r.expectEnd();
    return g;
}

Bytes encodePolarGrids(const std::vector<PolarGrid>& grids)
{
    ByteWriter w;
    w.header(kPolarSetMagic, kPolarSetVersion);
    w.u64(grids.size());
    for (const PolarGrid& g : grids)
        writeGrid(w, g);
    return w.take();
}

std::vector<PolarGrid> decodePolarGrids(const Bytes& bytes, const std::string& what)
{
    ByteReader r(bytes, what);
    const std::uint16_t version = r.header(kPolarSetMagic, kPolarSetVersion);
    // A grid has at least six strings, two lists, a matrix shape and the limit: 80 bytes.
    std::vector<PolarGrid> grids(static_cast<std::size_t>(r.count(80)));
    for (PolarGrid& g : grids)
        g = readGrid(r, what, version);
    r.expectEnd();
    return grids;
}

} // namespace davit::store
