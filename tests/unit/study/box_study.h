#pragma once
// Box vessels for the pipeline tests (test_pipeline_cache, test_pipeline_lar): a vessel JSON
// whose displacement ρ L B T equals its mass, GM > 0 (BM = B²/12T), percent-critical roll
// damping; `extra` adds JSON members (e.g. alongside lines).
#include <filesystem>
#include <fstream>
#include <string>

namespace boxstudy {

inline void writeText(const std::filesystem::path& p, const std::string& text)
{
    std::ofstream(p) << text;
}

inline std::string boxVessel(const std::string& name, const std::string& hull, double mass,
                             double draft, double cogZ, double rxx, double ryy, double lpp,
                             double beam, const std::string& points, const std::string& extra = {})
{
    const auto n = [](double v) { return std::to_string(v); };
    return R"({"format": "davit-vessel", "version": 1, "name": ")" + name + R"(", "hull": ")" +
           hull + R"(", "draft": )" + n(draft) + R"(, "reference_point": [0, 0], "mass": )" +
           n(mass) + R"(, "centre_of_gravity": [0, 0, )" + n(cogZ) +
           R"(], "radii_of_gyration": [)" + n(rxx) + ", " + n(ryy) + ", " + n(ryy) +
           R"(], "particulars": {"lpp": )" + n(lpp) + R"(, "beam": )" + n(beam) + R"(, "draft": )" +
           n(draft) + R"(, "cb": 0.99, "cm": 0.99, "bilge_radius": 0.0}, "points": {)" + points +
           R"(}, "roll_damping": {"model": "percent_critical", "percent_critical": 5.0,
           "reference_roll_amplitude_deg": 5.0})" +
           extra + "}";
}

} // namespace boxstudy
