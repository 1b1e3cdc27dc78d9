// The panel-method solver (see solver.h). Potential formulation, collocation at centroids,
// piecewise-constant φ:
//   hull row i:  2π φ_i − Σ_j D_ij φ_j − K Σ_m S_im φ'_m = −Σ_j S_ij σ_j
//   lid row l:      − Σ_j D_lj φ_j − 4π φ'_l − K Σ_m S_lm φ'_m = −Σ_j S_lj σ_j
// with S_ij = ∫_{S_j} G(x_i, ξ) dS, D_ij = ∫_{S_j} ∂G/∂n_ξ dS, G = 1/r + 1/r₁ + G_w, j over hull
// panels, m over lid panels (normal +z, where ∂G/∂n = K G by the free-surface condition).
// The lid equations state that the Green identity vanishes inside the body up to its
// waterplane; φ' (a normal dipole on the lid) is zero for the exact solution and only removes
// the irregular frequencies (extended integral equation, Lee, Newman & Zhu 1996; WAMIT theory
// manual ch. 10).
//
// Work per run: the Rankine parts of S and D once (they do not depend on ω); per frequency
// the wave parts by row blocks, each block immediately folded into the (symmetry-reduced)
// system matrices and into the right-hand sides S·σ, so S is never stored whole; one LU per
// symmetry class serves all radiation modes and headings.

#include "hydro/bem/solver.h"

#include "base/error.h"
#include "base/log.h"
#include "base/units.h"
#include "hydro/bem/dense_lu.h"
#include "hydro/bem/field_kernels.h"
#include "hydro/bem/identity_checks.h"
#include "hydro/bem/kernels.h"
#include "hydro/bem/placement.h"
#include "hydro/bem/symmetry.h"
#include "hydro/bem/workspace.h"
#include "hydro/green/dispersion.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

extern "C" void zgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const std::complex<double>* alpha,
                       const std::complex<double>* a, const int* lda, const std::complex<double>* b,
                       const int* ldb, const std::complex<double>* beta, std::complex<double>* c,
                       const int* ldc, std::size_t transaLen, std::size_t transbLen);

namespace davit {

namespace {

using cd = std::complex<double>;
using bem::SolverPanel;
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixXcd = Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kBlockRows = 96; // rows per assembly block (cancellation / progress granularity)

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

std::string fmt(double v, const char* f = "%.4g")
{
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

/// Collects the first exception thrown inside an OpenMP loop (exceptions must not leave a
/// parallel region) and rethrows it, as a NumericalError naming the stage, after the loop.
class ParallelErrors {
public:
    template <typename F> void run(F&& f)
    {
        try {
            f();
        } catch (const std::exception& e) {
#pragma omp critical(davit_bem_errors)
            if (m_message.empty())
                m_message = e.what();
        }
    }
    void rethrow(const std::string& stage) const
    {
        if (!m_message.empty())
            throw NumericalError(stage + " failed: " + m_message);
    }

private:
    std::string m_message;
};

struct QuadPoint {
    Eigen::Vector3d x;
    double w;
};

/// Everything about the panels that does not depend on frequency.
struct Problem {
    /// Hull panels of all bodies, then lid panels, then gap-lid panels (gap damping only).
    std::vector<SolverPanel> panels;
    int nHull = 0;
    int nLid = 0;
    int nGap = 0;
    double gapEps = 0.0; ///< ε of the damped free-surface condition on the gap lid
    int nBodies = 0;
    double depth = std::numeric_limits<double>::infinity(); ///< m; +∞ deep water
    std::vector<Eigen::Vector3d> refPoints;
    std::vector<Vector6d> normal6;                  ///< hull panels: (n, (x - x_ref) × n)
    std::vector<std::vector<QuadPoint>> quadrature; ///< hull panels, weights sum to the area
    bem::MirrorSymmetry sym;
    int nRepHull = 0;             ///< orbits [0, nRepHull) are hull, the rest lid (or gap lid)
    std::vector<char> orbitIsGap; ///< per orbit: a gap-lid orbit (after all lid orbits)

    int n() const { return static_cast<int>(panels.size()); }
    int nRep() const { return sym.nOrbits; }
    int G() const { return sym.groupSize; }
    int nModes() const { return 6 * nBodies; }
    bool finiteDepth() const { return depth < std::numeric_limits<double>::infinity(); }
};

std::vector<QuadPoint> panelQuadrature(const SolverPanel& p)
{
    std::vector<QuadPoint> q;
    const auto& c = p.corners;
    if (p.nCorners == 3) {
        const double w = p.geometry.area / 3.0;
        const double a = 1.0 / 6.0, b = 2.0 / 3.0;
        const double bary[3][3] = {{b, a, a}, {a, b, a}, {a, a, b}};
        for (const auto& l : bary)
            q.push_back({l[0] * c[0] + l[1] * c[1] + l[2] * c[2], w});
        return q;
    }
    // 2 x 2 Gauss on the bilinear map of the quad, weights scaled to the panel area.
    const double g = 1.0 / std::sqrt(3.0);
    double sum = 0.0;
    for (double u : {-g, g})
        for (double v : {-g, g}) {
            const double n0 = 0.25 * (1 - u) * (1 - v), n1 = 0.25 * (1 + u) * (1 - v),
                         n2 = 0.25 * (1 + u) * (1 + v), n3 = 0.25 * (1 - u) * (1 + v);
            const Eigen::Vector3d x = n0 * c[0] + n1 * c[1] + n2 * c[2] + n3 * c[3];
            const Eigen::Vector3d xu =
                0.25 * (-(1 - v) * c[0] + (1 - v) * c[1] + (1 + v) * c[2] - (1 + v) * c[3]);
            const Eigen::Vector3d xv =
                0.25 * (-(1 - u) * c[0] - (1 + u) * c[1] + (1 + u) * c[2] + (1 - u) * c[3]);
            const double w = xu.cross(xv).norm();
            q.push_back({x, w});
            sum += w;
        }
    for (auto& qp : q)
        qp.w *= sum > 0 ? p.geometry.area / sum : 0.25;
    return q;
}

/// The smallest keel clearance relative to the panel size, for the warning of seaFloorCheck.
struct KeelClearance {
    double ratio = std::numeric_limits<double>::infinity();
    double clearance = 0.0, size = 0.0;
    std::string where;
};

/// The panel against the sea floor z = −h (solver.h): below it, or facing down and touching it
/// (the keel on the floor), is an InputError; a downward-facing panel closer to the floor than
/// its own size is remembered for one warning.
void seaFloorCheck(const SolverPanel& sp, const std::string& where, double h, double zTol,
                   KeelClearance& worst)
{
    double zMin = 0.0;
    for (int k = 0; k < sp.nCorners; ++k)
        zMin = std::min(zMin, sp.corners[static_cast<std::size_t>(k)].z());
    DAVIT_REQUIRE(zMin >= -h - zTol, where + " reaches below the sea floor",
                  "z = " + fmt(zMin, "%.6g") + " m",
                  "z >= " + fmt(-h, "%.6g") + " m (depth " + fmt(h, "%.6g") + " m)",
                  "give the true water depth, or check the draft and the mesh's vertical origin "
                  "(z = 0 is the calm waterline)");
    const double nz = sp.geometry.normal.z();
    DAVIT_REQUIRE(!(nz < -1e-3 && zMin <= -h + zTol),
                  where + " touches the sea floor from above (the keel rests on the floor: no "
                          "water under it)",
                  "z = " + fmt(zMin, "%.6g") + " m, depth " + fmt(h, "%.6g") + " m",
                  "a clearance above z = " + fmt(-h, "%.6g") + " m",
                  "give a larger depth, or mesh a bottom-mounted body without the panels that "
                  "rest on the floor (its walls may stand on it)");
    if (nz < -0.5) {
        const double c = zMin + h, size = 2.0 * sp.geometry.radius;
        if (c / size < worst.ratio)
            worst = {c / size, c, size, where};
    }
}

/// Thin parts (a heave plate, a fin, a skeg): two hull panels of one body that face each other
/// (opposite normals within 37°, neither sharing a corner) closer than a quarter of their size,
/// the footprint of one over the other. One warning for the thinnest pair, with the ratio
/// (docs/validation.md, "Thin plates and touching bodies").
void thinPartCheck(const std::vector<SolverPanel>& hull, const std::vector<int>& meshIndex,
                   const std::vector<HydroBody>& bodies, double zTol,
                   std::vector<std::string>& warnings)
{
    double worst = 0.25;
    int wi = -1, wj = -1;
    double wd = 0.0, ws = 0.0;
    const int n = static_cast<int>(hull.size());
    for (int i = 0; i < n; ++i) {
        const PanelGeometry& gi = hull[static_cast<std::size_t>(i)].geometry;
        for (int j = i + 1; j < n; ++j) {
            const SolverPanel& pj = hull[static_cast<std::size_t>(j)];
            if (pj.body != hull[static_cast<std::size_t>(i)].body)
                continue;
            const PanelGeometry& gj = pj.geometry;
            if (gi.normal.dot(gj.normal) > -0.8)
                continue;
            const Eigen::Vector3d c = gj.centroid - gi.centroid;
            const double size = std::sqrt(std::max(gi.area, gj.area));
            if (c.squaredNorm() > size * size)
                continue;
            const double d = std::abs(gi.normal.dot(c));
            if (d >= worst * size || (c - gi.normal.dot(c) * gi.normal).norm() > 0.5 * size)
                continue;
            bool adjacent = false;
            for (int a = 0; a < hull[static_cast<std::size_t>(i)].nCorners && !adjacent; ++a)
                for (int b = 0; b < pj.nCorners && !adjacent; ++b)
                    adjacent =
                        (hull[static_cast<std::size_t>(i)].corners[static_cast<std::size_t>(a)] -
                         pj.corners[static_cast<std::size_t>(b)])
                            .norm() <= zTol;
            if (adjacent)
                continue;
            worst = d / size;
            wi = i;
            wj = j;
            wd = d;
            ws = size;
        }
    }
    if (wi < 0)
        return;
    const int body = hull[static_cast<std::size_t>(wi)].body;
    warnings.push_back(
        "thin part of body '" + bodies[static_cast<std::size_t>(body)].name + "': its wet panels " +
        std::to_string(meshIndex[static_cast<std::size_t>(wi)] + 1) + " and " +
        std::to_string(meshIndex[static_cast<std::size_t>(wj)] + 1) + " face each other " +
        fmt(wd) + " m apart, " + fmt(worst, "%.2f") + " of their size " + fmt(ws) +
        " m: keep the two faces' panels aligned (mirror images of each other) and the part "
        "closed by its rim, or refine the faces towards the thickness; check the Haskind and "
        "energy warnings of this run (docs/validation.md, \"Thin plates and touching bodies\")");
}

Problem buildProblem(const std::vector<HydroBody>& bodies, const HydroOptions& options,
                     std::vector<std::string>& warnings)
{
    Problem pb;
    pb.nBodies = static_cast<int>(bodies.size());
    pb.depth = options.depth;
    KeelClearance keel;
    std::vector<int> hullMeshIndex; // mesh panel index of each hull panel (messages)
    std::vector<SolverPanel> lids;
    double extent = 0.0;
    for (const HydroBody& b : bodies)
        for (const auto& v : b.mesh.vertices())
            extent = std::max(extent, (v + b.position).cwiseAbs().maxCoeff());
    const double zTol = 1e-6 * std::max(extent, 1.0);

    for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
        const HydroBody& b = bodies[bi];
        DAVIT_REQUIRE(std::isfinite(b.yaw) && b.position.allFinite(),
                      "body '" + b.name + "' has a non-finite placement", {}, "finite numbers",
                      "give the position and yaw as numbers");
        const Eigen::Matrix3d R = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).matrix();
        pb.refPoints.push_back(b.position);
        int nWet = 0, nLid = 0;
        for (int i = 0; i < b.mesh.nPanels(); ++i) {
            const Panel& panel = b.mesh.panel(i);
            if (panel.kind == PanelKind::DryHull)
                continue;
            if (panel.kind == PanelKind::Lid && !options.useLids)
                continue;
            SolverPanel sp;
            sp.nCorners = panel.nVertices();
            for (int k = 0; k < sp.nCorners; ++k)
                sp.corners[static_cast<std::size_t>(k)] =
                    R * b.mesh.vertex(panel.vertices[static_cast<std::size_t>(k)]) + b.position;
            if (sp.nCorners == 3)
                sp.corners[3] = sp.corners[2];
            sp.geometry = computePanelGeometry(sp.corners.data(), sp.nCorners);
            sp.body = static_cast<int>(bi);
            sp.lid = panel.kind == PanelKind::Lid;
            const std::string where = (sp.lid ? "lid panel " : "wet panel ") +
                                      std::to_string(i + 1) + " of body '" + b.name + "'";
            DAVIT_REQUIRE(sp.geometry.area > 1e-12 * std::max(extent * extent, 1e-12),
                          where + " has zero area", fmt(sp.geometry.area) + " m²", "> 0",
                          "remove degenerate panels or re-mesh");
            if (pb.finiteDepth())
                seaFloorCheck(sp, where, pb.depth, zTol, keel);
            if (sp.lid) {
                for (int k = 0; k < sp.nCorners; ++k)
                    DAVIT_REQUIRE(std::abs(sp.corners[static_cast<std::size_t>(k)].z()) <= zTol,
                                  where + " is not on the calm free surface",
                                  "z = " + fmt(sp.corners[static_cast<std::size_t>(k)].z()) + " m",
                                  "z = 0",
                                  "generate the lid exactly at z = 0 sharing the "
                                  "hull's waterline vertices");
                lids.push_back(sp);
                ++nLid;
            } else {
                DAVIT_REQUIRE(sp.geometry.centroid.z() <= zTol,
                              where + " lies above the calm waterline",
                              "centroid z = " + fmt(sp.geometry.centroid.z()) + " m", "<= 0",
                              "clip the mesh at the waterline (mark dry panels DryHull)");
                pb.panels.push_back(sp);
                hullMeshIndex.push_back(i);
                ++nWet;
            }
        }
        DAVIT_REQUIRE(nWet > 0, "body '" + b.name + "' has no wet panels", "0", ">= 1",
                      "check the draft or the panel kinds of the mesh");
        if (options.useLids && nLid == 0)
            warnings.push_back("body '" + b.name +
                               "' has no lid panels: irregular frequencies may spoil its "
                               "results; add a waterplane lid");
    }
    if (!options.useLids)
        warnings.push_back("lids are off: irregular-frequency spikes may appear");
    thinPartCheck(pb.panels, hullMeshIndex, bodies, zTol, warnings);
    if (keel.ratio < 1.0)
        warnings.push_back("keel clearance " + fmt(keel.clearance) + " m under " + keel.where +
                           " is smaller than its size " + fmt(keel.size) +
                           " m: the flow between the keel and the sea floor is resolved "
                           "poorly; refine the bottom panels to about the clearance");
    pb.nHull = static_cast<int>(pb.panels.size());
    pb.nLid = static_cast<int>(lids.size());
    pb.panels.insert(pb.panels.end(), lids.begin(), lids.end());

    for (int p = 0; p < pb.nHull; ++p) {
        const SolverPanel& sp = pb.panels[static_cast<std::size_t>(p)];
        const Eigen::Vector3d& n = sp.geometry.normal;
        Vector6d n6;
        n6.head<3>() = n;
        n6.tail<3>() =
            (sp.geometry.centroid - pb.refPoints[static_cast<std::size_t>(sp.body)]).cross(n);
        pb.normal6.push_back(n6);
        pb.quadrature.push_back(panelQuadrature(sp));
    }
    return pb;
}

/// Appends the gap-lid panels (after the lids; they are `lid` panels for the kernels: on
/// z = 0, normal +z) with the damping ε of the free-surface condition on them.
void addGapPanels(Problem& pb, const std::vector<bem::GapLidPanel>& gaps, double eps)
{
    for (const auto& g : gaps) {
        SolverPanel sp;
        sp.corners = g.corners;
        sp.nCorners = 4;
        sp.geometry = computePanelGeometry(sp.corners.data(), 4);
        sp.body = g.bodyA;
        sp.lid = true;
        if (!(sp.geometry.area > 0))
            continue;
        pb.panels.push_back(sp);
        ++pb.nGap;
    }
    pb.gapEps = pb.nGap > 0 ? eps : 0.0;
}

/// Mirror symmetry of the whole panel set (hull, lid and gap-lid panels pair only with their
/// own kind) and the orbit classification.
void detectSymmetry(Problem& pb, const HydroOptions& options)
{
    bem::SymmetryInput si;
    for (int p = 0; p < pb.n(); ++p) {
        const auto& sp = pb.panels[static_cast<std::size_t>(p)];
        si.centroids.push_back(sp.geometry.centroid);
        si.normals.push_back(sp.geometry.normal);
        si.areas.push_back(sp.geometry.area);
        si.kind.push_back(p >= pb.nHull + pb.nLid ? 2 : (sp.lid ? 1 : 0));
    }
    pb.sym = bem::detectMirrorSymmetry(si, options.useSymmetry, options.useSymmetry);
    pb.nRepHull = 0;
    pb.orbitIsGap.assign(static_cast<std::size_t>(pb.sym.nOrbits), 0);
    for (int r = 0; r < pb.sym.nOrbits; ++r) {
        const int p = pb.sym.panel(r, 0);
        if (!pb.panels[static_cast<std::size_t>(p)].lid)
            ++pb.nRepHull;
        pb.orbitIsGap[static_cast<std::size_t>(r)] = p >= pb.nHull + pb.nLid ? 1 : 0;
    }
}

/// σ_c = (1/G) Σ_g χ_c(g) σ∘g for every character c: columns c * m + k.
template <typename Matrix> Matrix projectOnCharacters(const Problem& pb, const Matrix& sigma)
{
    const int G = pb.G(), m = static_cast<int>(sigma.cols()), nH = pb.nHull;
    Matrix out = Matrix::Zero(nH, G * m);
    for (int p = 0; p < nH; ++p) {
        const int r = pb.sym.repOf[static_cast<std::size_t>(p)];
        const int gp = pb.sym.elementOf[static_cast<std::size_t>(p)];
        for (int g = 0; g < G; ++g) {
            const int q = pb.sym.panel(r, g ^ gp); // = g applied to p
            for (int c = 0; c < G; ++c) {
                const double chi = bem::MirrorSymmetry::character(c, g) / double(G);
                out.block(p, c * m, 1, m) += chi * sigma.row(q);
            }
        }
    }
    return out;
}

/// φ(g(rep r)) = Σ_c χ_c(g) X_c(r): the full solution (n x m) from the class solutions.
template <typename Matrix>
Matrix reconstruct(const Problem& pb, const std::vector<Matrix>& x, int nRows)
{
    const int G = pb.G(), m = static_cast<int>(x[0].cols());
    Matrix phi = Matrix::Zero(pb.n(), m);
    for (int r = 0; r < nRows; ++r)
        for (int g = 0; g < G; ++g) {
            const int p = pb.sym.panel(r, g);
            for (int c = 0; c < G; ++c)
                phi.row(p) += double(bem::MirrorSymmetry::character(c, g)) *
                              x[static_cast<std::size_t>(c)].row(r);
        }
    return phi;
}

/// Rankine parts (1/r + 1/r₁) of S and D, rows = orbit representatives, columns = all panels.
struct RankineStore {
    RowMatrixXd S, D;
};

/// Buffers of the per-frequency work, kept from one frequency to the next (same sizes): the
/// systems, their LU (with its single-precision copy), one row block of S and D, the
/// right-hand sides and the far pairs shared between blocks. Allocating them afresh for every
/// frequency cost first-touch page faults of ~3 n² · 16 bytes per frequency.
struct FrequencyWorkspace {
    std::vector<Eigen::MatrixXcd> lt; ///< transposed system per character
    bem::DenseLu<cd> lu;
    RowMatrixXcd sBlk, dBlk;
    Eigen::MatrixXcd b;
    bem::HugeBuffer<bem::WaveValues> farStore; ///< pool of far-pair tiles
    std::vector<int> tileSlot;
};

template <typename M> void resizeHuge(M& m, Eigen::Index rows, Eigen::Index cols)
{
    if (m.rows() == rows && m.cols() == cols)
        return;
    m.resize(rows, cols);
    bem::adviseHugePages(m.data(), sizeof(typename M::Scalar) * std::size_t(m.size()));
}

/// Hull-only real systems of the limits ω -> 0 (G = 1/r + 1/r₁) and ω -> ∞ (G = 1/r − 1/r₁).
struct LimitSystems {
    std::vector<Eigen::MatrixXd> lt0, ltInf; ///< transposed system per character
    Eigen::MatrixXd bInf;                    ///< S·σ_c, nRepHull x (G * 6N)
    /// ω -> 0: radiation (6N columns) then the K = 0 scattering waves (real and imaginary
    /// parts of σ_D as separate real columns: the K = 0 system is real), per character.
    Eigen::MatrixXd b0;
    int nZeroWaves = 0;
    int cols0() const { return static_cast<int>(b0.cols()); }
};

struct IncidentValue {
    cd phi;
    Eigen::Vector3cd grad;
};

/// The unit-amplitude incident wave at finite depth h (hydro_result.h IncidentWave) at x
/// (z clamped into [−h, 0]): φ_I = (i g/ω₀) cosh k(z+h)/cosh kh e^{−ik(x cos μ + y sin μ)} and
/// ∇φ_I = (−ik cos μ, −ik sin μ, k tanh k(z+h)) φ_I, k the propagating root of ω₀. The
/// hyperbolic ratios are written with e^{kz} and e^{−2k(z+h)}, e^{−2kh} (no overflow).
IncidentValue incidentWave(const Eigen::Vector3d& x, double mu, double w0, double k, double g,
                           double h)
{
    const cd I(0.0, 1.0);
    const double z = std::clamp(x.z(), -h, 0.0);
    const double eb = std::exp(-2.0 * k * (z + h)), eh = std::exp(-2.0 * k * h);
    const double ratio = std::exp(k * z) * (1.0 + eb) / (1.0 + eh); // cosh k(z+h) / cosh kh
    const double cm = std::cos(mu), sm = std::sin(mu);
    IncidentValue v;
    v.phi = I * (g / w0) * ratio * std::exp(-I * k * (x.x() * cm + x.y() * sm));
    v.grad = Eigen::Vector3cd(-I * k * cm * v.phi, -I * k * sm * v.phi,
                              k * (1.0 - eb) / (1.0 + eb) * v.phi);
    return v;
}

/// Unit incident wave (direction mu, own frequency w0) on the hull panels: the panel-mean
/// potential ∫φ_I dS / A (Froude–Krylov) and the diffraction normal velocity σ_D = −∂φ_I/∂n.
/// Deep water φ_I = (i g/ω₀) e^{k₀z} e^{−ik₀(x cos μ + y sin μ)}, k₀ = ω₀²/g: ∂φ_I/∂n =
/// (∇ log φ_I · n) times the mean, exact on a flat panel. Finite depth: incidentWave() at the
/// panel's quadrature points (∇ log φ_I varies with z through tanh k(z+h)).
void incidentOnPanels(const Problem& pb, double g, double mu, double w0,
                      Eigen::Ref<Eigen::VectorXcd> phiMean, Eigen::Ref<Eigen::VectorXcd> sigma)
{
    const cd I(0.0, 1.0);
    if (pb.finiteDepth()) {
        const double k = propagatingWaveNumber(w0 * w0 / g, pb.depth);
        for (int p = 0; p < pb.nHull; ++p) {
            const auto& sp = pb.panels[static_cast<std::size_t>(p)];
            cd sumPhi = 0.0, sumDn = 0.0;
            for (const QuadPoint& q : pb.quadrature[static_cast<std::size_t>(p)]) {
                const IncidentValue v = incidentWave(q.x, mu, w0, k, g, pb.depth);
                sumPhi += q.w * v.phi;
                const Eigen::Vector3d& nn = sp.geometry.normal;
                sumDn += q.w * (v.grad.x() * nn.x() + v.grad.y() * nn.y() + v.grad.z() * nn.z());
            }
            phiMean(p) = sumPhi / sp.geometry.area;
            sigma(p) = -sumDn / sp.geometry.area;
        }
        return;
    }
    const double k0 = w0 * w0 / g;
    const double cm = std::cos(mu), sm = std::sin(mu);
    for (int p = 0; p < pb.nHull; ++p) {
        const auto& sp = pb.panels[static_cast<std::size_t>(p)];
        const Eigen::Vector3d& nn = sp.geometry.normal;
        const cd dir = -I * k0 * cm * nn.x() - I * k0 * sm * nn.y() + k0 * nn.z();
        cd sumPhi = 0.0;
        for (const QuadPoint& q : pb.quadrature[static_cast<std::size_t>(p)])
            sumPhi += q.w * I * (g / w0) * std::exp(k0 * q.x.z()) *
                      std::exp(-I * k0 * (q.x.x() * cm + q.x.y() * sm));
        phiMean(p) = sumPhi / sp.geometry.area;
        sigma(p) = -dir * phiMean(p);
    }
}

/// σ_D columns of encounter-frequency scattering waves (HydroOptions::scatteringWaves).
Eigen::MatrixXcd scatteringSigma(const Problem& pb, double g, const std::vector<IncidentWave>& w)
{
    Eigen::MatrixXcd sigma(pb.nHull, static_cast<Eigen::Index>(w.size()));
    Eigen::VectorXcd mean(pb.nHull);
    for (std::size_t k = 0; k < w.size(); ++k) {
        DAVIT_REQUIRE(std::isfinite(w[k].direction) && std::isfinite(w[k].omega) &&
                          w[k].omega > 0.0,
                      "scattering wave needs a finite direction and a wave frequency > 0",
                      fmt(w[k].omega) + " rad/s", "> 0");
        incidentOnPanels(pb, g, w[k].direction, w[k].omega, mean,
                         sigma.col(static_cast<Eigen::Index>(k)));
    }
    return sigma;
}

Eigen::MatrixXd radiationSigma(const Problem& pb)
{
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(pb.nHull, pb.nModes());
    for (int p = 0; p < pb.nHull; ++p) {
        const int b = pb.panels[static_cast<std::size_t>(p)].body;
        s.block(p, 6 * b, 1, 6) = pb.normal6[static_cast<std::size_t>(p)].transpose();
    }
    return s;
}

void assembleRankine(const Problem& pb, bool limits, const Eigen::MatrixXd& zeroSigma,
                     RankineStore& rs, LimitSystems& ls, Feedback& fb, double p0, double p1)
{
    const int n = pb.n(), nR = pb.nRep(), nRH = pb.nRepHull, G = pb.G(), nH = pb.nHull;
    resizeHuge(rs.S, nR, n);
    resizeHuge(rs.D, nR, n);
    Eigen::MatrixXd sigP, sigP0;
    if (limits) {
        ls.lt0.assign(static_cast<std::size_t>(G), Eigen::MatrixXd::Zero(nRH, nRH));
        ls.ltInf.assign(static_cast<std::size_t>(G), Eigen::MatrixXd::Zero(nRH, nRH));
        const Eigen::MatrixXd rad = radiationSigma(pb);
        sigP = projectOnCharacters(pb, rad);
        Eigen::MatrixXd both(nH, rad.cols() + zeroSigma.cols());
        both << rad, zeroSigma;
        sigP0 = projectOnCharacters(pb, both);
        ls.nZeroWaves = static_cast<int>(zeroSigma.cols()) / 2;
        ls.b0.resize(nRH, sigP0.cols());
        ls.bInf.resize(nRH, sigP.cols());
    }
    // Finite depth: the floor image 1/r₂ belongs to the Rankine part; the ω -> 0 system adds
    // the channel function's regular part W0 (kernel0), the ω -> ∞ one the strip images.
    const bool fd = pb.finiteDepth();
    std::unique_ptr<const bem::WaveKernel> kernel0;
    std::unique_ptr<const bem::StripImages> images;
    if (fd && limits) {
        kernel0 = std::make_unique<const bem::WaveKernel>(0.0, pb.depth);
        images = std::make_unique<const bem::StripImages>(pb.depth);
    }
    for (int r0 = 0; r0 < nR; r0 += kBlockRows) {
        fb.checkCancelled();
        const int nb = std::min(kBlockRows, nR - r0);
        const int nbH = limits ? std::clamp(nRH - r0, 0, nb) : 0;
        RowMatrixXd s0(nbH, nH), sInf(nbH, nH);
        ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1)
        for (int rr = 0; rr < nb; ++rr)
            errors.run([&] {
                const int r = r0 + rr;
                const Eigen::Vector3d x =
                    pb.panels[static_cast<std::size_t>(pb.sym.panel(r, 0))].geometry.centroid;
                const Eigen::Vector3d xm(x.x(), x.y(), -x.z());
                const bool lim = rr < nbH;
                std::vector<double> d0(lim ? static_cast<std::size_t>(n) : 0);
                std::vector<double> dInf(lim ? static_cast<std::size_t>(n) : 0);
                const Eigen::Vector3d xf = fd ? bem::floorImage(x, pb.depth) : x;
                for (int j = 0; j < n; ++j) {
                    const auto& pj = pb.panels[static_cast<std::size_t>(j)];
                    const bem::RankineValues a = bem::rankineIntegrals(x, pj);
                    const bem::RankineValues b = bem::rankineIntegrals(xm, pj);
                    rs.S(r, j) = a.source + b.source;
                    rs.D(r, j) = a.dipole + b.dipole;
                    if (fd) {
                        const bem::RankineValues c = bem::rankineIntegrals(xf, pj);
                        rs.S(r, j) += c.source;
                        rs.D(r, j) += c.dipole;
                    }
                    if (lim && j < nH) {
                        s0(rr, j) = rs.S(r, j);
                        d0[static_cast<std::size_t>(j)] = rs.D(r, j);
                        sInf(rr, j) = a.source - b.source;
                        dInf[static_cast<std::size_t>(j)] = a.dipole - b.dipole;
                        if (fd) {
                            const bem::WaveValues w = bem::waveIntegrals(x, pj, *kernel0);
                            s0(rr, j) += w.g.real();
                            d0[static_cast<std::size_t>(j)] += w.dgdn.real();
                            const bem::RankineValues c = bem::stripImageIntegrals(x, pj, *images);
                            sInf(rr, j) += c.source;
                            dInf[static_cast<std::size_t>(j)] += c.dipole;
                        }
                    }
                }
                if (!lim)
                    return;
                for (int q = 0; q < nRH; ++q)
                    for (int c = 0; c < G; ++c) {
                        double acc0 = 0.0, accInf = 0.0;
                        for (int g = 0; g < G; ++g) {
                            const int j = pb.sym.panel(q, g);
                            const double chi = bem::MirrorSymmetry::character(c, g);
                            acc0 += chi * d0[static_cast<std::size_t>(j)];
                            accInf += chi * dInf[static_cast<std::size_t>(j)];
                        }
                        const double diag = q == r ? 2.0 * kPi : 0.0;
                        ls.lt0[static_cast<std::size_t>(c)](q, r) = diag - acc0;
                        ls.ltInf[static_cast<std::size_t>(c)](q, r) = diag - accInf;
                    }
            });
        errors.rethrow("Rankine influence assembly");
        if (nbH > 0) {
            ls.b0.middleRows(r0, nbH).noalias() = s0 * sigP0;
            ls.bInf.middleRows(r0, nbH).noalias() = sInf * sigP;
        }
        fb.progress(p0 + (p1 - p0) * double(r0 + nb) / double(nR));
    }
    if (!rs.S.allFinite() || !rs.D.allFinite())
        throw NumericalError("Rankine influence coefficients hold NaN or Inf", {}, {},
                             "check the mesh for degenerate or coincident panels");
}

/// Added mass −ρ Re ∫ φ_j n_i dS (or the complex integral) from hull potentials (n x m).
template <typename Matrix>
Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, Eigen::Dynamic>
integrateOverHulls(const Problem& pb, const Matrix& phi)
{
    using S = typename Matrix::Scalar;
    Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> f =
        Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>::Zero(pb.nModes(), phi.cols());
    for (int p = 0; p < pb.nHull; ++p) {
        const auto& sp = pb.panels[static_cast<std::size_t>(p)];
        const Vector6d w = pb.normal6[static_cast<std::size_t>(p)] * sp.geometry.area;
        f.middleRows(6 * sp.body, 6) += w.cast<S>() * phi.row(p);
    }
    return f;
}

/// Hull potentials (nHull x cols) of a real limit system for every right-hand side of b
/// (G character blocks of b.cols() / G columns each); consumes the systems.
Eigen::MatrixXd solveLimit(const Problem& pb, std::vector<Eigen::MatrixXd>& lt,
                           const Eigen::MatrixXd& b)
{
    const int G = pb.G(), m = static_cast<int>(b.cols()) / G;
    std::vector<Eigen::MatrixXd> x(static_cast<std::size_t>(G));
    for (int c = 0; c < G; ++c) {
        bem::DenseLu<double> lu;
        lu.factorise(std::move(lt[static_cast<std::size_t>(c)]), true);
        x[static_cast<std::size_t>(c)] = -b.middleCols(c * m, m);
        lu.solve(x[static_cast<std::size_t>(c)]);
    }
    const Eigen::MatrixXd phi = reconstruct(pb, x, pb.nRepHull);
    if (!phi.allFinite())
        throw NumericalError("the limit solution holds NaN or Inf");
    return phi.topRows(pb.nHull);
}

struct FieldPoints {
    std::vector<Eigen::Vector3d> x; ///< on z = 0
    /// Rankine 1/r + 1/r₁ integrals, nPoints x nHull (rd) and nPoints x (nHull + nGap) (rs).
    Eigen::MatrixXd rs, rd;
    std::vector<char> onGap; ///< the point lies on a gap-lid panel (damped surface there)
};

/// Point-in-panel test in the horizontal plane (convex panel, either orientation).
bool insidePanel2d(const SolverPanel& p, const Eigen::Vector3d& x)
{
    int pos = 0, neg = 0;
    for (int k = 0; k < p.nCorners; ++k) {
        const Eigen::Vector3d& a = p.corners[static_cast<std::size_t>(k)];
        const Eigen::Vector3d& b = p.corners[static_cast<std::size_t>((k + 1) % p.nCorners)];
        const double c = (b.x() - a.x()) * (x.y() - a.y()) - (b.y() - a.y()) * (x.x() - a.x());
        (c >= 0 ? pos : neg)++;
    }
    return pos == 0 || neg == 0;
}

FieldPoints prepareFieldPoints(const Problem& pb, const std::vector<Eigen::Vector3d>& pts)
{
    FieldPoints fp;
    for (const auto& p : pts)
        fp.x.emplace_back(p.x(), p.y(), 0.0);
    const int nP = static_cast<int>(fp.x.size());
    const int g0 = pb.nHull + pb.nLid; // first gap panel
    fp.rs.resize(nP, pb.nHull + pb.nGap);
    fp.rd.resize(nP, pb.nHull);
    fp.onGap.assign(static_cast<std::size_t>(nP), 0);
    ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1)
    for (int i = 0; i < nP; ++i)
        errors.run([&] {
            const Eigen::Vector3d& x = fp.x[static_cast<std::size_t>(i)];
            const Eigen::Vector3d xf = bem::floorImage(x, pb.depth); // finite depth only
            for (int j = 0; j < pb.nHull; ++j) {
                // On z = 0 the image point coincides with the point: 1/r₁ = 1/r.
                const SolverPanel& pj = pb.panels[static_cast<std::size_t>(j)];
                const auto a = bem::rankineIntegrals(x, pj);
                fp.rs(i, j) = 2.0 * a.source;
                fp.rd(i, j) = 2.0 * a.dipole;
                if (pb.finiteDepth()) {
                    const auto c = bem::rankineIntegrals(xf, pj);
                    fp.rs(i, j) += c.source;
                    fp.rd(i, j) += c.dipole;
                }
            }
            for (int d = 0; d < pb.nGap; ++d) {
                const SolverPanel& pd = pb.panels[static_cast<std::size_t>(g0 + d)];
                fp.rs(i, pb.nHull + d) = 2.0 * bem::rankineIntegrals(x, pd).source;
                if (pb.finiteDepth())
                    fp.rs(i, pb.nHull + d) += bem::rankineIntegrals(xf, pd).source;
                if (insidePanel2d(pd, fp.x[static_cast<std::size_t>(i)]))
                    fp.onGap[static_cast<std::size_t>(i)] = 1;
            }
        });
    errors.rethrow("field-point influence");
    return fp;
}

/// σ_D of the K = 0 scattering waves as real columns: Re σ, Im σ of each wave in turn (the
/// K = 0 system is real, so the two parts are solved separately and recombined).
Eigen::MatrixXd zeroScatteringSigma(const Problem& pb, const HydroOptions& opt)
{
    const Eigen::MatrixXcd sc = scatteringSigma(pb, opt.g, opt.scatteringWavesZero);
    Eigen::MatrixXd out(pb.nHull, 2 * sc.cols());
    for (Eigen::Index k = 0; k < sc.cols(); ++k) {
        out.col(2 * k) = sc.col(k).real();
        out.col(2 * k + 1) = sc.col(k).imag();
    }
    return out;
}

/// The ω -> 0 problem (G = 1/r + 1/r₁, the free surface a rigid wall ∂φ/∂z = 0): A(0) and the
/// K = 0 scattering of HydroOptions::scatteringWavesZero, potentials at the field points by
/// 4πφ(x) = Σ_hull (D φ_j − S σ_j) with the Rankine integrals of `fp` (the gap lid has no
/// effect at K = 0: its condition is ∂φ/∂z = K(1 − iε)φ = 0 too).
void solveZeroFrequency(const Problem& pb, LimitSystems& ls, const FieldPoints& fp,
                        const HydroOptions& opt, HydroDatabase& db)
{
    const int nM = pb.nModes(), nH = pb.nHull;
    const Eigen::MatrixXd phi = solveLimit(pb, ls.lt0, ls.b0); // nH x (nM + 2 nW)
    const Eigen::MatrixXd f = integrateOverHulls(pb, phi);
    db.addedMassZero = -opt.rho * f.leftCols(nM);
    const int nW = ls.nZeroWaves;
    ScatteringSet& z = db.scatteringZero;
    z.waves = opt.scatteringWavesZero;
    z.potential.resize(nM, nW);
    for (int k = 0; k < nW; ++k)
        z.potential.col(k) = f.col(nM + 2 * k).cast<cd>() + cd(0.0, 1.0) * f.col(nM + 2 * k + 1);
    const int nP = static_cast<int>(fp.x.size());
    z.fieldPotential.resize(nP, nW);
    if (nP > 0 && nW > 0) {
        const Eigen::MatrixXd sigma = zeroScatteringSigma(pb, opt);
        Eigen::MatrixXd pf;
        if (!pb.finiteDepth()) {
            pf = (fp.rd * phi.rightCols(2 * nW) - fp.rs.leftCols(nH) * sigma) / (4.0 * kPi);
        } else { // + the regular part W0 of the channel function (solver.h)
            Eigen::MatrixXd rd = fp.rd, rsH = fp.rs.leftCols(nH);
            const bem::WaveKernel kernel0(0.0, pb.depth);
            ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1)
            for (int i = 0; i < nP; ++i)
                errors.run([&] {
                    for (int j = 0; j < nH; ++j) {
                        const bem::WaveValues w =
                            bem::waveIntegrals(fp.x[static_cast<std::size_t>(i)],
                                               pb.panels[static_cast<std::size_t>(j)], kernel0);
                        rsH(i, j) += w.g.real();
                        rd(i, j) += w.dgdn.real();
                    }
                });
            errors.rethrow("field points of the K = 0 scattering");
            pf = (rd * phi.rightCols(2 * nW) - rsH * sigma) / (4.0 * kPi);
        }
        for (int k = 0; k < nW; ++k)
            z.fieldPotential.col(k) = pf.col(2 * k).cast<cd>() + cd(0.0, 1.0) * pf.col(2 * k + 1);
    }
    if (!z.potential.allFinite() || !z.fieldPotential.allFinite())
        throw NumericalError("the K = 0 scattering holds NaN or Inf");
}

struct Accumulated {
    double addedMassAsym = 0.0, dampingAsym = 0.0, dampingMinEig = 1.0, haskind = 0.0;
    Eigen::VectorXd maxDiffraction;            ///< per mode, over all frequencies and headings
    std::vector<Eigen::MatrixXcd> haskindDiff; ///< per frequency |F_H − F_D|
    double worstRcond = 1.0;
    double worstRcondOmega = 0.0;
    double maxLidRatio = 0.0;
};

void fillNaN(HydroFrequencyResult& r, int nModes, int nHead, int nPts, int nVel,
             const std::string& why)
{
    const cd cn(kNaN, kNaN);
    r.radiatedPotential = Eigen::MatrixXcd::Constant(nVel, nModes, cn);
    r.diffractedPotential = Eigen::MatrixXcd::Constant(nVel, nHead, cn);
    r.incidentPotential = Eigen::MatrixXcd::Constant(nVel, nHead, cn);
    r.radiatedVelocity = Eigen::MatrixXcd::Constant(3 * nVel, nModes, cn);
    r.diffractedVelocity = Eigen::MatrixXcd::Constant(3 * nVel, nHead, cn);
    r.incidentVelocity = Eigen::MatrixXcd::Constant(3 * nVel, nHead, cn);
    r.addedMass = Eigen::MatrixXd::Constant(nModes, nModes, kNaN);
    r.damping = Eigen::MatrixXd::Constant(nModes, nModes, kNaN);
    r.froudeKrylov = Eigen::MatrixXcd::Constant(nModes, nHead, cn);
    r.diffraction = Eigen::MatrixXcd::Constant(nModes, nHead, cn);
    r.radiatedElevation = Eigen::MatrixXcd::Constant(nPts, nModes, cn);
    r.diffractedElevation = Eigen::MatrixXcd::Constant(nPts, nHead, cn);
    r.ok = false;
    r.failure = why;
}

/// Potential and velocity at HydroOptions::velocityPoints from the solved panel potentials
/// (phi: all panels x m, sigma: hull panels x m; m = radiation modes then headings):
///   4π φ(x)  = Σ_hull (D φ_j − S σ_j) − iεK Σ_gap S φ_d,
///   4π ∇φ(x) = Σ_hull (∇D φ_j − ∇S σ_j) − iεK Σ_gap ∇S φ_d   (field_kernels.h).
/// Radiation is solved per unit velocity: per unit motion amplitude multiply by iω.
void velocityPoints(const Problem& pb, const HydroOptions& opt, double omega,
                    const bem::WaveKernel& kernel, const Eigen::MatrixXcd& phi,
                    const Eigen::MatrixXcd& sigma, HydroFrequencyResult& out)
{
    const int nV = static_cast<int>(opt.velocityPoints.size());
    const int nH = pb.nHull, nM = pb.nModes(), nHd = static_cast<int>(opt.headings.size());
    const int m = nM + nHd, g0 = pb.nHull + pb.nLid;
    const double K = omega * omega / opt.g;
    const cd I(0.0, 1.0);
    const cd gapFactor(0.0, -pb.gapEps * K);
    Eigen::MatrixXcd pot(nV, m), vel(3 * nV, m);
    ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1)
    for (int i = 0; i < nV; ++i)
        errors.run([&] {
            const Eigen::Vector3d& x = opt.velocityPoints[static_cast<std::size_t>(i)];
            Eigen::MatrixXcd d(4, nH), s(4, nH);
            for (int j = 0; j < nH; ++j) {
                const bem::FieldInfluence f =
                    bem::fieldInfluence(x, pb.panels[static_cast<std::size_t>(j)], kernel);
                d(0, j) = f.dipole;
                d.block(1, j, 3, 1) = f.gradDipole;
                s(0, j) = f.source;
                s.block(1, j, 3, 1) = f.gradSource;
            }
            Eigen::MatrixXcd r = d * phi.topRows(nH) - s * sigma;
            if (pb.nGap > 0) {
                Eigen::MatrixXcd sg(4, pb.nGap);
                for (int k = 0; k < pb.nGap; ++k) {
                    const bem::FieldInfluence f =
                        bem::fieldInfluence(x, pb.panels[static_cast<std::size_t>(g0 + k)], kernel);
                    sg(0, k) = f.source;
                    sg.block(1, k, 3, 1) = f.gradSource;
                }
                r += gapFactor * (sg * phi.middleRows(g0, pb.nGap));
            }
            r /= 4.0 * kPi;
            pot.row(i) = r.row(0);
            vel.middleRows(3 * i, 3) = r.bottomRows(3);
        });
    errors.rethrow("velocity points at ω = " + fmt(omega) + " rad/s");
    out.radiatedPotential = I * omega * pot.leftCols(nM);
    out.radiatedVelocity = I * omega * vel.leftCols(nM);
    out.diffractedPotential = pot.rightCols(nHd);
    out.diffractedVelocity = vel.rightCols(nHd);
    out.incidentPotential.resize(nV, nHd);
    out.incidentVelocity.resize(3 * nV, nHd);
    for (int h = 0; h < nHd; ++h) {
        const double mu = opt.headings[static_cast<std::size_t>(h)];
        if (pb.finiteDepth()) {
            const double k = propagatingWaveNumber(K, pb.depth);
            for (int i = 0; i < nV; ++i) {
                const IncidentValue v = incidentWave(
                    opt.velocityPoints[static_cast<std::size_t>(i)], mu, omega, k, opt.g, pb.depth);
                out.incidentPotential(i, h) = v.phi;
                out.incidentVelocity.block(3 * i, h, 3, 1) = v.grad;
            }
            continue;
        }
        const double cm = std::cos(mu);
        const double sm = std::sin(mu);
        for (int i = 0; i < nV; ++i) {
            const Eigen::Vector3d& x = opt.velocityPoints[static_cast<std::size_t>(i)];
            const cd p = I * (opt.g / omega) * std::exp(K * std::min(x.z(), 0.0)) *
                         std::exp(-I * K * (x.x() * cm + x.y() * sm));
            out.incidentPotential(i, h) = p;
            out.incidentVelocity(3 * i, h) = -I * K * cm * p;
            out.incidentVelocity(3 * i + 1, h) = -I * K * sm * p;
            out.incidentVelocity(3 * i + 2, h) = K * p;
        }
    }
    if (!pot.allFinite() || !vel.allFinite())
        throw NumericalError("velocity points hold NaN or Inf at ω = " + fmt(omega) + " rad/s");
}

/// b.middleRows(r0, rows of sBlk) = sBlk.leftCols(nH) * sigP by BLAS zgemm (OpenBLAS, threaded):
/// the right-hand-side product of the potential formulation, nR x nH x (G m) complex
/// multiply-adds per frequency, ran at Eigen's SSE2 rate (about a quarter of the frequency's
/// CPU time at 1000-2000 unknowns) before. sBlk is row-major (leading dimension = its columns),
/// read as the transpose of a column-major block.
void blockTimesSigma(const RowMatrixXcd& sBlk, int row0, int rows, int nH,
                     const Eigen::MatrixXcd& sigP, Eigen::MatrixXcd& b, int r0)
{
    const int cols = static_cast<int>(sigP.cols());
    const int lda = static_cast<int>(sBlk.cols()), ldb = static_cast<int>(sigP.rows());
    const int ldc = static_cast<int>(b.rows());
    DAVIT_ASSERT(sigP.rows() == nH && b.cols() == sigP.cols() && nH <= sBlk.cols() &&
                 row0 + rows <= sBlk.rows());
    if (rows == 0 || cols == 0)
        return;
    const cd one = 1.0, zero = 0.0;
    const char ta = 'T', tb = 'N';
    zgemm_(&ta, &tb, &rows, &cols, &nH, &one, &sBlk(row0, 0), &lda, sigP.data(), &ldb, &zero,
           &b(r0 + row0, 0), &ldc, 1, 1);
}

/// Where the scattering waves of one frequency are in the solution: a wave equal to a
/// zero-speed heading at this ω uses that diffraction column, the others get extra columns
/// m0, m0 + 1, ... (in the order of `extra`).
struct ScatteringColumns {
    std::vector<IncidentWave> waves; ///< as requested
    std::vector<int> column;         ///< per wave: column in the solution
    std::vector<IncidentWave> extra; ///< waves of the extra columns
};

ScatteringColumns scatteringColumns(const HydroOptions& opt, double omega, int nM)
{
    ScatteringColumns sc;
    if (opt.scatteringWaves)
        sc.waves = opt.scatteringWaves(omega);
    const int nHd = static_cast<int>(opt.headings.size());
    for (const IncidentWave& w : sc.waves) {
        int col = -1;
        if (w.omega == omega)
            for (int h = 0; h < nHd && col < 0; ++h)
                if (opt.headings[static_cast<std::size_t>(h)] == w.direction)
                    col = nM + h;
        if (col < 0) {
            col = nM + nHd + static_cast<int>(sc.extra.size());
            sc.extra.push_back(w);
        }
        sc.column.push_back(col);
    }
    return sc;
}

/// The scattering columns of a solution-derived matrix (rows kept), in the order of the waves.
Eigen::MatrixXcd scatteringColumnsOf(const ScatteringColumns& sc, const Eigen::MatrixXcd& all)
{
    Eigen::MatrixXcd out(all.rows(), static_cast<Eigen::Index>(sc.waves.size()));
    for (std::size_t k = 0; k < sc.waves.size(); ++k)
        out.col(static_cast<Eigen::Index>(k)) = all.col(sc.column[k]);
    return out;
}

void solveFrequency(const Problem& pb, const RankineStore& rs, const FieldPoints& fp,
                    const HydroOptions& opt, double omega, HydroFrequencyResult& out,
                    HydroTimings& tm, Accumulated& acc, Feedback& fb, double p0, double p1,
                    FrequencyWorkspace& ws)
{
    const double K = omega * omega / opt.g;
    const int n = pb.n(), nR = pb.nRep(), nRH = pb.nRepHull, G = pb.G(), nH = pb.nHull;
    const int nM = pb.nModes(), nHd = static_cast<int>(opt.headings.size());
    const int m0 = nM + nHd; // radiation and zero-speed diffraction columns
    const cd I(0.0, 1.0);
    // Gap lid (Problem::nGap > 0): ∂φ/∂z = K(1 − iε)φ there while G keeps ∂G/∂z = KG, so the
    // free-surface integral of Green's identity leaves −iεK ∫_gap G φ dS on the right-hand
    // side of every row: coefficient +iεK S of the gap unknowns (= −gapFactor·S below).
    const bool hasGap = pb.nGap > 0;
    const cd gapFactor(0.0, -pb.gapEps * K);
    double t = now();
    const bem::WaveKernel kernel(K, pb.depth); // finite depth: the tables of this frequency

    // Normal velocities: radiation (per unit velocity), diffraction σ_D = −∂φ_I/∂n averaged
    // over each panel (φ_I = (i g/ω) e^{Kz} e^{−iK(x cos μ + y sin μ)}), then the scattering
    // waves of other wave numbers that are not one of those headings (columns m0 .. m).
    const ScatteringColumns sc = scatteringColumns(opt, omega, nM);
    const int m = m0 + static_cast<int>(sc.extra.size());
    Eigen::MatrixXcd sigma = Eigen::MatrixXcd::Zero(nH, m);
    sigma.leftCols(nM) = radiationSigma(pb).cast<cd>();
    Eigen::MatrixXcd phiIncMean(nH, nHd); // ∫ φ_I dS / A, for Froude-Krylov
    for (int h = 0; h < nHd; ++h)
        incidentOnPanels(pb, opt.g, opt.headings[static_cast<std::size_t>(h)], omega,
                         phiIncMean.col(h), sigma.col(nM + h));
    if (!sc.extra.empty())
        sigma.rightCols(m - m0) = scatteringSigma(pb, opt.g, sc.extra);
    const Eigen::MatrixXcd sigP = projectOnCharacters(pb, sigma);

    // Systems per character, stored transposed (row i of the system = column i).
    std::vector<Eigen::MatrixXcd>& lt = ws.lt;
    lt.resize(static_cast<std::size_t>(G));
    for (auto& a : lt)
        resizeHuge(a, nR, nR); // every entry is written below
    Eigen::MatrixXcd& b = ws.b;
    b.resize(nR, G * m); // every row is written by blockTimesSigma
    bem::HugeBuffer<bem::WaveValues>& farStore = ws.farStore;
    // A far pair of representatives (i, j) that takes the centroid rule both ways is evaluated
    // once, in the block of the lower row i, and its (j, i) entry kept for the block of row j.
    // The store holds one kBlockRows² tile per pair of row blocks I < J, row-major by the
    // writing row i (contiguous writes, no two threads sharing a cache line; the reading row j
    // stays within one tile per block I). Tiles live from the start of block I to the end of
    // block J, in slots of a pool reused in between: at most B(n_B − B) + n_B − 1 − B tiles at
    // block B, a quarter of all pairs' storage instead of half (the store was as large as the
    // system matrix). With symmetry this covers the identity element's columns (the
    // representatives) only: the mirrored columns g(j) pair with g(i), whose centroid is the
    // mirror image of x_i only to the symmetry tolerance, so they are evaluated directly to
    // keep the results identical.
    const bool share = !bem::referenceAssembly();
    const int nBlocks = (nR + kBlockRows - 1) / kBlockRows;
    const std::size_t tile = static_cast<std::size_t>(kBlockRows) * kBlockRows;
    std::size_t poolSlots = 0;
    for (int B = 0; B < nBlocks; ++B)
        poolSlots = std::max(poolSlots, static_cast<std::size_t>(B) * (nBlocks - B) +
                                            static_cast<std::size_t>(nBlocks - 1 - B));
    std::vector<int>& slotOf = ws.tileSlot; // tile (I, J) -> pool slot, I·n_B + J
    slotOf.assign(static_cast<std::size_t>(nBlocks) * nBlocks, -1);
    std::vector<int> freeSlots(poolSlots);
    for (std::size_t k = 0; k < poolSlots; ++k)
        freeSlots[k] = static_cast<int>(poolSlots - 1 - k); // popped from the back: 0, 1, ...
    // Index of the pair (row r, column q) of rows r < q in different blocks.
    auto farIndex = [&](int r, int q) {
        const int bi = r / kBlockRows, bj = q / kBlockRows;
        const int slot = slotOf[static_cast<std::size_t>(bi) * nBlocks + bj];
        return static_cast<std::size_t>(slot) * tile +
               static_cast<std::size_t>(r - bi * kBlockRows) * kBlockRows +
               static_cast<std::size_t>(q - bj * kBlockRows);
    };
    if (share)
        farStore.resize(poolSlots * tile);
    RowMatrixXcd& sBlk = ws.sBlk;
    RowMatrixXcd& dBlk = ws.dBlk;
    resizeHuge(sBlk, std::min(kBlockRows, nR), n);
    resizeHuge(dBlk, std::min(kBlockRows, nR), n);
    for (int r0 = 0; r0 < nR; r0 += kBlockRows) {
        fb.checkCancelled();
        const int nb = std::min(kBlockRows, nR - r0);
        const int blk = r0 / kBlockRows;
        if (share)
            for (int bj = blk + 1; bj < nBlocks; ++bj) { // the tiles this block writes
                DAVIT_ASSERT(!freeSlots.empty());
                slotOf[static_cast<std::size_t>(blk) * nBlocks + bj] = freeSlots.back();
                freeSlots.pop_back();
            }
        ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1)
        for (int rr = 0; rr < nb; ++rr)
            errors.run([&] {
                const int r = r0 + rr;
                const int i = pb.sym.panel(r, 0);
                const SolverPanel& pi = pb.panels[static_cast<std::size_t>(i)];
                const Eigen::Vector3d& x = pi.geometry.centroid;
                if (share) {
                    const int blockEnd = r0 + nb;
                    for (int q = 0; q < nR; ++q)
                        for (int g = 0; g < G; ++g) {
                            const int j = pb.sym.panel(q, g);
                            const SolverPanel& pj = pb.panels[static_cast<std::size_t>(j)];
                            bem::WaveValues w;
                            if (g == 0 && (q < r0 || q >= blockEnd) &&
                                bem::waveFarBothWays(pi, pj, kernel)) {
                                if (q < r0)
                                    w = farStore[farIndex(q, r)]; // written by row q
                                else
                                    bem::waveFarPair(pi, pj, kernel, w, farStore[farIndex(r, q)]);
                            } else {
                                w = bem::waveIntegrals(x, pj, kernel);
                            }
                            sBlk(rr, j) = rs.S(r, j) + w.g;
                            dBlk(rr, j) = rs.D(r, j) + w.dgdn;
                        }
                } else {
                    for (int j = 0; j < n; ++j) {
                        const bem::WaveValues w =
                            bem::waveIntegrals(x, pb.panels[static_cast<std::size_t>(j)], kernel);
                        sBlk(rr, j) = rs.S(r, j) + w.g;
                        dBlk(rr, j) = rs.D(r, j) + w.dgdn;
                    }
                }
                const bool lidRow = r >= nRH;
                const bool gapRow = hasGap && pb.orbitIsGap[static_cast<std::size_t>(r)];
                for (int q = 0; q < nR; ++q) {
                    const bool lidCol = q >= nRH;
                    const bool gapCol = hasGap && pb.orbitIsGap[static_cast<std::size_t>(q)];
                    for (int c = 0; c < G; ++c) {
                        cd a = 0.0;
                        for (int g = 0; g < G; ++g) {
                            const int j = pb.sym.panel(q, g);
                            a += double(bem::MirrorSymmetry::character(c, g)) *
                                 (gapCol ? gapFactor * sBlk(rr, j)
                                         : (lidCol ? K * sBlk(rr, j) : dBlk(rr, j)));
                        }
                        cd v = -a;
                        if (q == r)
                            v += gapRow ? 4.0 * kPi : (lidRow ? -4.0 * kPi : 2.0 * kPi);
                        lt[static_cast<std::size_t>(c)](q, r) = v;
                    }
                }
            });
        errors.rethrow("wave influence assembly at ω = " + fmt(omega) + " rad/s");
        if (share)
            for (int bi = 0; bi < blk; ++bi) { // the tiles this block has read
                int& slot = slotOf[static_cast<std::size_t>(bi) * nBlocks + blk];
                freeSlots.push_back(slot);
                slot = -1;
            }
        blockTimesSigma(sBlk, 0, nb, nH, sigP, b, r0);
        fb.progress(p0 + 0.8 * (p1 - p0) * double(r0 + nb) / double(nR));
    }
    for (const auto& a : lt)
        if (!a.allFinite())
            throw NumericalError("influence matrix holds NaN or Inf at ω = " + fmt(omega) +
                                 " rad/s");
    if (!b.allFinite())
        throw NumericalError("right-hand side holds NaN or Inf at ω = " + fmt(omega) + " rad/s");
    tm.waveAssembly += now() - t;

    std::vector<Eigen::MatrixXcd> x(static_cast<std::size_t>(G));
    double rcond = 1.0;
    for (int c = 0; c < G; ++c) {
        t = now();
        bem::DenseLu<cd>& lu = ws.lu;
        lu.factorise(std::move(lt[static_cast<std::size_t>(c)]), true);
        rcond = std::min(rcond, lu.reciprocalCondition());
        tm.factorisation += now() - t;
        t = now();
        x[static_cast<std::size_t>(c)] = -b.middleCols(c * m, m);
        lu.solve(x[static_cast<std::size_t>(c)]);
        lt[static_cast<std::size_t>(c)] = lu.release(); // the buffer serves the next frequency
        tm.solves += now() - t;
    }
    t = now();
    out.reciprocalCondition = rcond;
    if (!(rcond > 0.0))
        throw NumericalError("the system is singular at ω = " + fmt(omega) + " rad/s");
    const Eigen::MatrixXcd phi = reconstruct(pb, x, nR);
    if (!phi.allFinite())
        throw NumericalError("solution holds NaN or Inf at ω = " + fmt(omega) + " rad/s");
    if (rcond < acc.worstRcond) {
        acc.worstRcond = rcond;
        acc.worstRcondOmega = omega;
    }
    if (pb.nLid > 0) {
        const double hullMax = phi.topRows(nH).cwiseAbs().maxCoeff();
        const double lidMax = phi.middleRows(nH, pb.nLid).cwiseAbs().maxCoeff();
        if (hullMax > 0)
            acc.maxLidRatio = std::max(acc.maxLidRatio, lidMax / hullMax);
    }

    // Forces: F = −∫ p n dS with p = −iωρφ.
    const Eigen::MatrixXcd phiHull = phi.topRows(nH);
    const Eigen::MatrixXcd f = integrateOverHulls(pb, phiHull);
    out.addedMass = -opt.rho * f.leftCols(nM).real();
    out.damping = opt.rho * omega * f.leftCols(nM).imag();
    out.diffraction = I * omega * opt.rho * f.middleCols(nM, nHd);
    out.scattering.waves = sc.waves;
    out.scattering.potential = scatteringColumnsOf(sc, f);
    out.froudeKrylov = I * omega * opt.rho * integrateOverHulls(pb, phiIncMean);
    // Haskind: F_D,i = −iωρ ∫ φ_i ∂φ_I/∂n dS = iωρ ∫ φ_i σ_D dS.
    Eigen::MatrixXcd haskind = Eigen::MatrixXcd::Zero(nM, nHd);
    for (int p = 0; p < nH; ++p)
        haskind += (phiHull.row(p).leftCols(nM).transpose() * sigma.row(p).segment(nM, nHd)) *
                   pb.panels[static_cast<std::size_t>(p)].geometry.area;
    haskind *= I * omega * opt.rho;

    // Field points: 4πφ(x) = Σ_j (D_j φ_j − S_j σ_j) over the hull panels.
    const int nP = static_cast<int>(fp.x.size());
    if (nP > 0) {
        Eigen::MatrixXcd sF(nP, nH), dF(nP, nH);
        ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1)
        for (int i = 0; i < nP; ++i)
            errors.run([&] {
                for (int j = 0; j < nH; ++j) {
                    const auto w =
                        bem::waveIntegrals(fp.x[static_cast<std::size_t>(i)],
                                           pb.panels[static_cast<std::size_t>(j)], kernel);
                    sF(i, j) = fp.rs(i, j) + w.g;
                    dF(i, j) = fp.rd(i, j) + w.dgdn;
                }
            });
        errors.rethrow("field points at ω = " + fmt(omega) + " rad/s");
        Eigen::MatrixXcd phiF = (dF * phiHull - sF * sigma) / (4.0 * kPi);
        if (hasGap) {
            // Gap lid term −iεK Σ_d S_d φ_d; on the damped surface η = φ_z/(iω) =
            // −(iω/g)(1 − iε)φ.
            const int g0 = pb.nHull + pb.nLid;
            Eigen::MatrixXcd sG(nP, pb.nGap);
#pragma omp parallel for schedule(dynamic, 1)
            for (int i = 0; i < nP; ++i)
                errors.run([&] {
                    for (int d = 0; d < pb.nGap; ++d)
                        sG(i, d) =
                            fp.rs(i, nH + d) +
                            bem::waveIntegrals(fp.x[static_cast<std::size_t>(i)],
                                               pb.panels[static_cast<std::size_t>(g0 + d)], kernel)
                                .g;
                });
            errors.rethrow("field points at ω = " + fmt(omega) + " rad/s");
            phiF += gapFactor * (sG * phi.middleRows(g0, pb.nGap)) / (4.0 * kPi);
            for (int i = 0; i < nP; ++i)
                if (fp.onGap[static_cast<std::size_t>(i)])
                    phiF.row(i) *= cd(1.0, -pb.gapEps);
        }
        out.radiatedElevation = (omega * omega / opt.g) * phiF.leftCols(nM);
        out.diffractedElevation = (-I * omega / opt.g) * phiF.middleCols(nM, nHd);
        out.scattering.fieldPotential = scatteringColumnsOf(sc, phiF);
    } else {
        out.radiatedElevation.resize(0, nM);
        out.diffractedElevation.resize(0, nHd);
        out.scattering.fieldPotential.resize(0, static_cast<Eigen::Index>(sc.waves.size()));
    }
    velocityPoints(pb, opt, omega, kernel, phi.leftCols(m0), sigma.leftCols(m0), out);
    if (!out.scattering.potential.allFinite())
        throw NumericalError("scattering at ω_e = " + fmt(omega) + " rad/s holds NaN or Inf");
    if (!out.addedMass.allFinite() || !out.damping.allFinite() || !out.diffraction.allFinite())
        throw NumericalError("forces hold NaN or Inf at ω = " + fmt(omega) + " rad/s");

    // Identities.
    const double aMax = out.addedMass.cwiseAbs().maxCoeff();
    const double bMax = out.damping.cwiseAbs().maxCoeff();
    if (aMax > 0)
        acc.addedMassAsym =
            std::max(acc.addedMassAsym,
                     (out.addedMass - out.addedMass.transpose()).cwiseAbs().maxCoeff() / aMax);
    if (bMax > 0) {
        acc.dampingAsym = std::max(
            acc.dampingAsym, (out.damping - out.damping.transpose()).cwiseAbs().maxCoeff() / bMax);
        const Eigen::MatrixXd bs = 0.5 * (out.damping + out.damping.transpose());
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(bs, Eigen::EigenvaluesOnly);
        const double emax = es.eigenvalues().cwiseAbs().maxCoeff();
        if (emax > 0)
            acc.dampingMinEig = std::min(acc.dampingMinEig, es.eigenvalues().minCoeff() / emax);
    }
    for (int i = 0; i < nM; ++i)
        for (int h = 0; h < nHd; ++h)
            acc.maxDiffraction(i) =
                std::max(acc.maxDiffraction(i), std::abs(out.diffraction(i, h)));
    acc.haskindDiff.push_back((haskind - out.diffraction).cwiseAbs().cast<cd>());
    tm.solves += now() - t;
    fb.progress(p1);
}

} // namespace

HydroDatabase solveHydro(const std::vector<HydroBody>& bodies, const HydroOptions& options,
                         Feedback& feedback)
{
    const double tStart = now();
    DAVIT_REQUIRE(!bodies.empty(), "no body to solve", "0 bodies", ">= 1",
                  "give at least one mesh");
    DAVIT_REQUIRE(!options.omegas.empty(), "no wave frequency given", "0 frequencies", ">= 1",
                  "give --omega a list or a:b:n");
    for (double w : options.omegas)
        DAVIT_REQUIRE(std::isfinite(w) && w > 0, "wave frequency must be positive",
                      fmt(w) + " rad/s", "> 0", "give positive frequencies in rad/s");
    for (double h : options.headings)
        DAVIT_REQUIRE(std::isfinite(h), "heading must be a finite number", fmt(h), "finite",
                      "give headings in degrees");
    DAVIT_REQUIRE(std::isfinite(options.rho) && options.rho > 0, "water density must be positive",
                  fmt(options.rho) + " kg/m³", "> 0", "use e.g. 1025");
    DAVIT_REQUIRE(std::isfinite(options.g) && options.g > 0, "gravity must be positive",
                  fmt(options.g) + " m/s²", "> 0", "use e.g. 9.80665");
    DAVIT_REQUIRE(!std::isnan(options.depth) && options.depth > 0, "water depth must be positive",
                  fmt(options.depth) + " m", "> 0 m, or infinite (deep water)",
                  "give the depth of the sea floor below the calm waterline, or none for deep "
                  "water");
    DAVIT_REQUIRE(std::isfinite(options.gapDamping) && options.gapDamping >= 0.0 &&
                      options.gapDamping <= 1.0,
                  "gap damping ε out of range", fmt(options.gapDamping), "0 <= ε <= 1",
                  "use 0 (off) or a small value, typically 0.01 to 0.1");
    DAVIT_REQUIRE(std::isfinite(options.gapWidth) && options.gapWidth >= 0.0,
                  "gap lid width limit must be >= 0", fmt(options.gapWidth) + " m", ">= 0",
                  "use 0 for the automatic width");
    DAVIT_REQUIRE(std::isfinite(options.gapPanelSize) && options.gapPanelSize >= 0.0,
                  "gap lid panel size must be >= 0", fmt(options.gapPanelSize) + " m", ">= 0",
                  "use 0 for the automatic size");

    HydroDatabase db;
    db.headings = options.headings;
    db.rho = options.rho;
    db.g = options.g;
    db.depth = options.depth;
    db.lids = options.useLids;
    std::vector<std::string>& warnings = db.checks.warnings;

    Problem pb = buildProblem(bodies, options, warnings);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        HydroBodyInfo info;
        info.name = bodies[b].name;
        info.referencePoint = bodies[b].position;
        info.yaw = bodies[b].yaw;
        for (const auto& sp : pb.panels)
            if (sp.body == static_cast<int>(b))
                ++(sp.lid ? info.nLidPanels : info.nWetPanels);
        db.bodies.push_back(info);
    }
    std::vector<bem::PlacedHull> placed;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        bem::PlacedHull ph;
        ph.name = bodies[b].name;
        ph.wetHull = bodies[b].mesh.select({PanelKind::WetHull});
        ph.wetHull.transform(Eigen::AngleAxisd(bodies[b].yaw, Eigen::Vector3d::UnitZ()).matrix(),
                             bodies[b].position);
        placed.push_back(std::move(ph));
    }
    if (bodies.size() > 1)
        for (auto& w : bem::checkPlacement(placed))
            warnings.push_back(std::move(w));
    if (options.gapDamping > 0.0) {
        if (bodies.size() < 2) {
            warnings.push_back("gap damping needs two or more bodies: ignored");
        } else {
            bem::GapLidOptions go;
            go.maxWidth = options.gapWidth;
            go.panelSize = options.gapPanelSize;
            addGapPanels(pb, bem::gapLidPanels(placed, go, warnings), options.gapDamping);
            if (pb.nGap > 0)
                warnings.push_back("gap damping lid: " + std::to_string(pb.nGap) +
                                   " free-surface panels with ε = " + fmt(options.gapDamping) +
                                   " between the hulls (results include an artificial loss)");
        }
    }
    detectSymmetry(pb, options);
    db.nUnknowns = pb.n();
    db.symmetry = pb.sym.description();
    db.gapDamping = pb.gapEps;
    db.nGapPanels = pb.nGap;
    if (pb.G() > 1)
        warnings.push_back("symmetry: mirror plane(s) " + db.symmetry + " used, " +
                           std::to_string(pb.G()) + " sub-problems of " +
                           std::to_string(pb.nRep()) + " unknowns instead of one of " +
                           std::to_string(pb.n()));

    std::vector<double> omegas = options.omegas;
    std::sort(omegas.begin(), omegas.end());
    omegas.erase(std::unique(omegas.begin(), omegas.end()), omegas.end());
    {
        // Panel size against the shortest wavelength λ = 2πg/ω².
        double size = 0.0;
        for (int p = 0; p < pb.nHull; ++p)
            size = std::max(size, std::sqrt(pb.panels[static_cast<std::size_t>(p)].geometry.area));
        const double wTop = omegas.back();
        const double lambda =
            pb.finiteDepth() ? 2.0 * kPi / propagatingWaveNumber(wTop * wTop / options.g, pb.depth)
                             : 2.0 * kPi * options.g / (wTop * wTop);
        if (size > lambda / 6.0)
            warnings.push_back("largest panel " + fmt(size) +
                               " m exceeds a sixth of the "
                               "shortest wavelength " +
                               fmt(lambda) + " m (ω = " + fmt(omegas.back()) +
                               " rad/s): refine the mesh or lower the "
                               "highest frequency");
    }
    if (pb.finiteDepth()) {
        const double kh = omegas.back() * omegas.back() / options.g * pb.depth;
        if (kh > bem::kMaxTabulatedKh)
            warnings.push_back("depth " + fmt(pb.depth) + " m: at ω > " +
                               fmt(std::sqrt(bem::kMaxTabulatedKh * options.g / pb.depth)) +
                               " rad/s (Kh > 200, wavelength < h/30) the deep-water Green "
                               "function is used (the sea floor no longer matters there unless "
                               "the body nearly touches it)");
    }
    db.fieldPoints = options.fieldPoints;
    for (std::size_t i = 0; i < options.fieldPoints.size(); ++i) {
        const Eigen::Vector3d x(options.fieldPoints[i].x(), options.fieldPoints[i].y(), 0.0);
        DAVIT_REQUIRE(x.allFinite(), "field point " + std::to_string(i + 1) + " is not finite");
        for (const auto& ph : placed)
            if (bem::insideHull(ph.wetHull, x))
                warnings.push_back("field point " + std::to_string(i + 1) + " (" + fmt(x.x()) +
                                   ", " + fmt(x.y()) + ") lies inside the waterplane of body '" +
                                   ph.name + "': its elevation is meaningless");
    }

    db.velocityPoints = options.velocityPoints;
    for (std::size_t i = 0; i < options.velocityPoints.size(); ++i) {
        const Eigen::Vector3d& x = options.velocityPoints[i];
        DAVIT_REQUIRE(x.allFinite(), "velocity point " + std::to_string(i + 1) + " is not finite");
        DAVIT_REQUIRE(x.z() <= 1e-9,
                      "velocity point " + std::to_string(i + 1) +
                          " lies above the calm free surface",
                      "z = " + fmt(x.z()) + " m", "z <= 0", "give points in the water");
        DAVIT_REQUIRE(x.z() >= -options.depth - 1e-9 * (1.0 + options.depth),
                      "velocity point " + std::to_string(i + 1) + " lies below the sea floor",
                      "z = " + fmt(x.z()) + " m", "z >= " + fmt(-options.depth) + " m",
                      "give points in the water");
        for (const auto& ph : placed)
            if (bem::insideHull(ph.wetHull, Eigen::Vector3d(x.x(), x.y(), std::min(x.z(), 0.0))))
                warnings.push_back("velocity point " + std::to_string(i + 1) +
                                   " lies inside body '" + ph.name +
                                   "': its potential and velocity are meaningless");
    }

    const int nF = static_cast<int>(omegas.size());
    const double pRankine = 0.1; // progress share of the frequency-independent work
    feedback.stage("assembling Rankine influence (" + std::to_string(pb.n()) + " unknowns)");
    double t = now();
    RankineStore rs;
    LimitSystems ls;
    DAVIT_REQUIRE(options.computeLimits || options.scatteringWavesZero.empty(),
                  "K = 0 scattering needs the ω -> 0 limit", {}, {},
                  "set computeLimits or give no scatteringWavesZero");
    assembleRankine(pb, options.computeLimits,
                    options.computeLimits ? zeroScatteringSigma(pb, options) : Eigen::MatrixXd(),
                    rs, ls, feedback, 0.0, pRankine);
    const FieldPoints fp = prepareFieldPoints(pb, options.fieldPoints);
    db.timings.rankine = now() - t;
    if (options.computeLimits) {
        t = now();
        try {
            solveZeroFrequency(pb, ls, fp, options, db);
            db.addedMassInfinity =
                -options.rho * integrateOverHulls(pb, solveLimit(pb, ls.ltInf, ls.bInf));
        } catch (const NumericalError& e) {
            warnings.push_back(std::string("added-mass limits not computed: ") + e.what());
            db.addedMassZero.resize(0, 0);
            db.addedMassInfinity.resize(0, 0);
            db.scatteringZero = ScatteringSet{};
            if (!options.scatteringWavesZero.empty())
                throw;
        }
        ls = LimitSystems{};
        db.timings.limits = now() - t;
    }

    FrequencyWorkspace workspace; // buffers reused from one frequency to the next
    Accumulated acc;
    acc.maxDiffraction = Eigen::VectorXd::Zero(pb.nModes());
    std::vector<std::string> failures;
    for (int f = 0; f < nF; ++f) {
        feedback.checkCancelled();
        const double w = omegas[static_cast<std::size_t>(f)];
        feedback.stage("ω = " + fmt(w) + " rad/s (" + std::to_string(f + 1) + " of " +
                       std::to_string(nF) + ")");
        HydroFrequencyResult r;
        r.omega = w;
        const double p0 = pRankine + (1.0 - pRankine) * f / nF;
        const double p1 = pRankine + (1.0 - pRankine) * (f + 1) / nF;
        try {
            solveFrequency(pb, rs, fp, options, w, r, db.timings, acc, feedback, p0, p1, workspace);
        } catch (const NumericalError& e) {
            fillNaN(r, pb.nModes(), static_cast<int>(options.headings.size()),
                    static_cast<int>(options.fieldPoints.size()),
                    static_cast<int>(options.velocityPoints.size()), e.what());
            if (options.scatteringWaves) {
                r.scattering.waves = options.scatteringWaves(w);
                const auto nw = static_cast<Eigen::Index>(r.scattering.waves.size());
                r.scattering.potential =
                    Eigen::MatrixXcd::Constant(pb.nModes(), nw, cd(kNaN, kNaN));
                r.scattering.fieldPotential = Eigen::MatrixXcd::Constant(
                    static_cast<Eigen::Index>(options.fieldPoints.size()), nw, cd(kNaN, kNaN));
            }
            failures.push_back("ω = " + fmt(w) + " rad/s: " + e.what());
            acc.haskindDiff.emplace_back();
        }
        db.frequencies.push_back(std::move(r));
        if (options.onFrequency)
            options.onFrequency(db.frequencies.back()); // e.g. commit to the cache now
        feedback.progress(p1);
    }

    // Identity checks over all frequencies.
    db.checks.addedMassAsymmetry = acc.addedMassAsym;
    db.checks.dampingAsymmetry = acc.dampingAsym;
    db.checks.dampingMinEigenRatio = acc.dampingMinEig;
    double hk = 0.0;
    int hkMode = 0, hkHeading = 0;
    double hkOmega = 0.0;
    // Modes whose diffraction force is round-off (the yaw of a body of revolution, of a square
    // box) are left out: bem::significantModes.
    const std::vector<bool> diffracted = bem::significantModes(acc.maxDiffraction);
    for (std::size_t f = 0; f < acc.haskindDiff.size(); ++f) {
        const auto& d = acc.haskindDiff[f];
        for (int i = 0; i < d.rows(); ++i)
            if (diffracted[static_cast<std::size_t>(i)])
                for (int h = 0; h < d.cols(); ++h)
                    if (std::abs(d(i, h)) / acc.maxDiffraction(i) > hk) {
                        hk = std::abs(d(i, h)) / acc.maxDiffraction(i);
                        hkMode = i;
                        hkHeading = h;
                        hkOmega = omegas[f];
                    }
    }
    db.checks.haskindMaxRelError = hk;
    const double tol = bem::kIdentityWarningTolerance;
    if (hk > tol)
        warnings.push_back(
            "Haskind check: the diffraction force of " + bem::modeName(db, hkMode) +
            " from the radiation potential differs from the direct one by " +
            fmt(100 * hk, "%.1f") + " % of its largest value at ω = " + fmt(hkOmega) +
            " rad/s, heading " +
            fmt(radToDeg(options.headings[static_cast<std::size_t>(hkHeading)]), "%.0f") +
            "° (tolerance " + fmt(100 * tol, "%.0f") +
            " %): the mesh does not resolve the body (open edges, thin parts, panels large "
            "against the wavelength) or an irregular frequency remains");
    double radius = 0.0; // largest horizontal distance of a wet hull point from the origin
    for (int p = 0; p < pb.nHull; ++p)
        for (int c = 0; c < pb.panels[static_cast<std::size_t>(p)].nCorners; ++c)
            radius = std::max(radius, pb.panels[static_cast<std::size_t>(p)]
                                          .corners[static_cast<std::size_t>(c)]
                                          .head<2>()
                                          .norm());
    const bem::EnergyCheck energy =
        bem::energyCheck(db, db.symmetry.find("y = 0") != std::string::npos, radius);
    if (energy.computed && energy.maxRelError > tol)
        warnings.push_back(
            "energy check: the damping of " + bem::modeName(db, energy.mode) +
            " differs from the wave energy its excitation radiates, k/(8πρg c_g)∫|X|²dβ, by " +
            fmt(100 * energy.maxRelError, "%.1f") + " % of its largest value at ω = " +
            fmt(energy.omega) + " rad/s (tolerance " + fmt(100 * tol, "%.0f") +
            " %): the mesh does not resolve the body (open edges, thin parts, panels large "
            "against the wavelength) or an irregular frequency remains");
    if (acc.worstRcond < 1e-10)
        warnings.push_back("ill-conditioned system at ω = " + fmt(acc.worstRcondOmega) +
                           " rad/s (reciprocal condition " + fmt(acc.worstRcond) +
                           "): check the mesh for duplicate panels or irregular frequencies");
    if (acc.maxLidRatio > 0.2)
        warnings.push_back("lid potential reached " + fmt(100 * acc.maxLidRatio, "%.0f") +
                           " % of the hull potential (it is zero for the exact solution): check "
                           "that the lids cover the waterplanes and share their waterline "
                           "vertices");
    if (!failures.empty()) {
        std::string s = std::to_string(failures.size()) + " frequency(ies) failed and hold NaN:";
        for (const auto& f : failures)
            s += " [" + f + "]";
        warnings.push_back(s);
    }
    for (const auto& w : warnings)
        logWarning(w);
    db.timings.nFrequencies = nF;
    db.timings.total = now() - tStart;
    return db;
}

} // namespace davit
