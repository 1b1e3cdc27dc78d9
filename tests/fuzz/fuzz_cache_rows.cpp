// Fuzz target: every cache blob decoder of core/store/serialize.h on arbitrary bytes: hydro
// frequency rows (DHF1), hydro run data (DHR1), motion cells (DMC1), stage-2 statistics (DLS1),
// polar grids (DPG1) and sets of them (DPS1). The magic selects the decoder that can accept a
// blob; every decoder sees every input (the others must refuse it with an InputError).
// A blob decoded without an error must re-encode canonically: e1 = encode(decode(blob)) decodes
// again and encode(decode(e1)) == e1 byte for byte (doubles are bit-exact, serialize.h), and
// motion cells must match their grid (decodeMotionCells' contract).
#include "fuzz_common.h"

#include "store/serialize.h"

#include <string>

namespace {

namespace store = davit::store;
const std::string kWhat = "fuzz input";

template <typename Decode, typename Encode>
void roundTrip(const char* name, const store::Bytes& blob, Decode decode, Encode encode)
{
    davit::fuzz::setReader(name);
    store::Bytes first;
    bool decoded = false;
    davit::fuzz::expectDavitErrors([&] {
        const auto value = decode(blob);
        decoded = true;
        first = encode(value);
    });
    if (!decoded)
        return;
    if (first.empty()) {
        davit::fuzz::finding("a decoded blob does not encode again");
        return;
    }
    store::Bytes second;
    try {
        second = encode(decode(first));
    } catch (const std::exception& e) {
        davit::fuzz::finding(std::string("the re-encoded blob is refused: ") + e.what());
        return;
    }
    if (second != first)
        davit::fuzz::finding("encode(decode(blob)) is not canonical");
}

void checkMotionCells(const store::MotionCells& m)
{
    if (m.xi.size() != m.nCells() || m.elevation.size() != m.nCells())
        davit::fuzz::finding("cell count does not match the grid");
    for (const auto& x : m.xi)
        if (x.size() != m.nModes)
            davit::fuzz::finding("a motion vector has the wrong size");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const store::Bytes blob(data, data + size);
    roundTrip(
        "decodeHydroFrequency", blob,
        [](const store::Bytes& b) { return store::decodeHydroFrequency(b, kWhat); },
        [](const davit::HydroFrequencyResult& r) { return store::encodeHydroFrequency(r); });
    roundTrip(
        "decodeHydroRunData", blob,
        [](const store::Bytes& b) {
            davit::HydroDatabase db;
            store::decodeHydroRunData(b, kWhat, db);
            return db;
        },
        [](const davit::HydroDatabase& db) { return store::encodeHydroRunData(db); });
    roundTrip(
        "decodeMotionCells", blob,
        [](const store::Bytes& b) {
            store::MotionCells m = store::decodeMotionCells(b, kWhat);
            checkMotionCells(m);
            return m;
        },
        [](const store::MotionCells& m) { return store::encodeMotionCells(m); });
    roundTrip(
        "decodeLarStatistics", blob,
        [](const store::Bytes& b) { return store::decodeLarStatistics(b, kWhat); },
        [](const davit::LarStatistics& s) { return store::encodeLarStatistics(s); });
    roundTrip(
        "decodePolarGrid", blob,
        [](const store::Bytes& b) { return store::decodePolarGrid(b, kWhat); },
        [](const davit::PolarGrid& g) { return store::encodePolarGrid(g); });
    roundTrip(
        "decodePolarGrids", blob,
        [](const store::Bytes& b) { return store::decodePolarGrids(b, kWhat); },
        [](const std::vector<davit::PolarGrid>& g) { return store::encodePolarGrids(g); });
    return 0;
}
