// Fuzz target: the WAMIT .gdf reader (readGdf) on arbitrary bytes (fuzz_mesh.h).
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    davit::fuzz::fuzzMeshReader("readGdf", &davit::readGdf, data, size);
    return 0;
}
