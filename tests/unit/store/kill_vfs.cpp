#include "kill_vfs.h"

#include <sqlite3.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>

namespace davit::storetest {

namespace {

KillVfsOptions g_options;
std::int64_t g_calls = 0;
sqlite3_vfs* g_real = nullptr;
sqlite3_vfs g_vfs;

/// Our file: the real VFS's file object follows it in the same allocation (szOsFile).
struct ShimFile {
    sqlite3_file base;
    sqlite3_file* real;
    bool counted; ///< main database, WAL or main journal
};

sqlite3_file* real(sqlite3_file* f)
{
    return reinterpret_cast<ShimFile*>(f)->real;
}

/// One counted call; dies when it is the chosen one. A torn write writes half of the buffer
/// first, as a write interrupted by the kill would.
void count(sqlite3_file* realFile, const void* buffer, int amount, sqlite3_int64 offset)
{
    ++g_calls;
    if (g_options.dieAtCall <= 0 || g_calls != g_options.dieAtCall)
        return;
    if (g_options.tornWrite && buffer && amount > 1)
        realFile->pMethods->xWrite(realFile, buffer, amount / 2, offset);
    std::raise(SIGKILL);
    std::abort(); // not reached
}

int shimClose(sqlite3_file* f)
{
    sqlite3_file* r = real(f);
    return r->pMethods ? r->pMethods->xClose(r) : SQLITE_OK;
}
int shimRead(sqlite3_file* f, void* buf, int n, sqlite3_int64 off)
{
    return real(f)->pMethods->xRead(real(f), buf, n, off);
}
int shimWrite(sqlite3_file* f, const void* buf, int n, sqlite3_int64 off)
{
    if (reinterpret_cast<ShimFile*>(f)->counted)
        count(real(f), buf, n, off);
    return real(f)->pMethods->xWrite(real(f), buf, n, off);
}
int shimTruncate(sqlite3_file* f, sqlite3_int64 size)
{
    if (reinterpret_cast<ShimFile*>(f)->counted)
        count(real(f), nullptr, 0, 0);
    return real(f)->pMethods->xTruncate(real(f), size);
}
int shimSync(sqlite3_file* f, int flags)
{
    if (reinterpret_cast<ShimFile*>(f)->counted)
        count(real(f), nullptr, 0, 0);
    return real(f)->pMethods->xSync(real(f), flags);
}
int shimFileSize(sqlite3_file* f, sqlite3_int64* size)
{
    return real(f)->pMethods->xFileSize(real(f), size);
}
int shimLock(sqlite3_file* f, int l)
{
    return real(f)->pMethods->xLock(real(f), l);
}
int shimUnlock(sqlite3_file* f, int l)
{
    return real(f)->pMethods->xUnlock(real(f), l);
}
int shimCheckReservedLock(sqlite3_file* f, int* out)
{
    return real(f)->pMethods->xCheckReservedLock(real(f), out);
}
int shimFileControl(sqlite3_file* f, int op, void* arg)
{
    return real(f)->pMethods->xFileControl(real(f), op, arg);
}
int shimSectorSize(sqlite3_file* f)
{
    return real(f)->pMethods->xSectorSize(real(f));
}
int shimDeviceCharacteristics(sqlite3_file* f)
{
    return real(f)->pMethods->xDeviceCharacteristics(real(f));
}
int shimShmMap(sqlite3_file* f, int page, int size, int extend, void volatile** p)
{
    return real(f)->pMethods->xShmMap(real(f), page, size, extend, p);
}
int shimShmLock(sqlite3_file* f, int offset, int n, int flags)
{
    return real(f)->pMethods->xShmLock(real(f), offset, n, flags);
}
void shimShmBarrier(sqlite3_file* f)
{
    real(f)->pMethods->xShmBarrier(real(f));
}
int shimShmUnmap(sqlite3_file* f, int deleteFlag)
{
    return real(f)->pMethods->xShmUnmap(real(f), deleteFlag);
}
int shimFetch(sqlite3_file* f, sqlite3_int64 off, int n, void** pp)
{
    return real(f)->pMethods->xFetch(real(f), off, n, pp);
}
int shimUnfetch(sqlite3_file* f, sqlite3_int64 off, void* p)
{
    return real(f)->pMethods->xUnfetch(real(f), off, p);
}

const sqlite3_io_methods g_methods = {
    3,
    shimClose,
    shimRead,
    shimWrite,
    shimTruncate,
    shimSync,
    shimFileSize,
    shimLock,
    shimUnlock,
    shimCheckReservedLock,
    shimFileControl,
    shimSectorSize,
    shimDeviceCharacteristics,
    shimShmMap,
    shimShmLock,
    shimShmBarrier,
    shimShmUnmap,
    shimFetch,
    shimUnfetch,
};

int shimOpen(sqlite3_vfs*, sqlite3_filename name, sqlite3_file* file, int flags, int* outFlags)
{
    auto* shim = reinterpret_cast<ShimFile*>(file);
    shim->real = reinterpret_cast<sqlite3_file*>(shim + 1);
    shim->counted =
        (flags & (SQLITE_OPEN_MAIN_DB | SQLITE_OPEN_WAL | SQLITE_OPEN_MAIN_JOURNAL)) != 0;
    shim->base.pMethods = nullptr;
    const int rc = g_real->xOpen(g_real, name, shim->real, flags, outFlags);
    // The unix VFS's io methods are version 3; a file whose real methods are absent (failed
    // open) must not get ours, or SQLite would close it.
    if (shim->real->pMethods) {
        if (shim->real->pMethods->iVersion < 3) {
            std::fprintf(stderr, "kill_vfs: the default VFS's io methods are version %d, need 3\n",
                         shim->real->pMethods->iVersion);
            std::abort();
        }
        shim->base.pMethods = &g_methods;
    }
    return rc;
}

int shimDelete(sqlite3_vfs*, const char* name, int syncDir)
{
    count(nullptr, nullptr, 0, 0);
    return g_real->xDelete(g_real, name, syncDir);
}

} // namespace

void installKillVfs(const KillVfsOptions& options)
{
    g_options = options;
    g_real = sqlite3_vfs_find(nullptr);
    if (!g_real) {
        std::fprintf(stderr, "kill_vfs: no default VFS\n");
        std::abort();
    }
    // Everything but open and delete goes to the real VFS's own functions: the unix VFS's
    // xAccess, xFullPathname, xRandomness, ... do not use their sqlite3_vfs argument.
    g_vfs = *g_real;
    g_vfs.zName = "davit-kill";
    g_vfs.szOsFile = static_cast<int>(sizeof(ShimFile)) + g_real->szOsFile;
    g_vfs.pNext = nullptr;
    g_vfs.xOpen = shimOpen;
    g_vfs.xDelete = shimDelete;
    if (sqlite3_vfs_register(&g_vfs, 1) != SQLITE_OK) {
        std::fprintf(stderr, "kill_vfs: cannot register the VFS\n");
        std::abort();
    }
}

std::int64_t killVfsCalls()
{
    return g_calls;
}

} // namespace davit::storetest
