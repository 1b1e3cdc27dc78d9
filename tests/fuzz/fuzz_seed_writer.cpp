// Writes the generated part of the fuzz seed corpus (tests/fuzz/CMakeLists.txt runs it at build
// time, so the seeds always have the current blob layouts):
//   OUT/cache/  one valid blob of each cache kind of core/store/serialize.h (DHF1 in versions
//               1 and 2, DHR1, DMC1, DLS1, DPG1, DPS1), small but with every matrix non-empty;
//   OUT/mesh/   a small box written by the mesh writers: .gdf, NEMOH .dat, ASCII and binary STL.
// The numbers are arbitrary smooth functions of the indices (a seed is only a starting point
// for the mutations; nothing checks their values).
//
//   fuzz_seed_writer OUT
#include "base/error.h"
#include "mesh/generators.h"
#include "mesh/mesh_io.h"
#include "store/serialize.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace davit;

void writeBlob(const fs::path& path, const store::Bytes& bytes)
{
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
    if (!f)
        throw FileError(path.string(), 0, "cannot write a fuzz seed");
}

Eigen::MatrixXd realMatrix(int rows, int cols, double phase)
{
    Eigen::MatrixXd m(rows, cols);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
            m(i, j) = std::sin(phase + 0.3 * i + 0.7 * j);
    return m;
}

Eigen::MatrixXcd complexMatrix(int rows, int cols, double phase)
{
    return realMatrix(rows, cols, phase).cast<std::complex<double>>() +
           std::complex<double>(0.0, 1.0) * realMatrix(rows, cols, phase + 1.0);
}

void writeCacheSeeds(const fs::path& dir)
{
    const int nModes = 12, nHeadings = 3, nPoints = 2;
    HydroFrequencyResult f;
    f.omega = 0.75;
    f.addedMass = realMatrix(nModes, nModes, 0.1);
    f.damping = realMatrix(nModes, nModes, 0.2);
    f.froudeKrylov = complexMatrix(nModes, nHeadings, 0.3);
    f.diffraction = complexMatrix(nModes, nHeadings, 0.4);
    f.radiatedElevation = complexMatrix(nPoints, nModes, 0.5);
    f.diffractedElevation = complexMatrix(nPoints, nHeadings, 0.6);
    f.reciprocalCondition = 1e-3;
    store::Bytes row = store::encodeHydroFrequency(f);
    writeBlob(dir / "hydro_frequency_v2.bin", row);
    // Version 1 rows have no reciprocalCondition at the end (serialize.cpp).
    row[4] = 1;
    row[5] = 0;
    row.resize(row.size() - 8);
    writeBlob(dir / "hydro_frequency_v1.bin", row);
    f.ok = false;
    f.failure = "singular matrix at omega = 1.5 rad/s";
    f.omega = 1.5;
    writeBlob(dir / "hydro_frequency_failed.bin", store::encodeHydroFrequency(f));

    HydroDatabase db;
    for (int b = 0; b < 2; ++b) {
        HydroBodyInfo info;
        info.name = b == 0 ? "frigate" : "rhib";
        info.referencePoint = Eigen::Vector3d(0.0, 9.0 * b, 0.0);
        info.nWetPanels = 400 + b;
        info.nLidPanels = 40 + b;
        db.bodies.push_back(info);
    }
    db.headings = {0.0, 1.5707963267948966, 3.141592653589793};
    db.fieldPoints = {Eigen::Vector3d(1.0, 4.5, 0.0), Eigen::Vector3d(-1.0, 4.5, 0.0)};
    db.addedMassZero = realMatrix(nModes, nModes, 0.7);
    db.addedMassInfinity = realMatrix(nModes, nModes, 0.8);
    db.checks.warnings = {"Haskind relative error 0.08 above 0.05"};
    db.symmetry = "none";
    db.nUnknowns = 880;
    writeBlob(dir / "hydro_run.bin", store::encodeHydroRunData(db));

    store::MotionCells cells;
    cells.speeds = {0.0, 2.0};
    cells.headings = {0.0, 3.141592653589793};
    cells.omegas = {0.5, 1.0, 1.5};
    cells.nModes = nModes;
    for (std::size_t c = 0; c < cells.nCells(); ++c) {
        cells.xi.push_back(complexMatrix(nModes, 1, 0.1 * static_cast<double>(c)));
        cells.elevation.emplace_back(0.1 * static_cast<double>(c), -0.2);
    }
    writeBlob(dir / "motion_cells.bin", store::encodeMotionCells(cells));

    LarStatistics stats;
    stats.speeds = {0.0, 2.0};
    stats.headings = {0.0, 1.5707963267948966, 3.141592653589793};
    stats.seaState = "upper SS3, Hs 1.25 m, Tp 7.5 s, JONSWAP gamma 3.3";
    stats.waveEnergyCoverage = 0.98;
    for (int c = 0; c < kConfigurationCount; ++c)
        for (int p = 0; p < kLarParameterCount; ++p) {
            stats.rms[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)] =
                realMatrix(2, 3, c + 0.1 * p).cwiseAbs();
            stats.tz[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)] =
                5.0 + realMatrix(2, 3, c - 0.1 * p).array();
        }
    writeBlob(dir / "lar_statistics.bin", store::encodeLarStatistics(stats));

    PolarGrid grid;
    grid.parameter = "crane_tip_vertical_acceleration";
    grid.label = "Crane tip vertical acceleration";
    grid.unit = "m/s²";
    grid.statistic = "significant";
    grid.configuration = "interaction";
    grid.seaState = stats.seaState;
    grid.speeds = stats.speeds;
    grid.headings = stats.headings;
    grid.values = realMatrix(2, 3, 0.9).cwiseAbs();
    grid.limit = 1.96;
    writeBlob(dir / "polar_grid.bin", store::encodePolarGrid(grid));
    PolarGrid alone = grid;
    alone.configuration = "alone";
    alone.limit = 0.0;
    writeBlob(dir / "polar_grids.bin", store::encodePolarGrids({grid, alone}));
}

void writeMeshSeeds(const fs::path& dir)
{
    // 5 x 2 x 1 m box, 0.5 m freeboard, about 24 wet panels: small enough for fast mutations.
    const PanelMesh box = makeBox(5.0, 2.0, 1.0, 0.5, 24);
    writeGdf(box, dir / "box.gdf");
    writeNemoh(box, dir / "box.dat");
    writeStl(box, dir / "box_ascii.stl", false);
    writeStl(box, dir / "box_binary.stl", true);
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT\n", argv[0]);
        return 2;
    }
    try {
        const fs::path out = argv[1];
        fs::create_directories(out / "cache");
        fs::create_directories(out / "mesh");
        writeCacheSeeds(out / "cache");
        writeMeshSeeds(out / "mesh");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz_seed_writer: %s\n", e.what());
        return 1;
    }
    return 0;
}
