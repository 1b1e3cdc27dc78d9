#pragma once
// The launch-and-recovery parameters of conventions.md ("The launch-and-recovery parameters")
// plus the roll of each vessel, with their names (fixed by issue 8, used in file names), labels
// and units. Inside core every value is SI with roll in rad; `unit` and `edgeScale` give the
// unit shown at the edge (files, UI, PolarGrid): value_edge = value_SI * edgeScale (57.3 for
// roll in degrees, 1 otherwise).

#include <array>
#include <string>
#include <string_view>

namespace davit {

enum class LarParameter {
    CraneTipVerticalAcceleration,       ///< 1. −ωe² s_z(P), m/s²
    CraneTipVerticalVelocityRelSurface, ///< 2. iωe (s_z(P) − η(P)), m/s
    BoatVerticalAcceleration,           ///< 3. −ωe² s_z(Q), m/s²
    RelativeVerticalVelocity,           ///< 4. iωe (s_z(P) − s_z(Q)), m/s
    RelativeLateralVelocity,            ///< 5. iωe (s_y(P) − s_y(Q)), m/s
    RelativeVerticalDisplacement,       ///< 6. s_z(P) − s_z(Q), m
    RelativeLateralDisplacement,        ///< 7. s_y(P) − s_y(Q), m
    BoatRoll,                           ///< roll of the boat about its own x axis, rad
    ShipRoll,                           ///< roll of the ship, rad
};
inline constexpr int kLarParameterCount = 9;

/// How the two vessels are modelled (names fixed: they are used in file names):
///   Alone        "alone": no hydrodynamic interaction, each vessel from its single-body panel
///                solution, the boat still held relative to the ship by its alongside lines
///                (motion/alongside.h) — "no interaction (boat held by its lines)";
///   Interaction  "interaction": the coupled two-body solution, the same lines;
///   FreeFloating "free_floating": no interaction and no lines: the boat floats free (only its own
///                external restraints, e.g. helm), the ship alone.
enum class Configuration { Alone, Interaction, FreeFloating };
inline constexpr int kConfigurationCount = 3;
inline constexpr std::array<Configuration, kConfigurationCount> kConfigurations = {
    Configuration::Alone, Configuration::Interaction, Configuration::FreeFloating};

struct LarParameterInfo {
    LarParameter id;
    const char* name;  ///< e.g. "crane_tip_vertical_acceleration"
    const char* label; ///< e.g. "Crane tip vertical acceleration"
    const char* unit;  ///< edge unit: "m/s²", "m/s", "m" or "deg"
    const char* siUnit;
    double edgeScale; ///< edge value = SI value * edgeScale
};

/// All nine, in the order of LarParameter.
const std::array<LarParameterInfo, kLarParameterCount>& larParameters();
const LarParameterInfo& larParameterInfo(LarParameter p);
/// Throws InputError naming the unknown name and listing the valid ones.
LarParameter larParameterFromName(std::string_view name);
/// "alone" / "interaction" / "free_floating" (file names, CSV headers, summary.json).
const char* toString(Configuration c);
/// What the configuration is, for titles: "no interaction (boat held by its lines)", "with
/// interaction (boat held by its lines)", "no interaction, boat free-floating (no lines)".
const char* configurationTitle(Configuration c);
/// The title of a configuration name of toString(), or of "difference" ("difference: with
/// interaction − no interaction (boat held by its lines)"); other names are returned as given.
std::string configurationTitle(std::string_view name);
/// The configuration of a name of toString(); throws InputError listing the valid names.
Configuration configurationFromName(std::string_view name);

inline int index(LarParameter p)
{
    return static_cast<int>(p);
}
inline int index(Configuration c)
{
    return static_cast<int>(c);
}

} // namespace davit
