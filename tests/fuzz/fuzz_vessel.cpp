// Fuzz target: the vessel reader (parseVessel, the in-memory half of readVessel) on arbitrary
// bytes. A vessel read without an error must hold only finite numbers and be written back by
// vesselToJson into JSON that parseVessel accepts again (motion/vessel.h).
#include "fuzz_common.h"

#include "motion/vessel.h"

#include <string>

namespace {

const std::string kSource = "/fuzz/vessel.json";
const std::filesystem::path kBaseDir = "/fuzz";

void checkFoil(const davit::Foil& f, const std::string& what)
{
    using davit::fuzz::requireFinite;
    requireFinite(f.area, what + ".area");
    requireFinite(f.span, what + ".span");
    requireFinite(f.position, what + ".position");
    requireFinite(f.dihedral, what + ".dihedral");
}

void checkVessel(const davit::Vessel& v)
{
    using davit::fuzz::requireFinite;
    requireFinite(v.draft, "draft");
    requireFinite(v.referencePoint, "reference_point");
    requireFinite(v.trim, "trim_deg");
    requireFinite(v.heel, "heel_deg");
    requireFinite(v.mass, "mass");
    requireFinite(v.centreOfGravity, "centre_of_gravity");
    if (v.radiiOfGyration.has_value() == v.inertiaTensor.has_value())
        davit::fuzz::finding("a vessel needs exactly one of radii of gyration and inertia tensor");
    if (v.radiiOfGyration)
        requireFinite(*v.radiiOfGyration, "radii_of_gyration");
    if (v.inertiaTensor)
        requireFinite(*v.inertiaTensor, "inertia_tensor");
    const davit::HullParticulars& p = v.particulars;
    for (const double x : {p.lpp, p.beam, p.draft, p.cb, p.cm, p.bilgeRadius})
        requireFinite(x, "particulars");
    const davit::Appendages& a = v.appendages;
    for (const auto& k : a.bilgeKeels) {
        requireFinite(k.length, "bilge_keels.length");
        requireFinite(k.breadth, "bilge_keels.breadth");
        requireFinite(k.position, "bilge_keels.position");
    }
    if (a.skeg)
        checkFoil(*a.skeg, "skeg");
    for (const auto& f : a.rudders)
        checkFoil(f, "rudders");
    for (const auto& f : a.fins)
        checkFoil(f, "fins");
    for (const auto& pr : a.propellers) {
        requireFinite(pr.diameter, "propellers.diameter");
        requireFinite(pr.position, "propellers.position");
    }
    for (const auto& [name, point] : v.points)
        requireFinite(point, "points." + name);
    requireFinite(v.externalStiffness, "external_stiffness");
    requireFinite(v.externalDamping, "external_damping");
    requireFinite(v.alongsideStiffness, "alongside_stiffness");
    requireFinite(v.alongsideDamping, "alongside_damping");
    requireFinite(v.rollDamping.percentCritical, "roll_damping.percent_critical");
    requireFinite(v.rollDamping.referenceRollAmplitude, "roll_damping.reference_amplitude");
    if (v.targetRollPeriod)
        requireFinite(*v.targetRollPeriod, "target_roll_period");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    davit::Vessel vessel;
    davit::fuzz::setReader("parseVessel");
    if (!davit::fuzz::expectDavitErrors(
            [&] { vessel = davit::parseVessel(text, kSource, kBaseDir); }))
        return 0;
    checkVessel(vessel);
    std::string again;
    if (!davit::fuzz::expectDavitErrors([&] { again = davit::vesselToJson(vessel); })) {
        davit::fuzz::finding("vesselToJson refused a vessel that parseVessel accepted");
        return 0;
    }
    try {
        davit::parseVessel(again, kSource, kBaseDir);
    } catch (const std::exception& e) {
        davit::fuzz::finding(std::string("a vessel that was read is refused after vesselToJson: ") +
                             e.what());
    }
    return 0;
}
