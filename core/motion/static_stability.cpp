#include "motion/static_stability.h"

#include "base/error.h"
#include "motion/coefficients.h"
#include "motion/forward_speed.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <complex>

namespace davit {

StaticDivergence staticDivergence(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness)
{
    const Eigen::Index n = mass.rows();
    DAVIT_REQUIRE(n > 0 && n % 6 == 0 && mass.cols() == n && stiffness.rows() == n &&
                      stiffness.cols() == n,
                  "static stability needs square mass and stiffness matrices of 6N modes",
                  std::to_string(mass.rows()) + " x " + std::to_string(mass.cols()) + " and " +
                      std::to_string(stiffness.rows()) + " x " + std::to_string(stiffness.cols()));
    using cd = std::complex<double>;
    Eigen::EigenSolver<Eigen::MatrixXd> es(mass.partialPivLu().solve(stiffness), true);
    double scale = 0.0;
    for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k)
        scale = std::max(scale, std::abs(es.eigenvalues()(k)));
    StaticDivergence out;
    for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
        const cd l = es.eigenvalues()(k);
        if (!(l.real() < -1e-9 * scale) || std::abs(l.imag()) > 1e-9 * scale)
            continue;
        if (!out.stable && l.real() >= out.eigenvalue)
            continue;
        // The mode that holds most of the kinetic energy of the eigenvector (rad and m mixed).
        Eigen::Index m = 0;
        (es.eigenvectors().col(k).cwiseAbs2().cwiseProduct(mass.diagonal().cast<cd>()))
            .real()
            .maxCoeff(&m);
        out.stable = false;
        out.eigenvalue = l.real();
        out.body = static_cast<int>(m / 6);
        out.mode = static_cast<int>(m % 6);
    }
    return out;
}

StaticMatrices staticMatrices(const MotionSystem& sys, double speed)
{
    sys.validate();
    DAVIT_REQUIRE(std::isfinite(speed), "ship speed must be finite", std::to_string(speed));
    const int n = sys.nModes();
    const RadiationCoefficients rad = interpolateRadiation(*sys.hydro, 0.0);
    const double u = sys.speedCorrections ? speed : 0.0;
    StaticMatrices m;
    m.mass = rad.addedMass;
    m.stiffness = radiationImpedance(rad.addedMass, Eigen::MatrixXd::Zero(n, n), 0.0, u).real();
    for (int b = 0; b < static_cast<int>(sys.bodies.size()); ++b) {
        const MotionBody& body = sys.bodies[static_cast<std::size_t>(b)];
        m.mass.block<6, 6>(6 * b, 6 * b) += body.mass;
        m.stiffness.block<6, 6>(6 * b, 6 * b) +=
            body.stiffness + body.externalStiffness + speed * speed * body.liftStiffness;
    }
    if (sys.couplingStiffness.size())
        m.stiffness += sys.couplingStiffness;
    return m;
}

StaticDivergence staticDivergence(const MotionSystem& sys, double speed)
{
    const StaticMatrices m = staticMatrices(sys, speed);
    return staticDivergence(m.mass, m.stiffness);
}

} // namespace davit
