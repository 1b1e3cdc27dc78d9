// Fuzz target: the NEMOH mesh reader (readNemoh) on arbitrary bytes (fuzz_mesh.h).
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    davit::fuzz::fuzzMeshReader("readNemoh", &davit::readNemoh, data, size);
    return 0;
}
