// Fuzz target: the STL reader, ASCII and binary (readStl) on arbitrary bytes (fuzz_mesh.h).
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    davit::fuzz::fuzzMeshReader("readStl", &davit::readStl, data, size);
    return 0;
}
