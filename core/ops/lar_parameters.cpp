#include "ops/lar_parameters.h"

#include "base/error.h"
#include "base/units.h"

#include <string>

namespace davit {

const std::array<LarParameterInfo, kLarParameterCount>& larParameters()
{
    static const std::array<LarParameterInfo, kLarParameterCount> table{{
        {LarParameter::CraneTipVerticalAcceleration, "crane_tip_vertical_acceleration",
         "Crane tip vertical acceleration", "m/s²", "m/s²", 1.0},
        {LarParameter::CraneTipVerticalVelocityRelSurface,
         "crane_tip_vertical_velocity_rel_surface",
         "Crane tip vertical velocity relative to the surface below", "m/s", "m/s", 1.0},
        {LarParameter::BoatVerticalAcceleration, "boat_vertical_acceleration",
         "Boat vertical acceleration at the lifting point", "m/s²", "m/s²", 1.0},
        {LarParameter::RelativeVerticalVelocity, "relative_vertical_velocity",
         "Relative vertical velocity, crane tip to lifting point", "m/s", "m/s", 1.0},
        {LarParameter::RelativeLateralVelocity, "relative_lateral_velocity",
         "Relative lateral velocity, crane tip to lifting point", "m/s", "m/s", 1.0},
        {LarParameter::RelativeVerticalDisplacement, "relative_vertical_displacement",
         "Relative vertical displacement, crane tip to lifting point", "m", "m", 1.0},
        {LarParameter::RelativeLateralDisplacement, "relative_lateral_displacement",
         "Relative lateral displacement, crane tip to lifting point", "m", "m", 1.0},
        {LarParameter::BoatRoll, "boat_roll", "Boat roll", "deg", "rad", radToDeg(1.0)},
        {LarParameter::ShipRoll, "ship_roll", "Ship roll", "deg", "rad", radToDeg(1.0)},
    }};
    return table;
}

const LarParameterInfo& larParameterInfo(LarParameter p)
{
    return larParameters()[static_cast<std::size_t>(index(p))];
}

LarParameter larParameterFromName(std::string_view name)
{
    std::string valid;
    for (const LarParameterInfo& i : larParameters()) {
        if (name == i.name)
            return i.id;
        valid += valid.empty() ? "" : ", ";
        valid += i.name;
    }
    throw InputError("unknown launch-and-recovery parameter", std::string(name), valid,
                     "use one of the listed names");
}

const char* toString(Configuration c)
{
    switch (c) {
    case Configuration::Alone: return "alone";
    case Configuration::Interaction: return "interaction";
    case Configuration::FreeFloating: return "free_floating";
    }
    return "?";
}

const char* configurationTitle(Configuration c)
{
    switch (c) {
    case Configuration::Alone: return "no interaction (boat held by its lines)";
    case Configuration::Interaction: return "with interaction (boat held by its lines)";
    case Configuration::FreeFloating: return "no interaction, boat free-floating (no lines)";
    }
    return "?";
}

std::string configurationTitle(std::string_view name)
{
    for (Configuration c : kConfigurations)
        if (name == toString(c))
            return configurationTitle(c);
    if (name == "difference")
        return std::string("difference: with interaction − ") +
               configurationTitle(Configuration::Alone);
    return std::string(name);
}

Configuration configurationFromName(std::string_view name)
{
    for (Configuration c : kConfigurations)
        if (name == toString(c))
            return c;
    throw InputError("unknown configuration", std::string(name),
                     "alone, interaction or free_floating", "use one of the listed names");
}

} // namespace davit
