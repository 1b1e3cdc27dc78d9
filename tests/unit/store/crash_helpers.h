#pragma once
// What the crash tests of core/store share (test_store_crash, test_store_kill): scratch
// folders, the helper process (store_writer_helper, path STORE_HELPER) and the check of a cache
// in any state a killed helper may leave.
#include "store/cache.h"
#include "synthetic_hydro.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace davit::storetest {

namespace fs = std::filesystem;
using namespace davit::store;

/// A fresh scratch folder, removed at the end. inMemory: under /dev/shm (tmpfs) when there is
/// one, for tests that kill hundreds of runs: a killed process loses nothing that it wrote
/// with write(2) (the page cache keeps it), so fsync, which tmpfs makes free, is irrelevant to
/// what they test (a power loss is another matter, and not what they simulate).
struct TempDir {
    fs::path path;
    explicit TempDir(bool inMemory = false)
    {
        static int counter = 0;
        const fs::path shm = "/dev/shm";
        const fs::path root = inMemory && fs::is_directory(shm) && ::access(shm.c_str(), W_OK) == 0
                                  ? shm
                                  : fs::temp_directory_path();
        path = root / ("davit-store-crash-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

/// A running helper process; stdout goes to a file.
struct Helper {
    pid_t pid = -1;
    fs::path out;

    Helper(const std::vector<std::string>& args, const fs::path& outFile) : out(outFile)
    {
        std::vector<std::string> argv = {STORE_HELPER};
        argv.insert(argv.end(), args.begin(), args.end());
        pid = ::fork();
        if (pid == 0) {
            const int fd = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0) {
                ::dup2(fd, STDOUT_FILENO);
                ::close(fd);
            }
            std::vector<char*> cargv;
            for (auto& a : argv)
                cargv.push_back(a.data());
            cargv.push_back(nullptr);
            ::execv(cargv[0], cargv.data());
            ::_exit(127);
        }
    }
    /// Waits; returns the exit code, or -signal when killed.
    int wait()
    {
        int status = 0;
        ::waitpid(pid, &status, 0);
        pid = -1;
        if (WIFSIGNALED(status))
            return -WTERMSIG(status);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1000;
    }
    std::string output() const
    {
        std::ifstream in(out);
        std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        return s;
    }
    ~Helper()
    {
        if (pid > 0) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
        }
    }
};

/// Runs the helper to its end; returns (exit code, stdout).
inline std::pair<int, std::string> runHelper(const std::vector<std::string>& args,
                                             const fs::path& out)
{
    Helper h(args, out);
    const int rc = h.wait();
    return {rc, h.output()};
}

/// Removes a cache file and its side files, then copies `from` (and its side files) to it;
/// an empty `from` leaves no file (the run starts from nothing).
inline void resetTo(const fs::path& file, const fs::path& from)
{
    for (const char* s : {"", "-wal", "-shm", "-journal", ".lock"})
        fs::remove(file.string() + s);
    if (from.empty())
        return;
    fs::copy_file(from, file);
    for (const char* s : {"-wal", "-shm"})
        if (fs::exists(from.string() + s))
            fs::copy_file(from.string() + s, file.string() + s);
}

inline const std::string kKey = "0123456789abcdef-crash-test";

/// What a run of the helper (key kKey, `nFreq` frequencies, `nPoints` field points, --blobs)
/// stores, checked in any state a kill may leave: the file opens without being set aside,
/// check() finds nothing, every stored row, the run data and every blob are bit-identical to
/// what the uninterrupted run stores. `rows` gets the number of stored rows. Returns the first
/// problem, or "" when there is none.
inline std::string verifyStored(const fs::path& file, int nFreq, int nPoints, bool mustBeComplete,
                                std::int64_t& rows)
{
    const HydroDatabase run = syntheticRun(2, 24, nPoints);
    const auto omegas = syntheticOmegas(nFreq);
    auto cache = Cache::open(file);
    if (cache.setAsidePath())
        return "the file was set aside: " + cache.setAsideReason();
    const CheckReport report = cache.check();
    if (!report.ok())
        return "check: " + report.problems.front();
    const auto list = cache.hydroFrequencyList(kKey);
    const auto stored = cache.loadHydroFrequencies(kKey, list);
    rows = static_cast<std::int64_t>(stored.size());
    if (stored.size() != list.size())
        return "only " + std::to_string(stored.size()) + " of " + std::to_string(list.size()) +
               " rows load";
    for (const auto& f : stored) {
        if (std::find(omegas.begin(), omegas.end(), f.omega) == omegas.end())
            return "a row of an unknown frequency " + std::to_string(f.omega);
        if (!sameBits(f, syntheticFrequency(run, f.omega)))
            return "row " + std::to_string(f.omega) + " differs from the uninterrupted run";
    }
    if (const auto db = cache.loadHydroDatabase(kKey)) {
        if (encodeHydroRunData(*db) != encodeHydroRunData(run))
            return "the run data differs from the uninterrupted run";
    } else if (mustBeComplete) {
        return "no run data";
    }
    for (std::size_t i = 0; i < omegas.size(); ++i)
        if (const auto b = cache.loadBlob(kBlobMotion, motionKey(kKey, i))) {
            if (b->data != motionBlob(omegas[i]))
                return "motion blob " + std::to_string(i) + " differs";
        } else if (mustBeComplete) {
            return "motion blob " + std::to_string(i) + " is missing";
        }
    if (const auto p = cache.loadBlob(kBlobPolar, polarKey(kKey))) {
        if (p->data != polarBlob())
            return "the polar blob differs";
    } else if (mustBeComplete) {
        return "the polar blob is missing";
    }
    const auto info = cache.hydroRun(kKey);
    if (mustBeComplete && (!info || !info->complete || rows != nFreq))
        return "the resumed run is not complete (" + std::to_string(rows) + " rows)";
    if (info && info->complete && rows != nFreq)
        return "a run marked complete has " + std::to_string(rows) + " rows";
    return {};
}

/// Parses "reused R computed C\nwrites W\n".
inline bool parseOutput(const std::string& out, int& reused, int& computed, long long& writes)
{
    writes = -1;
    return std::sscanf(out.c_str(), "reused %d computed %d\nwrites %lld", &reused, &computed,
                       &writes) >= 2;
}

} // namespace davit::storetest
