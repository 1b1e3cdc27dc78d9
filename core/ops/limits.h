#pragma once
// Operator limits per launch-and-recovery parameter and the combined operability map.
// Every limit is editable; the defaults below are where the numbers come from.
//
// Defaults (all as RMS values):
//   crane_tip_vertical_acceleration  0.2 g = 1.961 m/s²  NORDFORSK (1987) "Assessment of Ship
//   boat_vertical_acceleration       0.2 g = 1.961 m/s²  Performance in a Seaway", general
//   ship_roll                        4.0°                operability criteria for naval
//   boat_roll                        4.0°                vessels (vertical acceleration 0.2 g
//                                                        RMS, roll 4.0° RMS), the criteria set
//                                                        STANAG 4154 builds on. Applied to the
//                                                        crane tip and the boat as the places
//                                                        where people work during hook-on.
//   crane_tip_vertical_velocity_rel_surface  0.5 m/s   ENGINEERING DEFAULTS (no published
//   relative_vertical_velocity               0.5 m/s   launch-and-recovery criterion exists
//   relative_lateral_velocity                0.5 m/s   for these): 0.5 m/s RMS is the minimum
//   relative_vertical_displacement           0.5 m     lowering speed of a fall, S = 0.4 +
//   relative_lateral_displacement            0.5 m     0.02 H m/s (IMO LSA Code §6.1.2.8) for
//                                                      a davit head H ≈ 5 m above the water, so
//                                                      faster relative motion outruns the fall;
//                                                      0.5 m RMS (1 m significant) of relative
//                                                      motion as the slack a fall or painter
//                                                      takes up. Edit them for the davit used.
// A cell is operable when every ENABLED limit holds: value <= limit (compared as RMS; a
// significant limit is halved). A NaN value (failed frequency) makes the cell not operable.

#include "ops/lar_parameters.h"
#include "ops/polar_grid.h"
#include "seaway/statistics.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace davit {

struct LarStatistics;

struct ParameterLimit {
    LarParameter parameter = LarParameter::CraneTipVerticalAcceleration;
    bool enabled = true;
    double value = 0.0; ///< SI (roll in rad), in `statistic`
    Statistic statistic = Statistic::Rms;
    std::string source; ///< where the default comes from, or "user"

    /// The limit as an RMS value, SI.
    double rms() const { return statistic == Statistic::Rms ? value : 0.5 * value; }
};

class OperatorLimits {
public:
    /// The defaults listed above, all enabled.
    static OperatorLimits defaults();
    /// No limit enabled.
    static OperatorLimits none();

    const ParameterLimit& operator[](LarParameter p) const { return m_limits[index(p)]; }
    /// Sets and enables a limit; value in SI (roll in rad). Throws InputError for value <= 0.
    void set(LarParameter p, double valueSi, Statistic statistic, std::string source = "user");
    /// Same, with the value in the parameter's edge unit (deg for roll), e.g. from a study file.
    void setEdge(std::string_view parameterName, double valueEdge, Statistic statistic,
                 std::string source = "user");
    void disable(LarParameter p) { m_limits[index(p)].enabled = false; }
    /// The limit in the edge unit and in `statistic`; 0 when disabled (PolarGrid::limit).
    double edgeLimit(LarParameter p, Statistic statistic) const;

private:
    std::array<ParameterLimit, kLarParameterCount> m_limits;
};

/// Combined operability of one configuration over speeds x headings.
struct OperabilityMap {
    Configuration configuration = Configuration::Interaction;
    std::vector<double> speeds, headings;
    /// nSpeeds x nHeadings: 1 operable, 0 not.
    Eigen::MatrixXi operable;
    /// max over enabled limits of value / limit (RMS / RMS); <= 1 where operable; NaN where a
    /// value is NaN; 0 when no limit is enabled.
    Eigen::MatrixXd utilisation;
    /// index(LarParameter) with the largest ratio per cell, −1 when no limit is enabled.
    Eigen::MatrixXi governing;
    /// Operable cells / all cells (each speed x heading cell counts once).
    double operableFraction = 0.0;
    /// Per cell (iSpeed·nHeadings + iHeading): the cell flags of the governing parameter
    /// (ops/cell_flags.h) and their reasons prefixed by its name; empty when the statistics
    /// carry no flags.
    std::vector<std::uint16_t> flags;
    std::vector<std::string> notes;

    /// The utilisation as a PolarGrid (parameter "operability_utilisation", unit "value/limit",
    /// limit 1: the contour at 1 is the operability boundary), labelled with `statistic`, the
    /// statistic of the values the limits were compared in (the ratio is the same in both).
    PolarGrid utilisationGrid(const std::string& seaState, Statistic statistic) const;
};

OperabilityMap computeOperability(const LarStatistics& statistics, const OperatorLimits& limits,
                                  Configuration configuration);

} // namespace davit
