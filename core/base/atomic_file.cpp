#include "base/atomic_file.h"

#include "base/error.h"

#include <atomic>
#include <cerrno>
#include <cstdarg>
#include <cstring>
#include <system_error>
#include <unistd.h>

namespace davit {

namespace {
std::atomic<unsigned> g_counter{0};
}

AtomicFile::AtomicFile(std::filesystem::path target) : m_target(std::move(target))
{
    m_temp = m_target;
    m_temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(g_counter++);
    m_file = std::fopen(m_temp.c_str(), "wb");
    if (!m_file)
        throw FileError(m_target.string(), 0,
                        std::string("cannot create the file (") + std::strerror(errno) + ")",
                        "check that the folder exists and is writable");
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : m_target(std::move(other.m_target)), m_temp(std::move(other.m_temp)), m_file(other.m_file),
      m_committed(other.m_committed)
{
    other.m_file = nullptr;
    other.m_committed = true; // the moved-from object owns nothing
}

AtomicFile::~AtomicFile()
{
    if (m_file)
        std::fclose(m_file);
    if (!m_committed) {
        std::error_code ec;
        std::filesystem::remove(m_temp, ec);
    }
}

void AtomicFile::fail(const std::string& what)
{
    throw FileError(m_target.string(), 0, what + " (" + std::strerror(errno) + ")",
                    "check free disk space and permissions, then run again");
}

void AtomicFile::print(const char* format, ...)
{
    if (!m_file)
        fail("write after close");
    va_list args;
    va_start(args, format);
    const int n = std::vfprintf(m_file, format, args);
    va_end(args);
    if (n < 0)
        fail("cannot write");
}

void AtomicFile::write(const std::string& text)
{
    if (!m_file)
        fail("write after close");
    if (std::fwrite(text.data(), 1, text.size(), m_file) != text.size())
        fail("cannot write");
}

void AtomicFile::close()
{
    if (!m_file)
        return;
    const bool bad = std::ferror(m_file) != 0;
    const int rc = std::fclose(m_file);
    m_file = nullptr;
    if (bad || rc != 0)
        fail("cannot write");
}

void AtomicFile::commit()
{
    close();
    std::error_code ec;
    std::filesystem::rename(m_temp, m_target, ec);
    if (ec)
        throw FileError(m_target.string(), 0,
                        "cannot rename the finished file into place (" + ec.message() + ")",
                        "check permissions of the folder");
    m_committed = true;
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text)
{
    AtomicFile file(path);
    file.write(text);
    file.commit();
}

} // namespace davit
