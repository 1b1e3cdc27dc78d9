// Helper process for the crash, concurrency and CLI tests of core/store.
//
// Writer (default): behaves like a panel-method run that uses the cache: reuses the
// frequencies already stored under KEY, "computes" the missing ones (synthetic_hydro.h), stores
// each in its own transaction (with --blobs also the missing motion blob of every frequency and
// the polar blob at the end; storetest::motionKey, polarKey), and marks the run complete.
//   store_writer_helper CACHE KEY NFREQ [--points P] [--blobs] [--delay-ms D]
//                       [--die-at-write N [--torn]] [--count-writes] [--die-after-rows K]
// --die-at-write N: SIGKILL at the N-th call that changes a file (kill_vfs.h); --torn: after
// writing half of it. --count-writes: print "writes W" (the calls of this run, close included).
// --die-after-rows K: SIGKILL right after the K-th frequency row is committed.
// With --die-at-write or --count-writes the cache's clock is fixed (CacheOptions::now): sqlite
// skips rewriting a page whose new content equals the old, so a last-used time that moves to
// the next second during a run would add a page write and shift every later call.
// Prints "reused R computed C" on success (exit 0); exit 1 with the error otherwise.
//
// Damage (a failing disk, for the regression tests):
//   store_writer_helper damage FILE TEXT SKIP (--flip-bit B | --overwrite N)
// finds the first occurrence of TEXT in FILE and flips bit B of the byte SKIP bytes after its
// start, or overwrites N bytes from there with 0xff; prints the offset.

#include "kill_vfs.h"
#include "store/cache.h"
#include "synthetic_hydro.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

using namespace davit;

namespace {

using storetest::motionBlob;
using storetest::motionKey;
using storetest::polarBlob;

int damage(int argc, char** argv)
{
    if (argc != 7)
        return 2;
    const std::string file = argv[2], text = argv[3];
    const long skip = std::atol(argv[4]);
    std::string bytes;
    {
        std::ifstream in(file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const auto at = bytes.find(text);
    if (at == std::string::npos) {
        std::fprintf(stderr, "damage: '%s' not found in %s\n", text.c_str(), file.c_str());
        return 1;
    }
    const std::size_t offset = at + static_cast<std::size_t>(skip);
    if (!std::strcmp(argv[5], "--flip-bit") && offset < bytes.size()) {
        bytes[offset] = static_cast<char>(bytes[offset] ^ (1 << std::atoi(argv[6])));
    } else if (!std::strcmp(argv[5], "--overwrite")) {
        const auto n = static_cast<std::size_t>(std::atol(argv[6]));
        if (offset + n > bytes.size())
            return 1;
        std::fill_n(bytes.begin() + static_cast<long>(offset), n, '\xff');
    } else {
        return 2;
    }
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::printf("damaged %s at offset %zu\n", file.c_str(), offset);
    return out ? 0 : 1;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc >= 2 && !std::strcmp(argv[1], "damage"))
        return damage(argc, argv);
    if (argc < 4) {
        std::fprintf(stderr,
                     "usage: %s CACHE KEY NFREQ [--points P] [--blobs] [--delay-ms D] "
                     "[--die-at-write N [--torn]] [--count-writes] [--die-after-rows K]\n"
                     "       %s damage FILE TEXT SKIP (--flip-bit B | --overwrite N)\n",
                     argv[0], argv[0]);
        return 2;
    }
    const std::string cachePath = argv[1], key = argv[2];
    const int nFreq = std::atoi(argv[3]);
    int delayMs = 0, nPoints = 20, dieAfterRows = 0;
    bool blobs = false, countWrites = false;
    storetest::KillVfsOptions kill;
    for (int i = 4; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--delay-ms") && i + 1 < argc)
            delayMs = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--points") && i + 1 < argc)
            nPoints = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--blobs"))
            blobs = true;
        else if (!std::strcmp(argv[i], "--die-at-write") && i + 1 < argc)
            kill.dieAtCall = std::atoll(argv[++i]);
        else if (!std::strcmp(argv[i], "--torn"))
            kill.tornWrite = true;
        else if (!std::strcmp(argv[i], "--count-writes"))
            countWrites = true;
        else if (!std::strcmp(argv[i], "--die-after-rows") && i + 1 < argc)
            dieAfterRows = std::atoi(argv[++i]);
    }
    if (kill.dieAtCall > 0 || countWrites)
        storetest::installKillVfs(kill);
    try {
        int reused = 0, computed = 0;
        {
            store::CacheOptions options;
            if (kill.dieAtCall > 0 || countWrites)
                options.now = [] { return std::int64_t(1767225600); }; // 2026-01-01T00:00:00Z
            auto cache = store::Cache::open(cachePath, options);
            const HydroDatabase run = storetest::syntheticRun(2, 24, nPoints);
            cache.beginHydroRun(key, "helper run");
            cache.storeHydroRunData(key, run);
            const auto omegas = storetest::syntheticOmegas(nFreq);
            const auto present = cache.loadHydroFrequencies(key, omegas);
            reused = static_cast<int>(present.size());
            for (std::size_t i = 0; i < omegas.size(); ++i) {
                const double w = omegas[i];
                const bool have = std::any_of(present.begin(), present.end(),
                                              [&](const auto& f) { return f.omega == w; });
                if (!have) {
                    cache.storeHydroFrequency(key, storetest::syntheticFrequency(run, w));
                    ++computed;
                    if (dieAfterRows > 0 && computed == dieAfterRows)
                        std::raise(SIGKILL);
                }
                // The motion result of a frequency follows its row; a run killed between the
                // two finds the row and adds the blob.
                if (blobs && !cache.loadBlob(store::kBlobMotion, motionKey(key, i)))
                    cache.storeBlob(store::kBlobMotion, motionKey(key, i), motionBlob(w), "helper");
                if (delayMs > 0)
                    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
            }
            if (blobs)
                cache.storeBlob(store::kBlobPolar, storetest::polarKey(key), polarBlob(), "helper");
            cache.markHydroRunComplete(key, "{\"helper\": true}");
        } // closing the cache checkpoints the WAL into the file: part of the run
        std::printf("reused %d computed %d\n", reused, computed);
        if (countWrites)
            std::printf("writes %lld\n", static_cast<long long>(storetest::killVfsCalls()));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "store_writer_helper: %s\n", e.what());
        return 1;
    }
}
