#pragma once
// The one way Davit writes a file (issue 18): under a temporary name in the target's folder,
// renamed onto the target only by commit(), so that readers never see a half-written file and
// a failed write leaves the previous file as it was. Destroying an uncommitted AtomicFile
// removes the temporary. Used by every writer: meshes, vessels, studies, hydro files, results,
// time series.
// Errors: FileError naming the target, the system's reason and the fix (the folder must exist:
// nothing here creates folders).

#include <cstdio>
#include <filesystem>
#include <string>

namespace davit {

class AtomicFile {
public:
    /// Creates `<target>.tmp-<pid>-<n>`; throws FileError when it cannot be created.
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    AtomicFile(AtomicFile&& other) noexcept;
    AtomicFile& operator=(AtomicFile&&) = delete;

    std::FILE* stream() { return m_file; }
    /// printf-style write; throws FileError on a write error.
    void print(const char* format, ...) __attribute__((format(printf, 2, 3)));
    void write(const std::string& text);

    /// Flushes and closes the temporary (throws FileError on failure) without renaming.
    void close();
    /// close() if needed, then renames onto the target (throws FileError on failure).
    void commit();

    const std::filesystem::path& target() const { return m_target; }

private:
    void fail(const std::string& what);

    std::filesystem::path m_target;
    std::filesystem::path m_temp;
    std::FILE* m_file = nullptr;
    bool m_committed = false;
};

/// Writes `text` to `path` through an AtomicFile (the folder must exist). Throws FileError.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

} // namespace davit
