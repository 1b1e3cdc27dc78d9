#pragma once
// The mesh-reader fuzz targets (fuzz_gdf, fuzz_nemoh, fuzz_stl): the bytes go into a memory
// file and through the reader with its default options (symmetry expanded, vertices merged).
// A mesh read without an error must honour mesh/mesh_io.h and mesh/panel_mesh.h: finite
// vertices, every panel's vertex indices in range (3 or 4 distinct slots), finite panel
// geometry (area, centroid, normal) and info.panelsInFile >= 0.

#include "fuzz_common.h"

#include "mesh/mesh_io.h"

#include <string>

namespace davit::fuzz {

inline void checkMesh(const PanelMesh& mesh, const MeshFileInfo& info)
{
    const int nv = mesh.nVertices();
    for (int i = 0; i < nv; ++i)
        requireFinite(mesh.vertex(i), "vertex " + std::to_string(i));
    if (static_cast<int>(mesh.geometry().size()) != mesh.nPanels())
        finding("panel geometry count differs from the panel count");
    for (int p = 0; p < mesh.nPanels(); ++p) {
        const Panel& panel = mesh.panel(p);
        for (int k = 0; k < panel.nVertices(); ++k)
            if (panel.vertices[static_cast<std::size_t>(k)] < 0 ||
                panel.vertices[static_cast<std::size_t>(k)] >= nv)
                finding("panel " + std::to_string(p) + " refers to vertex " +
                        std::to_string(panel.vertices[static_cast<std::size_t>(k)]) + " of " +
                        std::to_string(nv));
        const PanelGeometry& g = mesh.geometry(p);
        const std::string name = "panel " + std::to_string(p);
        requireFinite(g.area, name + " area");
        requireFinite(g.centroid, name + " centroid");
        requireFinite(g.normal, name + " normal");
    }
    if (info.panelsInFile < 0)
        finding("MeshFileInfo::panelsInFile is negative");
}

/// The body of a mesh-reader target: `read` is readGdf, readNemoh or readStl.
template <typename Read>
void fuzzMeshReader(const char* reader, Read read, const std::uint8_t* data, std::size_t size)
{
    static MemoryFile file;
    file.write(data, size);
    setReader(reader);
    expectDavitErrors([&] {
        MeshFileInfo info;
        const PanelMesh mesh = read(file.path(), MeshLoadOptions{}, &info);
        checkMesh(mesh, info);
    });
}

} // namespace davit::fuzz
