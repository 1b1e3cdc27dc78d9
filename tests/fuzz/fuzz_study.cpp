// Fuzz target: the study reader (studyFromJson, the in-memory half of readStudy) on arbitrary
// bytes. A study read without an error has passed Study::validate(); it must also hold only
// finite numbers and be written back by studyToJson into JSON that studyFromJson accepts again
// (study/study.h: the file format is the document's own).
#include "fuzz_common.h"

#include "study/study.h"

#include <string>

namespace {

const std::filesystem::path kFile = "/fuzz/study.davit";

void requireFiniteList(const std::vector<double>& v, const std::string& what)
{
    for (std::size_t i = 0; i < v.size(); ++i)
        davit::fuzz::requireFinite(v[i], what + "[" + std::to_string(i) + "]");
}

void checkStudy(const davit::Study& s)
{
    using davit::fuzz::requireFinite;
    requireFinite(s.placement.gap, "placement.gap_m");
    requireFinite(s.placement.longitudinalOffset, "placement.longitudinal_offset_m");
    requireFinite(s.placement.yaw, "placement.yaw_deg");
    requireFinite(s.rho, "environment.rho_kg_m3");
    requireFinite(s.g, "environment.g_m_s2");
    requireFinite(s.sea.hs, "sea.hs_m");
    requireFinite(s.sea.tp, "sea.tp_s");
    requireFinite(s.sea.gamma, "sea.gamma");
    requireFinite(s.sea.spreadingS, "sea.spreading_s");
    requireFiniteList(s.speeds, "speeds");
    requireFiniteList(s.headings, "headings");
    requireFiniteList(s.omegas, "omegas");
    for (const auto& [name, value] : s.limits)
        requireFinite(value, "limits." + name);
    requireFinite(s.hydro.omegaEMax, "hydro.omega_e_max_rad_s");
    requireFinite(s.hydro.omegaEStep, "hydro.omega_e_step_rad_s");
    requireFinite(s.hydro.gapDamping, "hydro.gap_damping");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    davit::Study study;
    davit::fuzz::setReader("studyFromJson");
    if (!davit::fuzz::expectDavitErrors([&] { study = davit::studyFromJson(text, kFile); }))
        return 0;
    checkStudy(study);
    std::string again;
    if (!davit::fuzz::expectDavitErrors(
            [&] { again = davit::studyToJson(study, kFile.parent_path()); })) {
        davit::fuzz::finding("studyToJson refused a study that studyFromJson accepted");
        return 0;
    }
    try {
        davit::studyFromJson(again, kFile);
    } catch (const std::exception& e) {
        davit::fuzz::finding(std::string("a study that was read is refused after studyToJson: ") +
                             e.what());
    }
    return 0;
}
