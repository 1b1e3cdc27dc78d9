// Findings of the fuzz targets that are reported to the owners of the readers and not fixed
// yet (fuzz_common.h, KnownFinding; docs/validation.md "Fuzzing and sanitizers" lists them).
#include "fuzz_common.h"

#include <array>
#include <cstdio>
#include <cstring>

namespace davit::fuzz {

namespace {

// core/study/study.cpp studyFromJson and core/motion/vessel.cpp parseVessel catch only
// nlohmann::json::parse_error; a number too large for a double ("1e999") makes the parser throw
// json::out_of_range (id 406), which escapes as a non-davit exception (davit-cli: "internal
// error" instead of "file:line: ..."). Fix: catch nlohmann::json::exception there.
constexpr std::array kKnown{
    KnownFinding{"studyFromJson", "[json.exception.out_of_range.406] number overflow",
                 "study_json_number_overflow.davit"},
    KnownFinding{"parseVessel", "[json.exception.out_of_range.406] number overflow",
                 "vessel_json_number_overflow.json"},
};
std::array<long, kKnown.size()> g_hits{};
std::array<bool, kKnown.size()> g_ran{};

} // namespace

const KnownFinding* matchKnownFinding(const char* reader, const char* what)
{
    for (std::size_t i = 0; i < kKnown.size(); ++i)
        if (std::strcmp(kKnown[i].reader, reader) == 0 && std::strstr(what, kKnown[i].signature)) {
            ++g_hits[i];
            return &kKnown[i];
        }
    return nullptr;
}

void noteReaderRan(const char* reader)
{
    for (std::size_t i = 0; i < kKnown.size(); ++i)
        if (!g_ran[i] && std::strcmp(kKnown[i].reader, reader) == 0)
            g_ran[i] = true;
}

bool reportKnownFindings()
{
    bool ok = true;
    for (std::size_t i = 0; i < kKnown.size(); ++i) {
        if (g_hits[i] > 0) {
            std::fprintf(stderr,
                         "known finding hit %ld times: %s \"%s\" (tests/fuzz/findings/%s)\n",
                         g_hits[i], kKnown[i].reader, kKnown[i].signature, kKnown[i].reproducer);
        } else if (g_ran[i]) {
            std::fprintf(stderr,
                         "known finding no longer occurs: %s \"%s\" (tests/fuzz/findings/%s): "
                         "remove it from tests/fuzz/known_findings.cpp and move the reproducer to "
                         "tests/fuzz/corpus/\n",
                         kKnown[i].reader, kKnown[i].signature, kKnown[i].reproducer);
            ok = false;
        }
    }
    return ok;
}

} // namespace davit::fuzz
