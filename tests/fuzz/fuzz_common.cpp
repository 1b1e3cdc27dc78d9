#include "fuzz_common.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <sys/mman.h>
#include <unistd.h>

namespace davit::fuzz {

namespace {
const char* g_reader = "(no reader)";

#ifdef DAVIT_FUZZ_LIBFUZZER
// libFuzzer ends a bounded run with exit(): print the tally of the known findings then.
const bool g_reportAtExit = [] {
    std::atexit([] { reportKnownFindings(); });
    return true;
}();
#endif

[[noreturn]] void fatal(const std::string& what)
{
    std::fprintf(stderr, "fuzz: %s\n", what.c_str());
    std::abort();
}
} // namespace

void setReader(const char* reader)
{
    g_reader = reader;
    noteReaderRan(reader);
}

const char* currentReader()
{
    return g_reader;
}

void finding(const std::string& what)
{
    if (matchKnownFinding(g_reader, what))
        return;
    std::fprintf(stderr, "fuzz finding: %s: %s\n", g_reader, what.c_str());
    std::fflush(stderr);
    std::abort();
}

MemoryFile::MemoryFile()
{
    m_fd = memfd_create("davit-fuzz-input", MFD_CLOEXEC);
    if (m_fd < 0)
        fatal(std::string("memfd_create failed: ") + std::strerror(errno));
    m_path = "/proc/self/fd/" + std::to_string(m_fd);
}

MemoryFile::~MemoryFile()
{
    if (m_fd >= 0)
        close(m_fd);
}

void MemoryFile::write(const std::uint8_t* data, std::size_t size)
{
    if (ftruncate(m_fd, 0) != 0)
        fatal(std::string("ftruncate of the memory file failed: ") + std::strerror(errno));
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = pwrite(m_fd, data + done, size - done, static_cast<off_t>(done));
        if (n <= 0)
            fatal(std::string("write to the memory file failed: ") + std::strerror(errno));
        done += static_cast<std::size_t>(n);
    }
}

} // namespace davit::fuzz
