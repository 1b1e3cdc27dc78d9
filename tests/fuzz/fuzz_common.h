#pragma once
// Shared pieces of the fuzz targets (tests/fuzz/fuzz_*.cpp, docs/validation.md "Fuzzing and
// sanitizers"). Each target is one LLVMFuzzerTestOneInput that hands the bytes to a real
// reader. The expected outcome for bad bytes is a davit::Error (InputError, FileError, ...);
// anything else is a finding and ends the process through fuzz::finding() (std::abort, which
// libFuzzer turns into a crash file and the smoke driver into a failed test naming the input):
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

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace davit::fuzz {

/// Prints "fuzz finding: <what>" to stderr and aborts.
[[noreturn]] void finding(const std::string& what);

/// A finding that is reported to the owner of the reader and not fixed yet: an exception of
/// `reader` whose what() contains `signature` counts as a refused input (so that the smoke
/// tests stay green and fuzzing goes on past it) and is tallied; its minimal reproducer is
/// tests/fuzz/findings/<reproducer>. Remove the entry (known_findings.cpp) with the fix and
/// move the reproducer to tests/fuzz/corpus/<target>/.
struct KnownFinding {
    const char* reader;
    const char* signature;
    const char* reproducer;
};
/// The entry that matches, or nullptr; counts the hit. Also notes that `reader` ran.
const KnownFinding* matchKnownFinding(const char* reader, const char* what);
void noteReaderRan(const char* reader);
/// Prints the hits of each known finding to stderr (the smoke driver calls it at the end, after
/// replaying tests/fuzz/findings/). Returns false when a known finding of a reader that ran was
/// never hit: it is fixed, and its entry is stale.
bool reportKnownFindings();

/// Runs f; a davit::Error is the expected outcome of bad input and is swallowed, any other
/// exception is a finding (unless it is a known one). Returns true when f returned normally.
template <typename F> bool expectDavitErrors(const char* reader, F&& f)
{
    noteReaderRan(reader);
    try {
        f();
        return true;
    } catch (const davit::Error&) {
        return false;
    } catch (const std::exception& e) {
        if (matchKnownFinding(reader, e.what()))
            return false;
        finding(std::string(reader) + " threw a non-davit exception: " + e.what());
    } catch (...) {
        finding(std::string(reader) + " threw something that is not a std::exception");
    }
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
