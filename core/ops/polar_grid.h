#pragma once
// A statistic of one launch-and-recovery parameter over ship speed x relative sea direction,
// the contract between core/ops (producer) and the polar painter / exporters (consumers).
// Speeds in m/s and headings (relative sea direction μ, conventions.md) in rad inside core;
// the painter labels knots and degrees.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace davit {

struct PolarGrid {
    std::string parameter;        ///< e.g. "crane_tip_vertical_acceleration"
    std::string label;            ///< human text, e.g. "Crane tip vertical acceleration"
    std::string unit;             ///< e.g. "m/s²"
    std::string statistic;        ///< "RMS" or "significant"
    std::string configuration;    ///< "alone", "interaction", "free_floating" or "difference"
    std::string seaState;         ///< e.g. "upper SS3, Hs 1.25 m, Tp 7.5 s, JONSWAP γ 3.3"
    std::vector<double> speeds;   ///< m/s, ascending
    std::vector<double> headings; ///< rad, ascending in [0, 2π)
    Eigen::MatrixXd values;       ///< nSpeeds x nHeadings
    double limit = 0.0;           ///< operator limit in `unit`; <= 0: none
    /// Per cell (index iSpeed·nHeadings + iHeading): CellFlag bits (ops/cell_flags.h) and the
    /// reasons ("; "-joined); both empty when no flags were computed.
    std::vector<std::uint16_t> flags;
    std::vector<std::string> notes;

    std::uint16_t flagsAt(Eigen::Index iSpeed, Eigen::Index iHeading) const
    {
        const auto k = static_cast<std::size_t>(iSpeed * values.cols() + iHeading);
        return k < flags.size() ? flags[k] : 0;
    }
    const std::string& noteAt(Eigen::Index iSpeed, Eigen::Index iHeading) const
    {
        static const std::string none;
        const auto k = static_cast<std::size_t>(iSpeed * values.cols() + iHeading);
        return k < notes.size() ? notes[k] : none;
    }
};

} // namespace davit
