#pragma once
// Internal to core/store (used by cache*.cpp only, not part of the public API): the checksums
// that protect every payload of the cache, the names that messages give its rows, and the
// paths of a cache file's side files.
//
// Checksums are SHA-256 digests (store/content_hash.h, HashBuilder) stored as 32-byte BLOBs.
// Each one hashes a domain naming the table and recipe version, the columns that identify the
// row and the payload bytes, so that a damaged identity column (run key, ω, ok flag, blob kind
// or key) is caught like damaged payload bytes.

#include "store/serialize.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace davit::store::detail {

/// Checksum of a hydro_frequency row: run key, ω (rad/s, bits), ok flag and the row's bytes.
Bytes frequencyChecksum(std::string_view key, double omega, bool ok, const Bytes& data);
/// Checksum of hydro_run.run_data: run key and the run data's bytes.
Bytes runDataChecksum(std::string_view key, const Bytes& data);
/// Checksum of a result_blob row: kind, key and the blob's bytes.
Bytes blobChecksum(std::string_view kind, std::string_view key, const Bytes& data);

/// Decodes a frequency row and checks that it matches its ω and ok columns; throws InputError.
HydroFrequencyResult decodeFrequencyRow(const Bytes& data, double omega, bool ok,
                                        const std::string& what);
/// Decodes a payload of a known kind (run data, motion, statistics, polar) and throws
/// InputError when it does not decode; blobs of other kinds are not checked.
void validateRunDataPayload(const Bytes& data, const std::string& what);
void validateBlobPayload(std::string_view kind, const Bytes& data, const std::string& what);

/// The first 12 characters of a key (enough to tell runs apart in a message).
std::string shortKey(std::string_view key);
/// "hydro row ω = 0.5 rad/s of run 0123456789ab" (ω in the shortest form that reads back).
std::string frequencyRowName(std::string_view key, double omega);
/// "run data of run 0123456789ab".
std::string runDataName(std::string_view key);
/// "polar blob 0123456789ab".
std::string blobName(std::string_view kind, std::string_view key);

/// path + suffix ("-wal", "-shm", ".lock", ".corrupt-...").
std::filesystem::path sidecar(const std::filesystem::path& path, const char* suffix);

} // namespace davit::store::detail
