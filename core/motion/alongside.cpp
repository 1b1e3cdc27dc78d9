#include "motion/alongside.h"

#include "base/error.h"
#include "motion/rigid_body.h"

#include <Eigen/Geometry>

#include <cmath>

namespace davit {

Eigen::MatrixXd alongsideCoupling(const Matrix6d& k, const Eigen::Vector3d& shipReference,
                                  const Eigen::Vector3d& boatReference, double boatYaw)
{
    const Matrix6d ks =
        rotateModes(k, Eigen::AngleAxisd(boatYaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    Matrix6d t = Matrix6d::Identity();
    t.topRows<3>() = pointTransfer(boatReference - shipReference);
    Eigen::Matrix<double, 6, 12> d;
    d.leftCols<6>() = -t;
    d.rightCols<6>() = Matrix6d::Identity();
    const Eigen::MatrixXd c = d.transpose() * ks * d;
    return 0.5 * (c + c.transpose());
}

namespace {

Eigen::MatrixXd blockDiagonal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(a.rows() + b.rows(), a.cols() + b.cols());
    m.topLeftCorner(a.rows(), a.cols()) = a;
    m.bottomRightCorner(b.rows(), b.cols()) = b;
    return m;
}

Eigen::MatrixXcd stackRows(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b)
{
    Eigen::MatrixXcd m(a.rows() + b.rows(), a.cols());
    m.topRows(a.rows()) = a;
    m.bottomRows(b.rows()) = b;
    return m;
}

/// The waves both sets hold, potentials stacked (a's rows then b's), a's field potentials.
ScatteringSet stackScattering(const ScatteringSet& a, const ScatteringSet& b)
{
    ScatteringSet c;
    std::vector<int> ia, ib;
    for (int i = 0; i < a.nWaves(); ++i) {
        const int j = b.find(a.waves[static_cast<std::size_t>(i)]);
        if (j < 0)
            continue;
        c.waves.push_back(a.waves[static_cast<std::size_t>(i)]);
        ia.push_back(i);
        ib.push_back(j);
    }
    const auto nw = static_cast<Eigen::Index>(c.waves.size());
    c.potential.resize(a.potential.rows() + b.potential.rows(), nw);
    c.fieldPotential.resize(a.fieldPotential.rows(), nw);
    for (Eigen::Index k = 0; k < nw; ++k) {
        c.potential.col(k) << a.potential.col(ia[static_cast<std::size_t>(k)]),
            b.potential.col(ib[static_cast<std::size_t>(k)]);
        if (a.fieldPotential.rows())
            c.fieldPotential.col(k) = a.fieldPotential.col(ia[static_cast<std::size_t>(k)]);
    }
    return c;
}

} // namespace

HydroDatabase combineWithoutInteraction(const HydroDatabase& a, const HydroDatabase& b)
{
    DAVIT_REQUIRE(a.nBodies() == 1 && b.nBodies() == 1,
                  "combining databases without interaction needs two single-body databases",
                  std::to_string(a.nBodies()) + " and " + std::to_string(b.nBodies()) + " bodies");
    DAVIT_REQUIRE(a.headings.size() == b.headings.size() &&
                      a.frequencies.size() == b.frequencies.size(),
                  "the two databases must have the same headings and frequencies",
                  std::to_string(a.headings.size()) + "/" + std::to_string(a.frequencies.size()),
                  std::to_string(b.headings.size()) + "/" + std::to_string(b.frequencies.size()));
    for (std::size_t h = 0; h < a.headings.size(); ++h)
        DAVIT_REQUIRE(std::abs(a.headings[h] - b.headings[h]) < 1e-9,
                      "the two databases must have the same headings",
                      std::to_string(a.headings[h]), std::to_string(b.headings[h]));
    HydroDatabase c;
    c.bodies = {a.bodies[0], b.bodies[0]};
    c.headings = a.headings;
    c.rho = a.rho;
    c.g = a.g;
    c.depth = a.depth;
    c.lids = a.lids && b.lids;
    c.fieldPoints = a.fieldPoints;
    c.symmetry = "none";
    c.nUnknowns = a.nUnknowns + b.nUnknowns;
    if (a.addedMassZero.size() && b.addedMassZero.size())
        c.addedMassZero = blockDiagonal(a.addedMassZero, b.addedMassZero);
    if (a.addedMassInfinity.size() && b.addedMassInfinity.size())
        c.addedMassInfinity = blockDiagonal(a.addedMassInfinity, b.addedMassInfinity);
    c.scatteringZero = stackScattering(a.scatteringZero, b.scatteringZero);
    for (std::size_t i = 0; i < a.frequencies.size(); ++i) {
        const HydroFrequencyResult& fa = a.frequencies[i];
        const HydroFrequencyResult& fb = b.frequencies[i];
        DAVIT_REQUIRE(std::abs(fa.omega - fb.omega) < 1e-9,
                      "the two databases must have the same frequencies", std::to_string(fa.omega),
                      std::to_string(fb.omega));
        HydroFrequencyResult f;
        f.omega = fa.omega;
        f.ok = fa.ok && fb.ok;
        f.failure = !fa.ok ? fa.failure : fb.failure;
        f.addedMass = blockDiagonal(fa.addedMass, fb.addedMass);
        f.damping = blockDiagonal(fa.damping, fb.damping);
        f.froudeKrylov = stackRows(fa.froudeKrylov, fb.froudeKrylov);
        f.diffraction = stackRows(fa.diffraction, fb.diffraction);
        f.diffractedElevation = fa.diffractedElevation;
        if (fa.radiatedElevation.size()) {
            f.radiatedElevation = Eigen::MatrixXcd::Zero(fa.radiatedElevation.rows(), 12);
            f.radiatedElevation.leftCols(6) = fa.radiatedElevation;
        }
        f.reciprocalCondition = std::min(fa.reciprocalCondition, fb.reciprocalCondition);
        f.scattering = stackScattering(fa.scattering, fb.scattering);
        c.frequencies.push_back(std::move(f));
    }
    return c;
}

} // namespace davit
