#include "store/cache_rows.h"

#include "base/error.h"
#include "store/cache.h"
#include "store/content_hash.h"

#include <charconv>

namespace davit::store::detail {

namespace {

Bytes toBytes(const Sha256::Digest& d)
{
    return Bytes(d.begin(), d.end());
}

} // namespace

Bytes frequencyChecksum(std::string_view key, double omega, bool ok, const Bytes& data)
{
    HashBuilder h("davit-cache/hydro_frequency/v1");
    h.add(key).add(omega).add(ok).addBytes(data.data(), data.size());
    return toBytes(h.digest());
}

Bytes runDataChecksum(std::string_view key, const Bytes& data)
{
    HashBuilder h("davit-cache/hydro_run.run_data/v1");
    h.add(key).addBytes(data.data(), data.size());
    return toBytes(h.digest());
}

Bytes blobChecksum(std::string_view kind, std::string_view key, const Bytes& data)
{
    HashBuilder h("davit-cache/result_blob/v1");
    h.add(kind).add(key).addBytes(data.data(), data.size());
    return toBytes(h.digest());
}

HydroFrequencyResult decodeFrequencyRow(const Bytes& data, double omega, bool ok,
                                        const std::string& what)
{
    HydroFrequencyResult f = decodeHydroFrequency(data, what);
    // The columns are hashed with the payload, so a mismatch means a row written wrongly, not a
    // damaged disk; it is refused all the same.
    if (f.omega != omega || f.ok != ok)
        throw InputError("the cache entry " + what + " does not match its columns",
                         "ω " + std::to_string(f.omega) + ", ok " + std::to_string(f.ok),
                         "ω " + std::to_string(omega) + ", ok " + std::to_string(ok),
                         "run 'davit-cli db check'; the entry is recomputed when it is needed");
    return f;
}

void validateRunDataPayload(const Bytes& data, const std::string& what)
{
    HydroDatabase db;
    decodeHydroRunData(data, what, db);
}

void validateBlobPayload(std::string_view kind, const Bytes& data, const std::string& what)
{
    if (kind == kBlobMotion)
        decodeMotionCells(data, what);
    else if (kind == kBlobStatistics)
        decodeLarStatistics(data, what);
    else if (kind == kBlobPolar)
        decodePolarGrids(data, what);
}

std::string shortKey(std::string_view key)
{
    return std::string(key.substr(0, 12));
}

std::string frequencyRowName(std::string_view key, double omega)
{
    char w[40];
    const auto end = std::to_chars(w, w + sizeof w, omega).ptr; // shortest exact form
    return "hydro row ω = " + std::string(w, end) + " rad/s of run " + shortKey(key);
}

std::string runDataName(std::string_view key)
{
    return "run data of run " + shortKey(key);
}

std::string blobName(std::string_view kind, std::string_view key)
{
    return std::string(kind) + " blob " + shortKey(key);
}

std::filesystem::path sidecar(const std::filesystem::path& path, const char* suffix)
{
    return std::filesystem::path(path.string() + suffix);
}

} // namespace davit::store::detail
