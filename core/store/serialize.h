#pragma once
// Binary serialisation of results into cache blobs. Little-endian, doubles bit-exact (a value
// read back is identical to the value written, NaN payloads included). Eigen matrices carry
// their shape (rows, cols as uint32) and are stored column-major; complex as (re, im) pairs.
// Every blob starts with a 4-byte magic and a uint16 format version; a reader that meets a
// truncated or foreign blob throws InputError instead of reading past the end.
// Every cache blob format of Davit is here (one set of encoding helpers): hydro frequency rows
// and run data (DHF1, DHR1), motion results (DMC1, format 2 with motion flags), stage-2
// statistics (DLS1, format 2 with cell doubts), polar grids (DPG1, format 2 with cell flags and
// notes) and sets of polar grids (DPS1). Older formats are still read (the new parts empty).

#include "hydro/hydro_result.h"
#include "ops/lar_statistics.h"
#include "ops/polar_grid.h"

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace davit::store {

using Bytes = std::vector<std::uint8_t>;

class ByteWriter {
public:
    void u8(std::uint8_t v) { m_bytes.push_back(v); }
    void u16(std::uint16_t v);
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void f64(double v);
    void str(std::string_view s);
    void raw(const void* data, std::size_t size);
    void matrix(const Eigen::MatrixXd& m);
    void matrix(const Eigen::MatrixXcd& m);
    void doubles(const std::vector<double>& v);
    void strings(const std::vector<std::string>& v);
    /// The 4-byte magic and the uint16 format version that start every blob.
    void header(std::string_view magic, std::uint16_t version);

    const Bytes& bytes() const { return m_bytes; }
    Bytes take() { return std::move(m_bytes); }

private:
    Bytes m_bytes;
};

class ByteReader {
public:
    /// @param what names the blob in error messages ("hydro frequency row ω = 0.5 of run ab12…").
    ByteReader(const std::uint8_t* data, std::size_t size, std::string what);
    explicit ByteReader(const Bytes& bytes, std::string what)
        : ByteReader(bytes.data(), bytes.size(), std::move(what))
    {
    }

    std::uint8_t u8();
    std::uint16_t u16();
    std::uint32_t u32();
    std::uint64_t u64();
    double f64();
    std::string str();
    Eigen::MatrixXd matrix();
    Eigen::MatrixXcd complexMatrix();
    std::vector<double> doubles();
    std::vector<std::string> strings();
    /// A count of items of at least `minBytesEach` bytes each; throws when that many cannot fit
    /// in the rest of the blob (guards allocation on a damaged blob).
    std::uint64_t count(std::size_t minBytesEach);
    /// Checks that the blob starts with `magic` and a version <= maxVersion; returns the version.
    std::uint16_t header(std::string_view magic, std::uint16_t maxVersion);
    bool atEnd() const { return m_pos == m_size; }
    /// Throws when bytes are left over (a blob of another layout).
    void expectEnd();

private:
    const std::uint8_t* need(std::size_t n);
    const std::uint8_t* m_data;
    std::size_t m_size, m_pos = 0;
    std::string m_what;
};

/// One frequency row: omega, ok, failure and the six matrices of HydroFrequencyResult.
Bytes encodeHydroFrequency(const HydroFrequencyResult& result);
HydroFrequencyResult decodeHydroFrequency(const Bytes& bytes, const std::string& what);

/// The run-level part of a HydroDatabase (everything except `frequencies`): bodies, headings,
/// ρ, g, depth, lids, field points, A(0), A(∞), checks, symmetry, nUnknowns, timings.
Bytes encodeHydroRunData(const HydroDatabase& database);
/// Fills every member of `database` except `frequencies`.
void decodeHydroRunData(const Bytes& bytes, const std::string& what, HydroDatabase& database);

/// Motion results of one configuration (a MotionSystem of N bodies) at every cell of a study
/// grid: transfer functions per unit wave amplitude (m/m, rad/m; e^{iω_e t}, conventions.md).
struct MotionCells {
    std::vector<double> speeds;   ///< m/s
    std::vector<double> headings; ///< rad
    std::vector<double> omegas;   ///< wave frequencies, rad/s
    int nModes = 0;               ///< 6N
    /// Per cell, index (is * nh + ih) * nw + iw: the 6N motions and η at field point 0 (0 when
    /// the configuration has no field point).
    std::vector<Eigen::VectorXcd> xi;
    std::vector<std::complex<double>> elevation;
    /// MotionFlag bits per cell (ops/cell_flags.h); empty in format 1 blobs.
    std::vector<std::uint8_t> flags;
    /// Format 2: the motions and η at the tail probe frequencies above the grid, per
    /// (is * nh + ih) * nProbes + k (empty in format 1 blobs).
    std::vector<double> probeOmegas;
    std::vector<Eigen::VectorXcd> probeXi;
    std::vector<std::complex<double>> probeElevation;
    std::size_t nProbeCells() const { return speeds.size() * headings.size() * probeOmegas.size(); }
    std::size_t nCells() const { return speeds.size() * headings.size() * omegas.size(); }
};
Bytes encodeMotionCells(const MotionCells& cells);
/// Throws InputError when the blob is damaged, its sizes do not match its grid or it has no
/// modes (what encodeMotionCells never writes).
MotionCells decodeMotionCells(const Bytes& bytes, const std::string& what);

/// Stage-2 statistics (ops/lar_statistics.h): grids, sea state, coverage, RMS and Tz matrices,
/// and (format 2) the cell doubts of every configuration and parameter.
Bytes encodeLarStatistics(const LarStatistics& statistics);
LarStatistics decodeLarStatistics(const Bytes& bytes, const std::string& what);

/// One polar grid (format 2: with its cell flags and notes).
Bytes encodePolarGrid(const PolarGrid& grid);
PolarGrid decodePolarGrid(const Bytes& bytes, const std::string& what);
/// A list of polar grids (the grids of a study run), in order.
Bytes encodePolarGrids(const std::vector<PolarGrid>& grids);
std::vector<PolarGrid> decodePolarGrids(const Bytes& bytes, const std::string& what);

} // namespace davit::store
