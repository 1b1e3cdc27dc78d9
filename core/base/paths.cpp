#include "base/paths.h"

#include "base/error.h"

#include <cstdlib>
#include <system_error>

namespace davit {

namespace fs = std::filesystem;

fs::path resourceDir()
{
    if (const char* env = std::getenv("DAVIT_RESOURCES"); env && *env) {
        if (fs::is_directory(env))
            return fs::path(env);
        throw InputError("DAVIT_RESOURCES points to a folder that does not exist", env, {},
                         "unset DAVIT_RESOURCES or point it to Davit's resources folder");
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "davit";
        if (fs::is_directory(installed / "demo"))
            return installed;
    }
#ifdef DAVIT_SOURCE_RESOURCES
    if (fs::is_directory(DAVIT_SOURCE_RESOURCES))
        return fs::path(DAVIT_SOURCE_RESOURCES);
#endif
    throw InputError("Davit's resources folder was not found", exe.string(), "<prefix>/share/davit",
                     "reinstall Davit or set DAVIT_RESOURCES");
}

fs::path defaultCachePath()
{
    if (const char* env = std::getenv("DAVIT_CACHE"); env && *env)
        return fs::path(env);
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return fs::path(xdg) / "davit" / "cache.sqlite";
    const char* home = std::getenv("HOME");
    return fs::path(home && *home ? home : "/tmp") / ".cache" / "davit" / "cache.sqlite";
}

} // namespace davit
