#include "study/results_io.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/units.h"
#include "ops/cell_flags.h"
#include "ops/lar_parameters.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace davit {

namespace fs = std::filesystem;

namespace {
/// A result file: its folder is made when missing (DIR/polar of a run).
void writeResultFile(const fs::path& path, const std::string& text)
{
    std::error_code ec;
    if (path.has_parent_path())
        fs::create_directories(path.parent_path(), ec);
    writeFileAtomically(path, text);
}

const char* kHeadingNote =
    "# heading_deg is the relative sea direction mu: direction the waves travel, from the "
    "ship's x axis counter-clockwise; 0 following, 90 from starboard, 180 head seas\n";
const char* kFlagsNote = "# flags: names of the cell's flags joined by ';' (docs/user-guide.md, "
                         "Cell flags; reasons in summary.json), empty: none\n";

void requireShape(const PolarGrid& g)
{
    DAVIT_REQUIRE(g.values.rows() == static_cast<long>(g.speeds.size()) &&
                      g.values.cols() == static_cast<long>(g.headings.size()),
                  "polar grid shape does not match its speeds and headings",
                  std::to_string(g.values.rows()) + "x" + std::to_string(g.values.cols()),
                  std::to_string(g.speeds.size()) + "x" + std::to_string(g.headings.size()),
                  "report this as a bug");
}
} // namespace

std::string polarFileStem(const PolarGrid& grid)
{
    return grid.parameter + "_" + grid.configuration;
}

void writePolarCsv(const PolarGrid& g, const fs::path& path)
{
    requireShape(g);
    std::ostringstream s;
    s << "# Davit polar grid\n"
      << "# parameter: " << g.parameter << "\n"
      << "# label: " << g.label << "\n"
      << "# unit: " << g.unit << "\n"
      << "# statistic: " << g.statistic << "\n"
      << "# configuration: " << g.configuration << "\n"
      << "# configuration_title: " << configurationTitle(g.configuration) << "\n"
      << "# sea_state: " << g.seaState << "\n";
    if (g.limit > 0)
        s << "# limit: " << g.limit << "\n";
    s << kHeadingNote << kFlagsNote << "speed_kn,heading_deg,value,flags\n";
    char buf[128];
    for (std::size_t i = 0; i < g.speeds.size(); ++i)
        for (std::size_t j = 0; j < g.headings.size(); ++j) {
            std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.9g,",
                          std::round(msToKnots(g.speeds[i]) * 1e6) / 1e6,
                          std::round(radToDeg(g.headings[j]) * 1e6) / 1e6,
                          g.values(static_cast<long>(i), static_cast<long>(j)));
            s << buf << cellFlagNames(g.flagsAt(static_cast<long>(i), static_cast<long>(j)))
              << "\n";
        }
    writeResultFile(path, s.str());
}

PolarGrid readPolarCsv(const fs::path& path)
{
    std::ifstream in(path);
    if (!in)
        throw FileError(path.string(), 0, "cannot open the polar grid file", "check the path");
    PolarGrid g;
    std::map<double, std::map<double, std::pair<double, std::uint16_t>>> cells;
    std::string line;
    long lineNo = 0;
    bool header = false, withFlags = false, anyFlag = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty())
            continue;
        if (line[0] == '#') {
            const auto colon = line.find(": ");
            if (colon == std::string::npos)
                continue;
            const std::string key = line.substr(2, colon - 2), value = line.substr(colon + 2);
            if (key == "parameter")
                g.parameter = value;
            else if (key == "label")
                g.label = value;
            else if (key == "unit")
                g.unit = value;
            else if (key == "statistic")
                g.statistic = value;
            else if (key == "configuration")
                g.configuration = value;
            else if (key == "sea_state")
                g.seaState = value;
            else if (key == "limit")
                g.limit = std::atof(value.c_str());
            continue;
        }
        if (!header) {
            if (line != "speed_kn,heading_deg,value" && line != "speed_kn,heading_deg,value,flags")
                throw FileError(path.string(), lineNo,
                                "expected the header speed_kn,heading_deg,value,flags");
            withFlags = line.size() > std::string("speed_kn,heading_deg,value").size();
            header = true;
            continue;
        }
        double kn = 0, deg = 0, v = 0;
        int used = 0;
        if (std::sscanf(line.c_str(), "%lf,%lf,%lf%n", &kn, &deg, &v, &used) != 3)
            throw FileError(path.string(), lineNo,
                            "expected three numbers speed_kn,heading_deg,value");
        const std::string rest = line.substr(static_cast<std::size_t>(used));
        std::uint16_t bits = 0;
        if (withFlags) {
            if (rest.empty() || rest[0] != ',')
                throw FileError(path.string(), lineNo, "expected a flags column after the value");
            try {
                bits = cellFlagsFromNames(rest.substr(1));
            } catch (const InputError& e) {
                throw FileError(path.string(), lineNo, e.what());
            }
        } else if (!rest.empty()) {
            throw FileError(path.string(), lineNo,
                            "expected three numbers speed_kn,heading_deg,value");
        }
        cells[kn][deg] = {v, bits};
        anyFlag = anyFlag || bits != 0;
    }
    if (cells.empty())
        throw FileError(path.string(), lineNo, "no data rows");
    for (const auto& [kn, row] : cells)
        g.speeds.push_back(knotsToMs(kn));
    for (const auto& [deg, v] : cells.begin()->second)
        g.headings.push_back(degToRad(deg));
    g.values.resize(static_cast<long>(g.speeds.size()), static_cast<long>(g.headings.size()));
    if (anyFlag)
        g.flags.assign(static_cast<std::size_t>(g.values.size()), 0);
    long i = 0;
    for (const auto& [kn, row] : cells) {
        if (row.size() != g.headings.size())
            throw FileError(path.string(), 0,
                            "incomplete grid: speed " + std::to_string(kn) + " kn has " +
                                std::to_string(row.size()) + " headings");
        long j = 0;
        for (const auto& [deg, cell] : row) {
            g.values(i, j) = cell.first;
            if (anyFlag)
                g.flags[static_cast<std::size_t>(i * g.values.cols() + j)] = cell.second;
            ++j;
        }
        ++i;
    }
    return g;
}

void writeOperabilityCsv(const OperabilityMap& m, const PolarGrid& u, const OperatorLimits& limits,
                         const fs::path& path)
{
    requireShape(u);
    DAVIT_REQUIRE(m.operable.rows() == u.values.rows() && m.operable.cols() == u.values.cols(),
                  "operability map and utilisation grid differ in shape",
                  std::to_string(m.operable.rows()) + "x" + std::to_string(m.operable.cols()),
                  std::to_string(u.values.rows()) + "x" + std::to_string(u.values.cols()),
                  "report this as a bug");
    std::ostringstream s;
    s << "# Davit operability (every enabled limit holds)\n"
      << "# configuration: " << u.configuration << "\n"
      << "# configuration_title: " << configurationTitle(u.configuration) << "\n"
      << "# statistic: " << u.statistic << "\n"
      << "# sea_state: " << u.seaState << "\n";
    char buf[160];
    for (const LarParameterInfo& info : larParameters()) {
        const Statistic st = u.statistic == "RMS" ? Statistic::Rms : Statistic::Significant;
        const double l = limits.edgeLimit(info.id, st);
        if (l > 0) {
            std::snprintf(buf, sizeof buf, "# limit: %s %.6g %s (%s)\n", info.name, l, info.unit,
                          u.statistic.c_str());
            s << buf;
        }
    }
    std::snprintf(buf, sizeof buf, "# operable_fraction: %.6g\n", m.operableFraction);
    s << buf
      << "# utilisation: largest value/limit over the enabled limits (<= 1: operable); "
         "governing: the parameter with that ratio\n"
      << kHeadingNote << kFlagsNote
      << "speed_kn,heading_deg,utilisation,operable,governing,flags\n";
    for (long i = 0; i < u.values.rows(); ++i)
        for (long j = 0; j < u.values.cols(); ++j) {
            const int p = m.governing(i, j);
            std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.9g,%d,%s,",
                          std::round(msToKnots(u.speeds[static_cast<std::size_t>(i)]) * 1e6) / 1e6,
                          std::round(radToDeg(u.headings[static_cast<std::size_t>(j)]) * 1e6) / 1e6,
                          u.values(i, j), m.operable(i, j),
                          p >= 0 ? larParameters()[static_cast<std::size_t>(p)].name : "");
            s << buf << cellFlagNames(u.flagsAt(i, j)) << "\n";
        }
    writeResultFile(path, s.str());
}

} // namespace davit
