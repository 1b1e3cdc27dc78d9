#pragma once
// Test-only SQLite VFS shim for the crash tests of core/store (linked into
// store_writer_helper only, never into Davit). It wraps the default VFS ("unix") and counts every
// call that changes a file SQLite keeps: xWrite, xSync and xTruncate on the main database, its
// write-ahead log and its rollback journal, and xDelete of any file. At call number N
// (1-based) it kills the process with SIGKILL before the call is carried out, or, in torn mode,
// after writing the first half of an xWrite's buffer (a write that the kill interrupts).
// Killing "at call N" for every N from 1 to the total of an uninterrupted run therefore
// interrupts the run at every point where its files change, whatever the machine's speed.

#include <cstdint>

namespace davit::storetest {

struct KillVfsOptions {
    std::int64_t dieAtCall = 0; ///< 0: never
    bool tornWrite = false;     ///< at an xWrite, write half of the buffer before dying
};

/// Registers the shim as SQLite's default VFS (call before opening any database).
void installKillVfs(const KillVfsOptions& options);

/// Calls counted so far.
std::int64_t killVfsCalls();

} // namespace davit::storetest
