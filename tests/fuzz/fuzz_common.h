#pragma once
// Shared pieces of the fuzz targets (tests/fuzz/fuzz_*.cpp, docs/validation.md "Fuzzing and
// sanitizers"). Each target is one LLVMFuzzerTestOneInput that hands the bytes to a real
// reader. The expected outcome for bad bytes is a davit::Error (InputError, FileError, ...);
// anything else is a finding and ends the process through fuzz::finding() (std::abort, which
// libFuzzer turns into a crash file and the smoke driver into a failed test naming the input;
// known findings, reported and not yet fixed, are only counted):
//   - a crash, a sanitizer report, an exception that is not a davit::Error,
//   - a "successful" result that breaks the reader's documented contract (NaN/Inf in it,
//     indices out of range, a result that its own writer cannot write back).

#include "base/error.h"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace davit::fuzz {

/// The reader under test, named in every finding (set by each target before it calls it).
void setReader(const char* reader);
const char* currentReader();

/// "fuzz finding: <reader>: <what>" on stderr and std::abort(), unless the finding is a known
/// one (below): then it is tallied and finding() returns.
void finding(const std::string& what);

/// A finding that is reported to the owner of the reader and not fixed yet: a finding of one
/// of the `readers` (space-separated) whose message contains `signature` is tallied instead of
/// aborting, so that the smoke tests stay green and fuzzing goes on past it; its minimal
/// reproducer is tests/fuzz/findings/<reproducer>, replayed by every smoke run. With the fix,
/// remove the entry (known_findings.cpp) and move the reproducer to tests/fuzz/corpus/<target>/.
struct KnownFinding {
    const char* readers;
    const char* signature;
    const char* reproducer;
};
/// The entry that matches, or nullptr; counts the hit.
const KnownFinding* matchKnownFinding(const char* reader, const std::string& what);
/// Notes that `reader` ran (setReader calls it), for the stale check of reportKnownFindings.
void noteReaderRan(const char* reader);
/// Prints the hits of each known finding to stderr (the smoke driver calls it at the end, with
/// the file names it replayed). Returns false when a known finding of a reader that ran was
/// never hit although its reproducer was replayed: it is fixed, and its entry is stale.
bool reportKnownFindings(const std::vector<std::string>& replayedFileNames = {});

/// Runs f; a davit::Error is the expected outcome of bad input and is swallowed, any other
/// exception is a finding. Returns true when f returned normally.
template <typename F> bool expectDavitErrors(F&& f)
{
    try {
        f();
        return true;
    } catch (const davit::Error&) {
        return false;
    } catch (const std::exception& e) {
        finding(std::string("threw a non-davit exception: ") + e.what());
    } catch (...) {
        finding("threw something that is not a std::exception");
    }
    return false;
}

/// finding() unless x is finite; `what` names the value.
inline void requireFinite(double x, const std::string& what)
{
    if (!std::isfinite(x))
        finding(what + " is not finite in a successfully read result");
}
template <typename Derived>
void requireFinite(const Eigen::DenseBase<Derived>& m, const std::string& what)
{
    if (!m.allFinite())
        finding(what + " has a non-finite entry in a successfully read result");
}

/// An anonymous in-memory file (memfd) for readers that only take a path: write() replaces its
/// content and path() is "/proc/self/fd/N", which the readers open like any file.
class MemoryFile {
public:
    MemoryFile();
    ~MemoryFile();
    MemoryFile(const MemoryFile&) = delete;
    MemoryFile& operator=(const MemoryFile&) = delete;

    void write(const std::uint8_t* data, std::size_t size);
    const std::filesystem::path& path() const { return m_path; }

private:
    int m_fd = -1;
    std::filesystem::path m_path;
};

} // namespace davit::fuzz
