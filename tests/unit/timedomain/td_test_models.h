#pragma once
// The box barge of td_test_bodies.h as a free-floating vessel for the time-domain tests:
// m = ρ∇, G on the waterline above the centre of buoyancy (z_G = 0: GM = KB + BM − KG =
// 1.25 + 2.133 − 2.5 = 0.883 m), radii of gyration 0.35 B (roll), 0.25 L (pitch, yaw).

#include "td_test_bodies.h"

#include "motion/motion_system.h"
#include "motion/natural_periods.h"
#include "timedomain/simulation.h"

namespace davit::test {

struct BoxVessel {
    Matrix6d mass, stiffness;
    double displacement = 0.0; ///< kg
};

inline BoxVessel boxVessel()
{
    const SolvedBody& s = boxBody();
    const MassProperties mp =
        massFromDisplacement(s.hydrostatics, kRho, 0.0, 0.35 * 8.0, 0.25 * 20.0, 0.25 * 20.0);
    BoxVessel v;
    v.mass = rigidBodyMassMatrix(mp);
    v.stiffness = hydrostaticStiffness(s.hydrostatics, mp, kRho, kG);
    v.displacement = mp.mass;
    return v;
}

/// The box as the one body of a time-domain input (zero speed, database radiation).
inline TimeDomainInput boxInput()
{
    const BoxVessel v = boxVessel();
    TimeDomainInput in;
    TimeDomainBody b;
    b.name = "box";
    b.mass = v.mass;
    b.stiffness = v.stiffness;
    b.displacement = v.displacement;
    in.bodies = {b};
    in.radiation = radiationTable(boxBody().db);
    in.g = kG;
    return in;
}

} // namespace davit::test
