#include "study/study_motions.h"

#include "base/error.h"
#include "base/units.h"
#include "motion/alongside.h"
#include "motion/static_stability.h"
#include "motion/vessel_model.h"
#include "ops/cell_flags.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <limits>

namespace davit {

ConfigurationSystems makeConfigurationSystems(const StudySetup& s, const HydroDatabase& pairDb,
                                              const HydroDatabase& shipAlone,
                                              const HydroDatabase& boatAlone,
                                              std::vector<std::string>& warnings)
{
    VesselModelOptions vo;
    vo.rho = s.study.rho;
    vo.g = s.study.g;
    ConfigurationSystems sys;
    auto body = [&](const StudyVessel& v, const HydroDatabase& db, int index) {
        VesselDynamics d = makeVesselDynamics(v.vessel, v.prepared.buoyancy, db, index, vo);
        for (auto& w : d.warnings)
            warnings.push_back(v.vessel.name + ": " + w);
        return d.body;
    };
    sys.pair.hydro = &pairDb;
    sys.pair.bodies = {body(s.ship, pairDb, 0), body(s.boat, pairDb, 1)};
    // The boat's lines/fenders/helm hold it alongside: the same coupling in both configurations.
    const Vessel& boat = s.boat.vessel;
    if (!boat.alongsideStiffness.isZero() || !boat.alongsideDamping.isZero()) {
        sys.pair.couplingStiffness = alongsideCoupling(
            boat.alongsideStiffness, Eigen::Vector3d::Zero(), s.boatPosition, s.boatYaw);
        sys.pair.couplingDamping = alongsideCoupling(boat.alongsideDamping, Eigen::Vector3d::Zero(),
                                                     s.boatPosition, s.boatYaw);
    }
    sys.aloneDatabase =
        std::make_shared<HydroDatabase>(combineWithoutInteraction(shipAlone, boatAlone));
    sys.alone.hydro = sys.aloneDatabase.get();
    sys.alone.bodies = {body(s.ship, shipAlone, 0), body(s.boat, boatAlone, 0)};
    // Free-floating: no coupling at all (the boat keeps its own external restraints).
    sys.free = sys.alone;
    // Alone, the ship is the ship without the boat: the lines' reaction on it (a 7 t boat on a
    // 3700 t ship) is left out (rows 1-6 zero), so that its motions are exactly those of the
    // ship alone; the boat is held relative to that ship motion.
    sys.alone.couplingStiffness = sys.pair.couplingStiffness;
    sys.alone.couplingDamping = sys.pair.couplingDamping;
    if (sys.alone.couplingStiffness.size())
        sys.alone.couplingStiffness.topRows(6).setZero();
    if (sys.alone.couplingDamping.size())
        sys.alone.couplingDamping.topRows(6).setZero();
    return sys;
}

const MotionSystem& systemOf(const ConfigurationSystems& systems, Configuration configuration)
{
    switch (configuration) {
    case Configuration::Interaction: return systems.pair;
    case Configuration::Alone: return systems.alone;
    case Configuration::FreeFloating: break;
    }
    return systems.free;
}

Configuration surfaceConfiguration(Configuration configuration)
{
    return configuration == Configuration::Interaction ? Configuration::Alone : configuration;
}

void linearizeForSea(MotionSystem& sys, double speed, int heading, const Study& study,
                     const SeaCondition& sea)
{
    const auto spectrum = [&](double w) { return sea.spectrum.density(w); };
    for (int sweep = 0; sweep < (sys.bodies.size() > 1 ? 2 : 1); ++sweep)
        for (int b = 0; b < static_cast<int>(sys.bodies.size()); ++b)
            if (sys.bodies[static_cast<std::size_t>(b)].viscousDamping)
                linearizeRollDamping(sys, b, speed, heading, study.omegas, spectrum);
}

std::array<std::vector<SpeedInstability>, kConfigurationCount>
staticInstabilities(const ConfigurationSystems& systems, const std::vector<double>& speeds,
                    std::vector<std::string>& warnings)
{
    static const char* const modes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    std::array<std::vector<SpeedInstability>, kConfigurationCount> out;
    for (Configuration c : kConfigurations) {
        const MotionSystem& sys = systemOf(systems, c);
        auto& row = out[static_cast<std::size_t>(c)];
        row.assign(speeds.size(), SpeedInstability{});
        struct Found {
            int body = -1, mode = -1;
            double first = 0.0, last = 0.0, worst = 0.0;
        };
        std::vector<Found> found; // one per (body, mode)
        for (std::size_t is = 0; is < speeds.size(); ++is) {
            const StaticMatrices m = staticMatrices(sys, speeds[is]);
            // Interaction: one coupled system (its flags), and each vessel's block for the
            // warnings (the whole reports only its most negative mode). Otherwise each 6 x 6
            // block alone (alone: the ship block is the ship alone, the boat block the boat
            // held relative to a fixed ship).
            std::vector<std::pair<int, StaticDivergence>> checks; // (first mode index, result)
            if (c == Configuration::Interaction)
                checks.emplace_back(0, staticDivergence(m.mass, m.stiffness));
            for (int b = 0; b < static_cast<int>(sys.bodies.size()); ++b)
                checks.emplace_back(6 * b, staticDivergence(m.mass.block<6, 6>(6 * b, 6 * b),
                                                            m.stiffness.block<6, 6>(6 * b, 6 * b)));
            const bool coupled = c == Configuration::Interaction;
            for (std::size_t k = 0; k < checks.size(); ++k) {
                const auto& [offset, st] = checks[k];
                // Coupled: the whole decides; a block only names the mode when it is unstable.
                if (st.stable || (coupled && k > 0 && checks[0].second.stable))
                    continue;
                const int body = offset / 6 + st.body;
                SpeedInstability& u = row[is];
                if (!coupled || k == 0) {
                    u.reaches |= coupled     ? 3u
                                 : body == 0 ? (c == Configuration::Alone ? 3u : 1u)
                                             : 2u;
                    u.eigenvalue = std::min(u.eigenvalue, st.eigenvalue);
                }
                auto it = std::find_if(found.begin(), found.end(), [&](const Found& f) {
                    return f.body == body && f.mode == st.mode;
                });
                if (it == found.end()) {
                    found.push_back({body, st.mode, speeds[is], speeds[is], st.eigenvalue});
                } else {
                    it->last = speeds[is];
                    it->worst = std::min(it->worst, st.eigenvalue);
                }
            }
        }
        for (const Found& f : found) {
            char buf[480];
            std::snprintf(buf, sizeof buf,
                          "%s: '%s' is statically unstable in %s at %.4g-%.4g kn (stiffness "
                          "eigenvalue down to %.3g 1/s²: the speed terms' Munk moment and lift "
                          "exceed its restoring: hydrostatics, external_stiffness, lines); those "
                          "cells "
                          "are flagged statically_unstable (the frequency domain gives the "
                          "steady state of a vessel that would diverge; the time domain refuses "
                          "them)",
                          toString(c), sys.bodies[static_cast<std::size_t>(f.body)].name.c_str(),
                          modes[f.mode], msToKnots(f.first), msToKnots(f.last), f.worst);
            warnings.emplace_back(buf);
        }
    }
    return out;
}

std::uint8_t motionFlags(const MotionSolution& m, double speed)
{
    std::uint8_t f = 0;
    if (m.restraintGoverned & 1u)
        f |= MotionFlag::RestraintGoverned;
    if (m.restraintGoverned & 2u)
        f |= MotionFlag::RestraintGovernedBoat;
    if (m.extrapolated)
        f |= MotionFlag::Extrapolated;
    if (m.belowGrid)
        f |= MotionFlag::BelowGrid;
    // At zero speed the diffraction at ω is exact (ω_e = ω); at speed it is an approximation.
    if (speed > 0.0 && !m.encounterScattering)
        f |= MotionFlag::WaveFrequencyDiffraction;
    return f;
}

CellMotions solveCells(const MotionSystem& base, const Study& study, const SeaCondition& sea,
                       Feedback& feedback, double progressFrom, double progressTo,
                       bool singularIsNaN)
{
    const int ns = static_cast<int>(study.speeds.size());
    const int nh = static_cast<int>(study.headings.size());
    const int nw = static_cast<int>(study.omegas.size());
    CellMotions out;
    out.xi.resize(static_cast<std::size_t>(ns * nh * nw));
    out.elevation.assign(out.xi.size(), std::complex<double>(0.0, 0.0));
    out.flags.assign(out.xi.size(), 0);
    out.probeOmegas = tailProbeFrequencies(study.omegas.back());
    const int np = static_cast<int>(out.probeOmegas.size());
    out.probeXi.resize(static_cast<std::size_t>(ns * nh * np));
    out.probeElevation.assign(out.probeXi.size(), std::complex<double>(0.0, 0.0));
    const bool hasField = !base.hydro->fieldPoints.empty();
    int done = 0;
    std::atomic<bool> stop{false}; // cancelled, or a cell failed: the other threads skip
    // No exception may leave the parallel region (std::terminate): the first one is kept, with
    // the cell it came from, and rethrown after the loop.
    std::exception_ptr failure;
    std::string failedCell;
    // Called inside a catch handler: std::current_exception() is the one being handled.
    const auto keepFailure = [&](double speed, int ih, double omega) {
#pragma omp critical(davit_pipeline_failure)
        if (!failure) {
            failure = std::current_exception();
            char buf[128];
            // ω = 0: the failure came from the roll-damping linearisation (every ω).
            std::snprintf(buf, sizeof buf,
                          omega > 0.0 ? "%.4g kn, μ = %.4g°, ω = %.4g rad/s" : "%.4g kn, μ = %.4g°",
                          msToKnots(speed), radToDeg(study.headings[static_cast<std::size_t>(ih)]),
                          omega);
            failedCell = buf;
        }
        stop = true;
    };
#pragma omp parallel for collapse(2) schedule(dynamic)
    for (int is = 0; is < ns; ++is)
        for (int ih = 0; ih < nh; ++ih) {
            if (stop.load(std::memory_order_relaxed))
                continue;
            const double speed = study.speeds[static_cast<std::size_t>(is)];
            double omega = 0.0;
            try {
                MotionSystem sys = base;
                linearizeForSea(sys, speed, ih, study, sea);
                for (int iw = 0; iw < nw; ++iw) {
                    const std::size_t c = (static_cast<std::size_t>(is) * nh + ih) * nw + iw;
                    omega = study.omegas[static_cast<std::size_t>(iw)];
                    const MotionSolution m = solveMotions(sys, speed, ih, omega);
                    out.xi[c] = m.xi;
                    out.flags[c] = motionFlags(m, speed);
                    if (hasField)
                        out.elevation[c] = freeSurfaceElevation(sys, m, 0).total();
                }
                // The probes lie above the wave frequencies of any scattering plan; they only
                // estimate the truncated tail (ops/cell_flags.h), so the zero-speed diffraction
                // at ω under the speed operator serves there (motion_system.h).
                sys.allowWaveFrequencyDiffraction = true;
                for (int k = 0; k < np; ++k) {
                    const std::size_t c = (static_cast<std::size_t>(is) * nh + ih) * np + k;
                    omega = out.probeOmegas[static_cast<std::size_t>(k)];
                    const MotionSolution m = solveMotions(sys, speed, ih, omega);
                    out.probeXi[c] = m.xi;
                    if (hasField)
                        out.probeElevation[c] = freeSurfaceElevation(sys, m, 0).total();
                }
            } catch (const NumericalError&) {
                if (singularIsNaN) {
                    // The whole (speed, heading) cell: its damping linearisation spans every ω.
                    const std::size_t c0 = (static_cast<std::size_t>(is) * nh + ih) * nw;
                    const double nan = std::numeric_limits<double>::quiet_NaN();
                    for (int iw = 0; iw < nw; ++iw) {
                        out.xi[c0 + iw] = Eigen::VectorXcd::Constant(base.nModes(), {nan, nan});
                        out.elevation[c0 + iw] = {nan, nan};
                        out.flags[c0 + iw] = 0;
                    }
                    const std::size_t p0 = (static_cast<std::size_t>(is) * nh + ih) * np;
                    for (int k = 0; k < np; ++k) {
                        out.probeXi[p0 + k] = Eigen::VectorXcd::Constant(base.nModes(), {nan, nan});
                        out.probeElevation[p0 + k] = {nan, nan};
                    }
                } else {
                    keepFailure(speed, ih, omega);
                }
            } catch (...) {
                keepFailure(speed, ih, omega);
            }
#pragma omp critical(davit_pipeline_progress)
            {
                ++done;
                feedback.progress(progressFrom + (progressTo - progressFrom) * done / (ns * nh));
                if (feedback.isCancelled())
                    stop = true;
            }
        }
    if (failure) {
        try {
            std::rethrow_exception(failure);
        } catch (const NumericalError& e) {
            throw NumericalError("the motions failed at " + failedCell + ": " + e.problem(),
                                 e.value(), e.limit(), e.fix());
        }
    }
    feedback.checkCancelled();
    return out;
}

} // namespace davit
