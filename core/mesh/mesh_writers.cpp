// The mesh writers of mesh/mesh_io.h (the readers are in mesh_io.cpp).
#include "mesh/mesh_io.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/text.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace fs = std::filesystem;

namespace davit {

namespace {

void appendNumber(std::string& s, double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v == 0.0 ? 0.0 : v);
    s += buf;
}

void appendPoint(std::string& s, const Eigen::Vector3d& p)
{
    appendNumber(s, p.x());
    s += ' ';
    appendNumber(s, p.y());
    s += ' ';
    appendNumber(s, p.z());
}
} // namespace

// ---------------------------------------------------------------------------------------------
void writeGdf(const PanelMesh& mesh, const fs::path& path, double ulen, double gravity)
{
    std::string s;
    s.reserve(static_cast<std::size_t>(mesh.nPanels()) * 300 + 200);
    s += "Davit panel mesh" + (mesh.name.empty() ? std::string() : ": " + mesh.name) + "\n";
    appendNumber(s, ulen);
    s += ' ';
    appendNumber(s, gravity);
    s += "   ULEN GRAV\n0 0   ISX ISY\n" + std::to_string(mesh.nPanels()) + "   NPAN\n";
    for (int i = 0; i < mesh.nPanels(); ++i) {
        const Panel& p = mesh.panel(i);
        for (int k = 0; k < 4; ++k) {
            const int v = p.vertices[static_cast<std::size_t>(std::min(k, p.nVertices() - 1))];
            appendPoint(s, mesh.vertex(v));
            s += '\n';
        }
    }
    writeFileAtomically(path, s);
}

void writeNemoh(const PanelMesh& mesh, const fs::path& path)
{
    std::string s = "2 0\n";
    for (int i = 0; i < mesh.nVertices(); ++i) {
        s += std::to_string(i + 1) + ' ';
        appendPoint(s, mesh.vertex(i));
        s += '\n';
    }
    s += "0 0. 0. 0.\n";
    for (int i = 0; i < mesh.nPanels(); ++i) {
        const Panel& p = mesh.panel(i);
        const int n = p.nVertices();
        for (int k = 0; k < 4; ++k)
            s += std::to_string(p.vertices[static_cast<std::size_t>(k < n ? k : 0)] + 1) +
                 (k < 3 ? " " : "\n");
    }
    s += "0 0 0 0\n";
    writeFileAtomically(path, s);
}

void writeStl(const PanelMesh& mesh, const fs::path& path, bool binary)
{
    std::vector<std::array<int, 3>> tris;
    tris.reserve(static_cast<std::size_t>(mesh.nPanels()) * 2);
    for (const Panel& p : mesh.panels()) {
        tris.push_back({p.vertices[0], p.vertices[1], p.vertices[2]});
        if (p.nVertices() == 4)
            tris.push_back({p.vertices[0], p.vertices[2], p.vertices[3]});
    }
    std::string s;
    if (binary) {
        s.assign(84 + 50 * tris.size(), '\0');
        const std::string head = "Davit binary STL " + mesh.name;
        std::memcpy(s.data(), head.data(), std::min<std::size_t>(80, head.size()));
        const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
        std::memcpy(s.data() + 80, &n, 4);
        char* q = s.data() + 84;
        for (const auto& t : tris) {
            const Eigen::Vector3d a = mesh.vertex(t[0]), b = mesh.vertex(t[1]),
                                  c = mesh.vertex(t[2]);
            Eigen::Vector3d nrm = (b - a).cross(c - a);
            if (nrm.norm() > 0)
                nrm.normalize();
            float v[12];
            for (int k = 0; k < 3; ++k) {
                v[k] = static_cast<float>(nrm[k]);
                v[3 + k] = static_cast<float>(a[k]);
                v[6 + k] = static_cast<float>(b[k]);
                v[9 + k] = static_cast<float>(c[k]);
            }
            std::memcpy(q, v, sizeof v);
            q += 50;
        }
    } else {
        s = "solid davit\n";
        for (const auto& t : tris) {
            const Eigen::Vector3d a = mesh.vertex(t[0]), b = mesh.vertex(t[1]),
                                  c = mesh.vertex(t[2]);
            Eigen::Vector3d nrm = (b - a).cross(c - a);
            if (nrm.norm() > 0)
                nrm.normalize();
            s += "facet normal ";
            appendPoint(s, nrm);
            s += "\n outer loop\n";
            for (const auto* v : {&a, &b, &c}) {
                s += "  vertex ";
                appendPoint(s, *v);
                s += '\n';
            }
            s += " endloop\nendfacet\n";
        }
        s += "endsolid davit\n";
    }
    writeFileAtomically(path, s);
}

void writeMesh(const PanelMesh& mesh, const fs::path& path)
{
    const std::string ext = toLower(path.extension().string());
    if (ext == ".gdf")
        return writeGdf(mesh, path);
    if (ext == ".dat" || ext == ".nemoh")
        return writeNemoh(mesh, path);
    if (ext == ".stl")
        return writeStl(mesh, path, false);
    throw FileError(path.string(), 0, "unknown mesh format '" + ext + "'",
                    "use .gdf (WAMIT), .dat (NEMOH) or .stl");
}
} // namespace davit
