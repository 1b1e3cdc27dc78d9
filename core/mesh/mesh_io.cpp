#include "mesh/mesh_io.h"

#include "base/error.h"
#include "base/input_file.h"
#include "base/text.h"
#include "mesh/mesh_ops.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <unordered_map>

namespace fs = std::filesystem;

namespace davit {

namespace {

std::string readWholeFile(const fs::path& path)
{
    return readInputFile(path, "mesh file", kMeshFileLimit);
}

std::string show(std::string_view tok)
{
    return printable(tok, 24);
}

/// Lines of a text file with 1-based numbers; tokens split on blanks, tabs and commas.
class TextFile {
public:
    TextFile(const fs::path& path) : m_path(path.string()), m_text(readWholeFile(path))
    {
        std::size_t pos = 0;
        while (pos < m_text.size()) {
            std::size_t end = m_text.find('\n', pos);
            if (end == std::string::npos)
                end = m_text.size();
            std::string_view line(m_text.data() + pos, end - pos);
            if (!line.empty() && line.back() == '\r')
                line.remove_suffix(1);
            m_lines.push_back(line);
            pos = end + 1;
        }
    }
    const std::string& path() const { return m_path; }
    std::size_t size() const { return m_text.size(); }
    int nLines() const { return static_cast<int>(m_lines.size()); }
    std::string_view line(int i) const { return m_lines[static_cast<std::size_t>(i)]; }
    [[noreturn]] void fail(int line0, const std::string& problem, const std::string& fix = {}) const
    {
        throw FileError(m_path, line0 + 1, problem, fix);
    }
    void checkText() const
    {
        // A NUL byte or many control characters: binary garbage, not a text mesh.
        for (int i = 0; i < nLines(); ++i)
            for (char c : line(i))
                if (c == '\0' ||
                    (static_cast<unsigned char>(c) < 32 && c != '\t' && c != '\f' && c != '\v'))
                    fail(i, "binary or control characters in a text mesh file",
                         "check that this is a text .gdf/.dat/.stl file");
    }

    static std::vector<std::string_view> tokens(std::string_view s)
    {
        std::vector<std::string_view> t;
        std::size_t i = 0;
        while (i < s.size()) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == ','))
                ++i;
            std::size_t j = i;
            while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != ',')
                ++j;
            if (j > i)
                t.push_back(s.substr(i, j - i));
            i = j;
        }
        return t;
    }

private:
    std::string m_path;
    std::string m_text;
    std::vector<std::string_view> m_lines;
};

/// Parses a number (Fortran D exponents and a leading '+' accepted). False when not a number.
bool parseNumber(std::string_view tok, double& out)
{
    if (tok.empty() || tok.size() > 64)
        return false;
    char buf[72];
    std::size_t n = 0;
    for (char c : tok)
        buf[n++] = (c == 'D' || c == 'd') ? 'e' : c;
    const char* b = buf;
    const char* e = buf + n;
    if (*b == '+')
        ++b;
    auto [ptr, ec] = std::from_chars(b, e, out);
    return ec == std::errc() && ptr == e;
}

double number(const TextFile& f, int line, std::string_view tok, const char* what)
{
    double v = 0;
    if (!parseNumber(tok, v))
        f.fail(line, std::string("expected a number for ") + what + ", found '" + show(tok) + "'",
               "fix or remove the line");
    if (!std::isfinite(v))
        f.fail(line, std::string(what) + " is not finite ('" + show(tok) + "')",
               "replace NaN/Inf by a finite value");
    return v;
}

long integer(const TextFile& f, int line, std::string_view tok, const char* what)
{
    const double v = number(f, line, tok, what);
    if (v != std::floor(v))
        f.fail(line,
               std::string("expected an integer for ") + what + ", found '" + show(tok) + "'");
    if (std::abs(v) > 2e9)
        f.fail(line,
               std::string(what) + " is out of range (got " + show(tok) + ", limit |x| <= 2e9)",
               "fix the number: no mesh holds that many panels or vertices");
    return static_cast<long>(v);
}

int nextNonEmpty(const TextFile& f, int from)
{
    while (from < f.nLines() && TextFile::tokens(f.line(from)).empty())
        ++from;
    return from;
}

/// Builds a panel from up to four corner indices into `verts`, dropping cyclically repeated
/// (bit-identical) corners: the .gdf / NEMOH way of writing a triangle.
Panel makePanel(const std::vector<Eigen::Vector3d>& verts, const int* idx, int n)
{
    int out[4];
    int m = 0;
    for (int k = 0; k < n; ++k) {
        if (m > 0 && (idx[k] == out[m - 1] || verts[static_cast<std::size_t>(idx[k])] ==
                                                  verts[static_cast<std::size_t>(out[m - 1])]))
            continue;
        out[m++] = idx[k];
    }
    if (m > 1 && (out[m - 1] == out[0] || verts[static_cast<std::size_t>(out[m - 1])] ==
                                              verts[static_cast<std::size_t>(out[0])]))
        --m;
    Panel p;
    if (m == 4)
        p.vertices = {out[0], out[1], out[2], out[3]};
    else if (m == 3)
        p.vertices = {out[0], out[1], out[2], -1};
    else // fully degenerate: kept (repeated vertices) so that checks can name it
        p.vertices = {idx[0], idx[1], idx[2], -1};
    return p;
}

/// Appends the mirror images about the plane coordinate `axis` = 0, reversing vertex order.
void mirrorInPlace(std::vector<Eigen::Vector3d>& verts, std::vector<Panel>& panels, int axis)
{
    const int nv = static_cast<int>(verts.size());
    for (int i = 0; i < nv; ++i) {
        Eigen::Vector3d m = verts[static_cast<std::size_t>(i)];
        m[axis] = -m[axis];
        verts.push_back(m);
    }
    const std::size_t np = panels.size();
    for (std::size_t i = 0; i < np; ++i) {
        Panel q = panels[i];
        const int k = q.nVertices();
        std::array<int, 4> v{-1, -1, -1, -1};
        // Reversed, keeping the first vertex first (the mirror layout of mesh/mesh_ops.h).
        for (int j = 0; j < k; ++j)
            v[static_cast<std::size_t>(j)] = q.vertices[static_cast<std::size_t>((k - j) % k)] + nv;
        q.vertices = v;
        panels.push_back(q);
    }
}

/// The coordinates after the load-time transform must be finite, within kMaxMeshCoordinate
/// and the mesh at least kMinMeshExtent across: what is outside is a unit error or a stray
/// vertex, and would overflow or underflow the hydrostatics.
void checkCoordinates(const std::vector<Eigen::Vector3d>& verts, const MeshLoadOptions& o,
                      const std::string& name)
{
    if (verts.empty())
        return;
    const std::string transform =
        o.scale != 1.0 ? " after --scale " + formatNumber(o.scale) : std::string();
    Eigen::Vector3d lo = verts.front(), hi = verts.front();
    for (std::size_t i = 0; i < verts.size(); ++i) {
        const Eigen::Vector3d& v = verts[i];
        const double m = v.cwiseAbs().maxCoeff();
        if (!(m <= kMaxMeshCoordinate))
            throw FileError(name, 0,
                            "vertex " + std::to_string(i + 1) + " lies at (" + formatNumber(v.x()) +
                                ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + ") m" +
                                transform,
                            formatNumber(m) + " m",
                            "|coordinate| <= " + formatNumber(kMaxMeshCoordinate) + " m",
                            "check the file's units (ULEN, --scale) or remove the stray vertex");
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const double extent = (hi - lo).maxCoeff();
    if (!(extent >= kMinMeshExtent))
        throw FileError(name, 0,
                        "the mesh is only " + formatNumber(extent) + " m across" + transform,
                        formatNumber(extent) + " m", ">= " + formatNumber(kMinMeshExtent) + " m",
                        "check the file's units (ULEN, --scale)");
}

PanelMesh finish(std::vector<Eigen::Vector3d> verts, std::vector<Panel> panels,
                 const MeshLoadOptions& o, const fs::path& path)
{
    DAVIT_REQUIRE(std::isfinite(o.scale) && o.scale > 0, "mesh scale factor must be positive",
                  formatNumber(o.scale), "> 0", "give a positive scale (0.001 for mm)");
    DAVIT_REQUIRE(o.translation.allFinite() && o.rotation.allFinite(),
                  "the mesh translation and rotation must be finite", {}, "finite numbers",
                  "give finite numbers");
    for (auto& v : verts)
        v = o.rotation * (o.scale * v) + o.translation;
    checkCoordinates(verts, o, path.string());
    PanelMesh mesh(std::move(verts), std::move(panels));
    mesh.name = path.filename().string();
    if (o.mergeVertices)
        mergeCoincidentVertices(mesh, relativeTolerance(mesh, o.mergeTolerance));
    return mesh;
}

} // namespace

// ---------------------------------------------------------------------------------------------
PanelMesh readGdf(const fs::path& path, const MeshLoadOptions& options, MeshFileInfo* info)
{
    TextFile f(path);
    f.checkText();
    MeshFileInfo fi;
    fi.format = MeshFormat::Gdf;
    if (f.nLines() == 0)
        f.fail(0, "empty file", "a .gdf starts with a title line, ULEN GRAV, ISX ISY, NPAN");
    fi.title = std::string(f.line(0));
    int ln = nextNonEmpty(f, 1);
    if (ln >= f.nLines())
        f.fail(ln, "file ends before the 'ULEN GRAV' line");
    auto t = TextFile::tokens(f.line(ln));
    if (t.size() < 2)
        f.fail(ln, "expected 'ULEN GRAV'", "second line of a .gdf: ULEN GRAV");
    fi.ulen = number(f, ln, t[0], "ULEN");
    fi.gravity = number(f, ln, t[1], "GRAV");
    ln = nextNonEmpty(f, ln + 1);
    if (ln >= f.nLines())
        f.fail(ln, "file ends before the 'ISX ISY' line");
    t = TextFile::tokens(f.line(ln));
    if (t.size() < 2)
        f.fail(ln, "expected 'ISX ISY'", "third line of a .gdf: ISX ISY (0 or 1)");
    const long isx = integer(f, ln, t[0], "ISX"), isy = integer(f, ln, t[1], "ISY");
    if ((isx != 0 && isx != 1) || (isy != 0 && isy != 1))
        f.fail(ln, "ISX and ISY must be 0 or 1 (got " + std::to_string(isx) + " " +
                       std::to_string(isy) + ")");
    fi.symmetricX = isx == 1;
    fi.symmetricY = isy == 1;
    ln = nextNonEmpty(f, ln + 1);
    if (ln >= f.nLines())
        f.fail(ln, "file ends before the NPAN line");
    t = TextFile::tokens(f.line(ln));
    if (t.empty())
        f.fail(ln, "expected NPAN");
    const long npan = integer(f, ln, t[0], "NPAN");
    if (npan < 1)
        f.fail(ln, "NPAN must be at least 1 (got " + std::to_string(npan) + ")");
    // Each panel needs 12 numbers of at least 2 characters each.
    if (static_cast<double>(npan) * 24.0 > static_cast<double>(f.size()) + 24.0)
        f.fail(ln,
               "NPAN = " + std::to_string(npan) + " but the file is only " +
                   std::to_string(f.size()) + " bytes long (at most " +
                   std::to_string(f.size() / 24) + " panels)",
               "correct NPAN to the number of panels listed");
    fi.panelsInFile = static_cast<int>(npan);

    std::vector<Eigen::Vector3d> verts;
    verts.reserve(static_cast<std::size_t>(npan) * 4);
    std::vector<Panel> panels;
    panels.reserve(static_cast<std::size_t>(npan));
    double cur[12];
    int nc = 0;
    int panelLine = -1;
    for (int i = ln + 1; i < f.nLines(); ++i) {
        t = TextFile::tokens(f.line(i));
        for (auto tok : t) {
            if (static_cast<long>(panels.size()) >= npan)
                f.fail(i, "more vertex data than NPAN = " + std::to_string(npan) + " panels",
                       "correct NPAN or remove the extra lines");
            if (nc == 0)
                panelLine = i;
            double v = 0;
            if (!parseNumber(tok, v))
                f.fail(i, "panel " + std::to_string(panels.size() + 1) +
                              ": expected a coordinate, found '" + show(tok) + "'");
            if (!std::isfinite(v))
                f.fail(i, "panel " + std::to_string(panels.size() + 1) +
                              " has a non-finite coordinate ('" + show(tok) + "')");
            cur[nc++] = v;
            if (nc == 12) {
                const int base = static_cast<int>(verts.size());
                for (int k = 0; k < 4; ++k)
                    verts.emplace_back(cur[3 * k], cur[3 * k + 1], cur[3 * k + 2]);
                const int idx[4] = {base, base + 1, base + 2, base + 3};
                panels.push_back(makePanel(verts, idx, 4));
                nc = 0;
            }
        }
    }
    if (static_cast<long>(panels.size()) < npan || nc != 0)
        f.fail(nc != 0 ? panelLine : f.nLines() - 1,
               "file ends inside panel " + std::to_string(panels.size() + 1) +
                   " of NPAN = " + std::to_string(npan) + " (truncated file or wrong NPAN)",
               "each panel needs 4 vertices of 3 coordinates");
    if (options.expandSymmetry) {
        // x first, then y: the result is [A, mirror_y(A)], the exact mirror layout.
        if (fi.symmetricX)
            mirrorInPlace(verts, panels, 0);
        if (fi.symmetricY)
            mirrorInPlace(verts, panels, 1);
    }
    if (info)
        *info = fi;
    return finish(std::move(verts), std::move(panels), options, path);
}

// ---------------------------------------------------------------------------------------------
PanelMesh readNemoh(const fs::path& path, const MeshLoadOptions& options, MeshFileInfo* info)
{
    TextFile f(path);
    f.checkText();
    MeshFileInfo fi;
    fi.format = MeshFormat::Nemoh;
    int ln = nextNonEmpty(f, 0);
    if (ln >= f.nLines())
        f.fail(0, "empty file", "a NEMOH mesh starts with '2 ISYM'");
    auto t = TextFile::tokens(f.line(ln));
    if (t.size() < 2)
        f.fail(ln, "expected '2 ISYM' on the first line of a NEMOH mesh");
    const long two = integer(f, ln, t[0], "the first header value");
    const long isym = integer(f, ln, t[1], "ISYM");
    if (two != 2)
        f.fail(ln, "first header value must be 2 (got " + std::to_string(two) + ")");
    if (isym != 0 && isym != 1)
        f.fail(ln, "ISYM must be 0 or 1 (got " + std::to_string(isym) + ")");
    fi.symmetricY = isym == 1;

    std::vector<Eigen::Vector3d> verts;
    std::unordered_map<long, int> byId;
    bool nodesEnded = false;
    int i = ln + 1;
    for (; i < f.nLines(); ++i) {
        t = TextFile::tokens(f.line(i));
        if (t.empty())
            continue;
        if (t.size() < 4)
            f.fail(i, "node line needs 'id x y z' (found " + std::to_string(t.size()) + " values)");
        const long id = integer(f, i, t[0], "node number");
        const double x = number(f, i, t[1], "x"), y = number(f, i, t[2], "y"),
                     z = number(f, i, t[3], "z");
        if (id == 0) {
            nodesEnded = true;
            ++i;
            break;
        }
        if (!byId.emplace(id, static_cast<int>(verts.size())).second)
            f.fail(i, "node " + std::to_string(id) + " is defined twice");
        verts.emplace_back(x, y, z);
    }
    if (!nodesEnded)
        f.fail(f.nLines() - 1, "file ends inside the node list (no '0 0. 0. 0.' end line)",
               "truncated file?");
    if (verts.empty())
        f.fail(i - 1, "no nodes before the end-of-nodes line");
    std::vector<Panel> panels;
    bool panelsEnded = false;
    for (; i < f.nLines(); ++i) {
        t = TextFile::tokens(f.line(i));
        if (t.empty())
            continue;
        if (t.size() < 4)
            f.fail(i, "panel line needs 4 node numbers (found " + std::to_string(t.size()) + ")");
        long ids[4];
        for (int k = 0; k < 4; ++k)
            ids[k] = integer(f, i, t[static_cast<std::size_t>(k)], "node number");
        if (ids[0] == 0 && ids[1] == 0 && ids[2] == 0 && ids[3] == 0) {
            panelsEnded = true;
            break;
        }
        int idx[4];
        for (int k = 0; k < 4; ++k) {
            auto it = byId.find(ids[k]);
            if (it == byId.end())
                f.fail(i, "panel " + std::to_string(panels.size() + 1) + " refers to node " +
                              std::to_string(ids[k]) + " which is not defined");
            idx[k] = it->second;
        }
        panels.push_back(makePanel(verts, idx, 4));
    }
    (void)panelsEnded; // the closing '0 0 0 0' line is optional in practice
    if (panels.empty())
        f.fail(f.nLines() - 1, "no panels after the node list", "truncated file?");
    fi.panelsInFile = static_cast<int>(panels.size());
    if (options.expandSymmetry && fi.symmetricY)
        mirrorInPlace(verts, panels, 1);
    if (info)
        *info = fi;
    return finish(std::move(verts), std::move(panels), options, path);
}

// ---------------------------------------------------------------------------------------------
namespace {

PanelMesh readStlBinary(const fs::path& path, const std::string& data, const MeshLoadOptions& o,
                        MeshFileInfo& fi)
{
    if (data.size() < 84)
        throw FileError(path.string(), 0,
                        "binary STL shorter than its 84-byte header (" +
                            std::to_string(data.size()) + " bytes)");
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    const std::uint64_t need = 84 + 50ull * n;
    if (need != data.size())
        throw FileError(path.string(), 0,
                        "binary STL header says " + std::to_string(n) + " triangles (" +
                            std::to_string(need) + " bytes) but the file has " +
                            std::to_string(data.size()) + " bytes",
                        "truncated or not an STL file");
    fi.format = MeshFormat::StlBinary;
    fi.panelsInFile = static_cast<int>(n);
    fi.title = show(std::string_view(data.data(), 80));
    std::vector<Eigen::Vector3d> verts(3ull * n);
    std::vector<Panel> panels(n);
    const char* p = data.data() + 84;
    for (std::uint32_t i = 0; i < n; ++i, p += 50) {
        float c[9];
        std::memcpy(c, p + 12, sizeof c);
        for (int k = 0; k < 9; ++k)
            if (!std::isfinite(c[k]))
                throw FileError(path.string(), 0,
                                "triangle " + std::to_string(i + 1) +
                                    " has a non-finite coordinate",
                                "repair or re-export the STL");
        for (int k = 0; k < 3; ++k)
            verts[3ull * i + static_cast<unsigned>(k)] =
                Eigen::Vector3d(c[3 * k], c[3 * k + 1], c[3 * k + 2]);
        const int b = static_cast<int>(3 * i);
        panels[i].vertices = {b, b + 1, b + 2, -1};
    }
    return finish(std::move(verts), std::move(panels), o, path);
}

PanelMesh readStlAscii(const fs::path& path, const MeshLoadOptions& o, MeshFileInfo& fi)
{
    TextFile f(path);
    f.checkText();
    fi.format = MeshFormat::StlAscii;
    std::vector<Eigen::Vector3d> verts;
    std::vector<Panel> panels;
    enum State { Solid, Facet, Loop, Vertex, EndLoop, EndFacet, Done } st = Solid;
    int nvInFacet = 0;
    int facetLine = 0;
    for (int i = 0; i < f.nLines(); ++i) {
        auto t = TextFile::tokens(f.line(i));
        if (t.empty())
            continue;
        const std::string kw = toLower(std::string(t[0]));
        auto expect = [&](const char* what) {
            f.fail(i, std::string("expected '") + what + "', found '" + show(t[0]) + "'" +
                          (panels.empty()
                               ? ""
                               : " (after triangle " + std::to_string(panels.size()) + ")"));
        };
        switch (st) {
        case Solid:
            if (kw != "solid")
                expect("solid");
            fi.title = t.size() > 1 ? std::string(t[1]) : std::string();
            st = Facet;
            break;
        case Facet:
            if (kw == "endsolid") {
                st = Done;
                break;
            }
            if (kw != "facet")
                expect("facet");
            facetLine = i;
            st = Loop;
            break;
        case Loop:
            if (kw != "outer")
                expect("outer loop");
            st = Vertex;
            nvInFacet = 0;
            break;
        case Vertex:
            if (kw == "endloop") {
                if (nvInFacet != 3)
                    f.fail(i, "triangle " + std::to_string(panels.size() + 1) + " has " +
                                  std::to_string(nvInFacet) + " vertices, STL needs 3");
                const int b = static_cast<int>(verts.size()) - 3;
                Panel p;
                p.vertices = {b, b + 1, b + 2, -1};
                panels.push_back(p);
                st = EndFacet;
                break;
            }
            if (kw != "vertex")
                expect("vertex");
            if (t.size() < 4)
                f.fail(i, "vertex needs 3 coordinates");
            if (++nvInFacet > 3)
                f.fail(i, "triangle " + std::to_string(panels.size() + 1) +
                              " has more than 3 vertices");
            verts.emplace_back(number(f, i, t[1], "x"), number(f, i, t[2], "y"),
                               number(f, i, t[3], "z"));
            break;
        case EndLoop:
        case EndFacet:
            if (kw != "endfacet")
                expect("endfacet");
            st = Facet;
            break;
        case Done:
            if (kw == "solid") { // several solids in one file: read them all
                st = Facet;
                break;
            }
            f.fail(i, "text after 'endsolid'");
        }
    }
    if (st != Done)
        f.fail(st == Facet ? f.nLines() - 1 : facetLine,
               "file ends before 'endsolid' (truncated ASCII STL)");
    if (panels.empty())
        f.fail(0, "the STL holds no triangles");
    fi.panelsInFile = static_cast<int>(panels.size());
    return finish(std::move(verts), std::move(panels), o, path);
}

} // namespace

PanelMesh readStl(const fs::path& path, const MeshLoadOptions& options, MeshFileInfo* info)
{
    const std::string data = readWholeFile(path);
    MeshFileInfo fi;
    PanelMesh m;
    bool binary = true;
    if (data.size() >= 84) {
        std::uint32_t n = 0;
        std::memcpy(&n, data.data() + 80, 4);
        binary = 84 + 50ull * n == data.size();
    }
    if (!binary) {
        std::size_t i = 0;
        while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i])))
            ++i;
        binary = toLower(data.substr(i, 5)) != "solid";
    }
    m = binary ? readStlBinary(path, data, options, fi) : readStlAscii(path, options, fi);
    if (info)
        *info = fi;
    return m;
}

PanelMesh readMesh(const fs::path& path, const MeshLoadOptions& options, MeshFileInfo* info)
{
    checkInputFile(path, "mesh file", kMeshFileLimit); // a folder or device before its name
    const std::string ext = toLower(path.extension().string());
    if (ext == ".gdf")
        return readGdf(path, options, info);
    if (ext == ".dat" || ext == ".nemoh")
        return readNemoh(path, options, info);
    if (ext == ".stl" || ext == ".stlb")
        return readStl(path, options, info);
    throw FileError(path.string(), 0, "unknown mesh format '" + ext + "'",
                    "use .gdf (WAMIT), .dat (NEMOH) or .stl");
}

} // namespace davit
