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

constexpr std::array kKnown{
    // core/study/study.cpp studyFromJson and core/motion/vessel.cpp parseVessel catch only
    // nlohmann::json::parse_error; a number too large for a double makes the parser throw
    // json::out_of_range (406). Fix: catch nlohmann::json::exception (or out_of_range too).
    KnownFinding{"studyFromJson parseVessel", "[json.exception.out_of_range.406]",
                 "json_number_overflow.json"},
    // core/study/study.cpp studyFromJson: j.value("format", std::string()) and
    // j.value("version", 0) throw json::type_error (302) when the key has another type.
    KnownFinding{"studyFromJson", "[json.exception.type_error.302]",
                 "study_format_not_a_string.davit"},
    // core/study/study.cpp: Study::validate() bounds neither the headings nor placement.yaw_deg.
    // (a) degToRad(1e308) = 1e308 * pi / 180 overflows to inf in studyFromJson and the study is
    // accepted with an infinite heading; (b) a huge finite heading (1e300 deg) is accepted, and
    // studyToJson writes it through rounded(), where y * 1e9 overflows: the value written is
    // null and the study it writes cannot be read again. Fix: bound the angles in validate().
    KnownFinding{"studyFromJson", "is not finite in a successfully read result",
                 "study_heading_overflow.davit"},
    KnownFinding{"studyFromJson", "is refused after studyToJson", "study_heading_huge.davit"},
    // core/store/serialize.cpp decodeMotionCells accepts nModes = 0 (with an empty grid),
    // which encodeMotionCells refuses ("motion results do not match their grid"): the decoder
    // checks less than the encoder guarantees. Fix: require nModes > 0 in the decoder too.
    KnownFinding{"decodeMotionCells", "a decoded blob does not encode again",
                 "motion_cells_zero_modes.bin"},
    // core/mesh/mesh_io.cpp readGdf, readNemoh, readStl (ASCII): finite but huge coordinates
    // (1e300 m) are accepted and the panel geometry overflows (area = inf, normal = NaN). Fix:
    // refuse coordinates beyond a stated limit, or check the geometry in finish().
    KnownFinding{"readGdf", "area is not finite", "mesh_huge_coordinates.gdf"},
    KnownFinding{"readGdf", "normal has a non-finite entry", "mesh_huge_coordinates.gdf"},
    KnownFinding{"readNemoh", "area is not finite", "mesh_huge_coordinates.dat"},
    KnownFinding{"readNemoh", "normal has a non-finite entry", "mesh_huge_coordinates.dat"},
    KnownFinding{"readStl", "area is not finite", "mesh_huge_coordinates.stl"},
    KnownFinding{"readStl", "normal has a non-finite entry", "mesh_huge_coordinates.stl"},
};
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
