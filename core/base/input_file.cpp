#include "base/input_file.h"

#include "base/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace davit {

namespace {

std::string sizeText(std::uintmax_t bytes)
{
    if (bytes >= kMiB)
        return std::to_string(bytes / kMiB) + " MiB";
    return std::to_string(bytes) + " bytes";
}

/// Refuses what is not a regular file of acceptable size.
void checkStat(const struct stat& st, const std::string& path, const std::string& what,
               std::uintmax_t maxBytes)
{
    const char* kind = nullptr;
    if (S_ISDIR(st.st_mode))
        throw FileError(path, 0, "is a folder, not a " + what, "give the path of the file itself");
    if (S_ISFIFO(st.st_mode))
        kind = "a FIFO (named pipe)";
    else if (S_ISCHR(st.st_mode))
        kind = "a character device";
    else if (S_ISBLK(st.st_mode))
        kind = "a block device";
    else if (S_ISSOCK(st.st_mode))
        kind = "a socket";
    else if (!S_ISREG(st.st_mode))
        kind = "not a regular file";
    if (kind)
        throw FileError(path, 0, std::string("is ") + kind + ", not a " + what,
                        "give a regular file (Davit reads no pipes or devices)");
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size > maxBytes)
        throw FileError(path, 0, "the " + what + " is too large", sizeText(size),
                        "at most " + sizeText(maxBytes) + " for a " + what,
                        "check that this is the right file (a " + what + " is far smaller)");
}

[[noreturn]] void failErrno(const std::string& path, const std::string& what, int err)
{
    if (err == ENOENT || err == ENOTDIR)
        throw FileError(path, 0, "the " + what + " does not exist", "check the path");
    if (err == EACCES || err == EPERM)
        throw FileError(path, 0, "the " + what + " cannot be read (permission denied)",
                        "check the file's permissions");
    throw FileError(path, 0, "the " + what + " cannot be read: " + std::strerror(err),
                    "check the path and the disk");
}

struct Descriptor {
    int fd = -1;
    ~Descriptor()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

} // namespace

void checkInputFile(const std::filesystem::path& path, const std::string& what,
                    std::uintmax_t maxBytes)
{
    const std::string p = path.string();
    if (p.empty())
        throw FileError("(empty path)", 0, "no " + what + " given", "give a file name");
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0)
        failErrno(p, what, errno);
    checkStat(st, p, what, maxBytes);
}

std::string readInputFile(const std::filesystem::path& path, const std::string& what,
                          std::uintmax_t maxBytes)
{
    checkInputFile(path, what, maxBytes);
    const std::string p = path.string();
    struct stat st {};
    Descriptor d;
    d.fd = ::open(p.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (d.fd < 0)
        failErrno(p, what, errno);
    if (::fstat(d.fd, &st) != 0)
        failErrno(p, what, errno);
    checkStat(st, p, what, maxBytes); // the path may have changed since stat()
    std::string data;
    data.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (true) {
        if (got == data.size()) {
            if (data.size() > maxBytes)
                break;
            data.resize(std::min<std::uintmax_t>(maxBytes + 1, data.size() + 65536));
        }
        const ssize_t n = ::read(d.fd, data.data() + got, data.size() - got);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            failErrno(p, what, errno);
        }
        if (n == 0)
            break;
        got += static_cast<std::size_t>(n);
    }
    if (got > maxBytes)
        throw FileError(p, 0, "the " + what + " grew beyond the size limit while being read",
                        sizeText(got), "at most " + sizeText(maxBytes) + " for a " + what,
                        "read it again when it is complete");
    data.resize(got);
    return data;
}

} // namespace davit
