// Findings of the fuzz targets that are reported to the owners of the readers and not fixed
// yet (fuzz_common.h, KnownFinding; docs/validation.md "Fuzzing and sanitizers" lists them with
// the file and function to fix). Each reproducer is in tests/fuzz/findings/.
#include "fuzz_common.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace davit::fuzz {

namespace {

// None open. Fixed so far (reproducers now regression seeds in tests/fuzz/corpus/<target>/;
// docs/validation.md "Findings"): F1 json 1e999 (out_of_range) and F2 format/version type_error
// (base/json_reader.h), F3 unbounded headings and yaw (Study::validate), F4 mesh coordinates of
// 1e300 m (mesh/mesh_io.cpp coordinate limit), F5 decodeMotionCells with nModes = 0. Add an
// entry as {readers, signature, reproducer}.
constexpr std::array<KnownFinding, 0> kKnown{};
std::array<long, kKnown.size()> g_hits{};
std::array<bool, kKnown.size()> g_ran{};

bool listed(std::string_view readers, std::string_view reader)
{
    for (std::size_t at = 0; at <= readers.size();) {
        const std::size_t end = std::min(readers.find(' ', at), readers.size());
        if (readers.substr(at, end - at) == reader)
            return true;
        at = end + 1;
    }
    return false;
}

} // namespace

void noteReaderRan(const char* reader)
{
    for (std::size_t i = 0; i < kKnown.size(); ++i)
        if (!g_ran[i] && listed(kKnown[i].readers, reader))
            g_ran[i] = true;
}

const KnownFinding* matchKnownFinding(const char* reader, const std::string& what)
{
    for (std::size_t i = 0; i < kKnown.size(); ++i)
        if (listed(kKnown[i].readers, reader) && what.find(kKnown[i].signature) != what.npos) {
            ++g_hits[i];
            return &kKnown[i];
        }
    return nullptr;
}

bool reportKnownFindings(const std::vector<std::string>& replayedFileNames)
{
    bool ok = true;
    for (std::size_t i = 0; i < kKnown.size(); ++i) {
        if (g_hits[i] > 0) {
            std::fprintf(stderr,
                         "known finding hit %ld times: %s: \"%s\" (tests/fuzz/findings/%s)\n",
                         g_hits[i], kKnown[i].readers, kKnown[i].signature, kKnown[i].reproducer);
        } else if (g_ran[i] && std::find(replayedFileNames.begin(), replayedFileNames.end(),
                                         kKnown[i].reproducer) != replayedFileNames.end()) {
            std::fprintf(stderr,
                         "known finding no longer occurs: %s: \"%s\" (tests/fuzz/findings/%s): "
                         "remove it from tests/fuzz/known_findings.cpp and move the reproducer to "
                         "tests/fuzz/corpus/\n",
                         kKnown[i].readers, kKnown[i].signature, kKnown[i].reproducer);
            ok = false;
        }
    }
    return ok;
}

} // namespace davit::fuzz
