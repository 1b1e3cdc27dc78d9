#include "timedomain/cummins.h"

#include "base/error.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <cstdio>

namespace davit {

using cd = std::complex<double>;

namespace {

std::string num(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

/// The memory states in flat arrays: ż_s = p_s z_s + ẋ[col_s], μ[row_s] += Re(c_s z_s),
/// c = r (real pole) or 2r (conjugate pair stored once).
struct Memory {
    Eigen::VectorXcd pole, coef;
    std::vector<int> row, col;

    explicit Memory(const RadiationStateSpace& ss)
    {
        const int n = ss.nComplexStates();
        pole.resize(n);
        coef.resize(n);
        int s = 0;
        for (const MemoryEntry& e : ss.entries)
            for (std::size_t k = 0; k < e.kernel.poles.size(); ++k, ++s) {
                pole(s) = e.kernel.poles[k];
                coef(s) = (e.kernel.poles[k].imag() != 0.0 ? 2.0 : 1.0) * e.kernel.residues[k];
                row.push_back(e.row);
                col.push_back(e.col);
            }
    }
    int size() const { return static_cast<int>(pole.size()); }
};

struct State {
    Eigen::VectorXd x, v;
    Eigen::VectorXcd z;
};

class System {
public:
    System(const CumminsModel& m, const ForceFunction& f)
        : m_model(m), m_force(f), m_memory(m.radiation),
          m_lu(m.mass + m.radiation.addedMassInfinity)
    {
        m_f.resize(m.nModes());
        m_mu.resize(m.nModes());
    }
    const Memory& memory() const { return m_memory; }

    /// Derivatives (ẋ, ẍ, ż) at time t; also returns ẍ in `acc`.
    void derivative(double t, const State& s, State& d)
    {
        m_f.setZero();
        if (m_force)
            m_force(t, s.x, s.v, m_f);
        m_mu.setZero();
        for (int k = 0; k < m_memory.size(); ++k)
            m_mu(m_memory.row[std::size_t(k)]) += (m_memory.coef(k) * s.z(k)).real();
        Eigen::VectorXd rhs = m_f - m_mu - m_model.damping * s.v - m_model.stiffness * s.x;
        for (const RollNonlinearity& r : m_model.roll) {
            const double phi = s.x(r.mode), w = s.v(r.mode);
            double moment = r.quadraticDamping * w * std::abs(w) + r.cubicDamping * w * w * w;
            if (r.gz)
                moment += r.weight * (r.gz->evaluate(phi) - r.gz->derivative(0.0) * phi);
            rhs(r.mode) -= moment;
        }
        d.x = s.v;
        d.v = m_lu.solve(rhs);
        d.z.resize(m_memory.size());
        for (int k = 0; k < m_memory.size(); ++k)
            d.z(k) = m_memory.pole(k) * s.z(k) + s.v(m_memory.col[std::size_t(k)]);
    }

private:
    const CumminsModel& m_model;
    const ForceFunction& m_force;
    Memory m_memory;
    Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;
    Eigen::VectorXd m_f, m_mu;
};

void axpy(const State& a, double h, const State& d, State& out)
{
    out.x = a.x + h * d.x;
    out.v = a.v + h * d.v;
    out.z = a.z + h * d.z;
}

} // namespace

void CumminsModel::validate() const
{
    const int n = nModes();
    DAVIT_REQUIRE(n > 0 && n % 6 == 0 && mass.cols() == n, "Cummins model: mass matrix size",
                  std::to_string(mass.rows()) + " x " + std::to_string(mass.cols()), "6N x 6N");
    auto same = [&](const Eigen::MatrixXd& a, const char* what) {
        DAVIT_REQUIRE(a.rows() == n && a.cols() == n && a.allFinite(),
                      std::string("Cummins model: ") + what + " of the wrong size or not finite",
                      std::to_string(a.rows()) + " x " + std::to_string(a.cols()),
                      std::to_string(n) + " x " + std::to_string(n));
    };
    same(mass, "mass matrix");
    same(damping, "damping matrix");
    same(stiffness, "stiffness matrix");
    same(radiation.addedMassInfinity, "A∞");
    DAVIT_REQUIRE(radiation.nModes == n, "Cummins model: memory fitted for another mode count",
                  std::to_string(radiation.nModes), std::to_string(n));
    for (const MemoryEntry& e : radiation.entries)
        for (const cd& p : e.kernel.poles)
            DAVIT_REQUIRE(p.real() < 0.0, "Cummins model: unstable memory pole",
                          num(p.real()) + " + " + num(p.imag()) + "i rad/s", "Re p < 0");
    for (const RollNonlinearity& r : roll) {
        DAVIT_REQUIRE(r.mode >= 0 && r.mode < n && r.mode % 6 == 3,
                      "Cummins model: nonlinear roll on a mode that is not a roll",
                      std::to_string(r.mode + 1), "6b + 4 (1-based)");
        DAVIT_REQUIRE(r.quadraticDamping >= 0.0 && r.cubicDamping >= 0.0,
                      "Cummins model: roll damping must not be negative",
                      num(r.quadraticDamping) + ", " + num(r.cubicDamping));
        DAVIT_REQUIRE(!r.gz || r.weight > 0.0, "Cummins model: a GZ curve needs the weight Δg > 0",
                      num(r.weight) + " N");
    }
}

double CumminsModel::highestNaturalFrequency() const
{
    Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> es(stiffness, mass + radiation.addedMassInfinity,
                                                      false);
    double w2 = 0.0;
    for (Eigen::Index k = 0; k < es.alphas().size(); ++k) {
        const cd lambda = es.alphas()(k) / es.betas()(k);
        if (std::isfinite(lambda.real()))
            w2 = std::max(w2, std::abs(lambda));
    }
    return std::sqrt(w2);
}

CumminsResult integrateCummins(const CumminsModel& model, const ForceFunction& force,
                               const CumminsOptions& o, Feedback& feedback)
{
    model.validate();
    const int n = model.nModes();
    const double dt = o.timeStep;
    DAVIT_REQUIRE(dt > 0.0 && o.duration >= dt && o.outputEvery >= 1,
                  "time-domain step, duration or output interval invalid",
                  "Δt " + num(dt) + " s, T " + num(o.duration) + " s", "0 < Δt <= T");
    const double wMax =
        std::max(model.highestNaturalFrequency(), model.radiation.maxPoleMagnitude());
    DAVIT_REQUIRE(wMax * dt <= 2.5, "time step too large for Runge-Kutta stability", num(dt) + " s",
                  "<= " + num(2.5 / wMax) + " s (fastest mode " + num(wMax) + " rad/s)",
                  "use a smaller time step");
    DAVIT_REQUIRE(o.position.size() == 0 || o.position.size() == n,
                  "initial position of the wrong size", std::to_string(o.position.size()),
                  std::to_string(n));
    DAVIT_REQUIRE(o.velocity.size() == 0 || o.velocity.size() == n,
                  "initial velocity of the wrong size", std::to_string(o.velocity.size()),
                  std::to_string(n));

    System sys(model, force);
    State s{o.position.size() ? o.position : Eigen::VectorXd::Zero(n),
            o.velocity.size() ? o.velocity : Eigen::VectorXd::Zero(n),
            Eigen::VectorXcd::Zero(sys.memory().size())};
    const int nSteps = static_cast<int>(std::llround(o.duration / dt));
    const int nOut = nSteps / o.outputEvery + 1;
    CumminsResult r;
    r.nSteps = nSteps;
    r.time.reserve(std::size_t(nOut));
    r.position.resize(nOut, n);
    r.velocity.resize(nOut, n);
    r.acceleration.resize(nOut, n);
    State k1, k2, k3, k4, tmp;
    int out = 0, lastPercent = -1;
    for (int step = 0; step <= nSteps; ++step) {
        const double t = step * dt;
        sys.derivative(t, s, k1);
        if (step % o.outputEvery == 0 && out < nOut) {
            r.time.push_back(t);
            r.position.row(out) = s.x.transpose();
            r.velocity.row(out) = s.v.transpose();
            r.acceleration.row(out) = k1.v.transpose();
            ++out;
        }
        if (step == nSteps)
            break;
        axpy(s, 0.5 * dt, k1, tmp);
        sys.derivative(t + 0.5 * dt, tmp, k2);
        axpy(s, 0.5 * dt, k2, tmp);
        sys.derivative(t + 0.5 * dt, tmp, k3);
        axpy(s, dt, k3, tmp);
        sys.derivative(t + dt, tmp, k4);
        s.x += dt / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
        s.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
        s.z += dt / 6.0 * (k1.z + 2.0 * k2.z + 2.0 * k3.z + k4.z);
        if (step % 256 == 0) {
            feedback.checkCancelled();
            if (!s.x.allFinite() || !s.v.allFinite())
                throw NumericalError("time-domain integration diverged", "at t = " + num(t) + " s",
                                     {}, "reduce the time step or check the model's matrices");
        }
        const int percent = static_cast<int>(100.0 * step / nSteps);
        if (percent != lastPercent) {
            feedback.progress(percent / 100.0);
            lastPercent = percent;
        }
    }
    r.time.resize(std::size_t(out));
    r.position.conservativeResize(out, n);
    r.velocity.conservativeResize(out, n);
    r.acceleration.conservativeResize(out, n);
    if (!r.position.allFinite() || !r.velocity.allFinite())
        throw NumericalError("time-domain integration diverged", {}, {},
                             "reduce the time step or check the model's matrices");
    feedback.progress(1.0);
    return r;
}

Eigen::MatrixXd directConvolution(const std::function<Eigen::MatrixXd(double)>& kernel,
                                  const Eigen::MatrixXd& velocity, double dt)
{
    const Eigen::Index nT = velocity.rows(), n = velocity.cols();
    std::vector<Eigen::MatrixXd> k(static_cast<std::size_t>(nT));
    for (Eigen::Index i = 0; i < nT; ++i)
        k[std::size_t(i)] = kernel(double(i) * dt);
    Eigen::MatrixXd mu = Eigen::MatrixXd::Zero(nT, n);
    for (Eigen::Index i = 1; i < nT; ++i) {
        Eigen::VectorXd sum = 0.5 * (k[std::size_t(i)] * velocity.row(0).transpose() +
                                     k[0] * velocity.row(i).transpose());
        for (Eigen::Index j = 1; j < i; ++j)
            sum += k[std::size_t(i - j)] * velocity.row(j).transpose();
        mu.row(i) = dt * sum.transpose();
    }
    return mu;
}

Eigen::MatrixXd stateSpaceConvolution(const RadiationStateSpace& ss,
                                      const Eigen::MatrixXd& velocity, double dt)
{
    const Memory mem(ss);
    const Eigen::Index nT = velocity.rows();
    Eigen::MatrixXd mu = Eigen::MatrixXd::Zero(nT, velocity.cols());
    Eigen::VectorXcd z = Eigen::VectorXcd::Zero(mem.size());
    // Exact for u linear on [t, t + Δt]: z⁺ = e^{pΔt} z + u₀ a + (u₁ − u₀) b, with
    // a = (e^{pΔt} − 1)/p, b = (e^{pΔt} − 1 − pΔt)/(p² Δt).
    for (Eigen::Index i = 0; i < nT; ++i) {
        if (i > 0)
            for (int k = 0; k < mem.size(); ++k) {
                const cd p = mem.pole(k), e = std::exp(p * dt);
                const double u0 = velocity(i - 1, mem.col[std::size_t(k)]);
                const double u1 = velocity(i, mem.col[std::size_t(k)]);
                z(k) =
                    e * z(k) + u0 * (e - 1.0) / p + (u1 - u0) * (e - 1.0 - p * dt) / (p * p * dt);
            }
        for (int k = 0; k < mem.size(); ++k)
            mu(i, mem.row[std::size_t(k)]) += (mem.coef(k) * z(k)).real();
    }
    return mu;
}

} // namespace davit
