// Standalone driver of a fuzz target for builds without libFuzzer (the smoke tests of
// `make test`, CTest label unit): runs LLVMFuzzerTestOneInput over every seed file, then over a
// fixed number of deterministic mutations of the seeds. Deterministic: a fixed-seed
// xorshift PRNG (no <random> distributions, whose output differs between standard libraries),
// seeds sorted by path, no clock.
//
//   fuzz_<reader> [--mutations N] [--seed S] [--max-len L] PATH...    (N = 0, S = 1 by default)
// PATH is a seed file or a folder (its regular files, recursively). Exit 0 when every input
// was handled; on a finding (abort, crash) the signal handler names the input and writes it
// to ./fuzz-smoke-crash-<target>.bin so it can be replayed (`fuzz_<reader> FILE`).
//
// Mutations (1 to 4 per input, each chosen by the PRNG): bit flip, byte insertion, deletion of
// a range, truncation, duplication of a range, splice of two seeds, replacement of a numeric
// token by an extreme one (1e999, -1, nan, 2147483648, ...), overwrite of 4 or 8 bytes with an
// extreme integer (0, -1, 2^31, 2^32-1, ...).
#include "fuzz_common.h"

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using Input = std::vector<std::uint8_t>;

// ---- the current input, for the crash handler -----------------------------------------------

char g_description[512] = "";
char g_crashFile[512] = "fuzz-smoke-crash.bin";
const Input* g_current = nullptr;

void writeAll(int fd, const void* data, std::size_t size)
{
    const auto* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n <= 0)
            return;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
}

extern "C" void onCrash(int sig)
{
    // Only async-signal-safe calls (write, open, close, _exit).
    const char head[] = "fuzz smoke: the target failed on ";
    writeAll(2, head, sizeof head - 1);
    writeAll(2, g_description, std::strlen(g_description));
    const char tail[] = "; input written to ";
    writeAll(2, tail, sizeof tail - 1);
    writeAll(2, g_crashFile, std::strlen(g_crashFile));
    writeAll(2, "\n", 1);
    if (g_current) {
        const int fd = ::open(g_crashFile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            writeAll(fd, g_current->data(), g_current->size());
            ::close(fd);
        }
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

// ---- deterministic PRNG ---------------------------------------------------------------------

class Prng {
public:
    explicit Prng(std::uint64_t seed) : m_state(seed ? seed : 0x9E3779B97F4A7C15ull) {}
    std::uint64_t next()
    {
        // xorshift64* (Vigna 2016, "An experimental exploration of Marsaglia's xorshift
        // generators, scrambled").
        m_state ^= m_state >> 12;
        m_state ^= m_state << 25;
        m_state ^= m_state >> 27;
        return m_state * 0x2545F4914F6CDD1Dull;
    }
    /// Uniform enough in [0, n) for n > 0 (modulo bias is irrelevant here).
    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }

private:
    std::uint64_t m_state;
};

// ---- mutations ------------------------------------------------------------------------------

// Replacements of a numeric token: extremes, non-numbers, other JSON types.
const char* const kNumbers[] = {
    "1e999", "-1e999",     "1e300",       "-1e300",     "-1",
    "0",     "-0",         "nan",         "inf",        "1e-320",
    "1e308", "2147483648", "-2147483649", "4294967296", "99999999999999999999",
    "0x10",  "1.5",        "1e",          "--1",        "",
    "7",     "\"1\"",      "null",        "true",       "[]",
    "{}",    "[1, 2]"};
const std::uint64_t kIntegers[] = {0,
                                   1,
                                   0x7F,
                                   0x80,
                                   0xFF,
                                   0x7FFF,
                                   0xFFFF,
                                   0x7FFFFFFF,
                                   0x80000000,
                                   0xFFFFFFFF,
                                   0x100000000,
                                   0x7FFFFFFFFFFFFFFF,
                                   ~0ull,
                                   0x7FF8000000000000 /* NaN */,
                                   0x7FF0000000000000 /* +Inf */};

bool isNumberChar(std::uint8_t c)
{
    return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
}

void replaceNumber(Input& in, Prng& rng)
{
    // Find the first digit at or after a random position, then the whole token around it.
    if (in.empty())
        return;
    std::size_t at = rng.below(in.size());
    while (at < in.size() && !(in[at] >= '0' && in[at] <= '9'))
        ++at;
    if (at == in.size())
        return;
    std::size_t begin = at, end = at;
    while (begin > 0 && isNumberChar(in[begin - 1]))
        --begin;
    while (end < in.size() && isNumberChar(in[end]))
        ++end;
    const char* token = kNumbers[rng.below(std::size(kNumbers))];
    in.erase(in.begin() + static_cast<std::ptrdiff_t>(begin),
             in.begin() + static_cast<std::ptrdiff_t>(end));
    in.insert(in.begin() + static_cast<std::ptrdiff_t>(begin), token, token + std::strlen(token));
}

void overwriteInteger(Input& in, Prng& rng)
{
    const std::size_t width = rng.below(2) ? 8 : 4;
    if (in.size() < width)
        return;
    const std::uint64_t v = kIntegers[rng.below(std::size(kIntegers))];
    const std::size_t at = rng.below(in.size() - width + 1);
    for (std::size_t i = 0; i < width; ++i)
        in[at + i] = static_cast<std::uint8_t>(v >> (8 * i)); // little-endian, as the blobs
}

void mutateOnce(Input& in, const std::vector<Input>& seeds, Prng& rng, std::size_t maxLen)
{
    switch (rng.below(8)) {
    case 0: // bit flip
        if (!in.empty())
            in[rng.below(in.size())] ^= static_cast<std::uint8_t>(1u << rng.below(8));
        break;
    case 1: // byte insertion
        if (in.size() < maxLen)
            in.insert(in.begin() + static_cast<std::ptrdiff_t>(rng.below(in.size() + 1)),
                      static_cast<std::uint8_t>(rng.below(256)));
        break;
    case 2: { // deletion of a range
        if (in.empty())
            break;
        const std::size_t at = rng.below(in.size());
        const std::size_t n = 1 + rng.below(std::min<std::size_t>(in.size() - at, 64));
        in.erase(in.begin() + static_cast<std::ptrdiff_t>(at),
                 in.begin() + static_cast<std::ptrdiff_t>(at + n));
        break;
    }
    case 3: // truncation
        in.resize(rng.below(in.size() + 1));
        break;
    case 4: { // duplication of a range
        if (in.empty() || in.size() >= maxLen)
            break;
        const std::size_t at = rng.below(in.size());
        const std::size_t n = 1 + rng.below(std::min<std::size_t>(in.size() - at, 256));
        const Input chunk(in.begin() + static_cast<std::ptrdiff_t>(at),
                          in.begin() + static_cast<std::ptrdiff_t>(at + n));
        in.insert(in.begin() + static_cast<std::ptrdiff_t>(rng.below(in.size() + 1)), chunk.begin(),
                  chunk.end());
        break;
    }
    case 5: { // splice: a head of this input and a tail of another seed
        const Input& other = seeds[rng.below(seeds.size())];
        const std::size_t head = rng.below(in.size() + 1);
        const std::size_t from = rng.below(other.size() + 1);
        in.resize(head);
        in.insert(in.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
        break;
    }
    case 6: replaceNumber(in, rng); break;
    default: overwriteInteger(in, rng); break;
    }
    if (in.size() > maxLen)
        in.resize(maxLen);
}

// ---- seeds ----------------------------------------------------------------------------------

Input readFile(const fs::path& path)
{
    std::ifstream f(path, std::ios::binary);
    return Input(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::vector<fs::path> seedFiles(const std::vector<std::string>& args)
{
    std::vector<fs::path> files;
    for (const auto& a : args) {
        if (fs::is_directory(a)) {
            for (const auto& e : fs::recursive_directory_iterator(a))
                if (e.is_regular_file() && e.path().filename().string()[0] != '.')
                    files.push_back(e.path());
        } else if (fs::is_regular_file(a)) {
            files.emplace_back(a);
        } else {
            std::fprintf(stderr, "fuzz smoke: no such seed file or folder: %s\n", a.c_str());
            std::exit(2);
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

void run(const Input& in, const std::string& description)
{
    std::snprintf(g_description, sizeof g_description, "%s (%zu bytes)", description.c_str(),
                  in.size());
    g_current = &in;
    LLVMFuzzerTestOneInput(in.data(), in.size());
    g_current = nullptr;
}

} // namespace

int main(int argc, char** argv)
{
    std::size_t mutations = 0, maxLen = 1 << 16;
    std::uint64_t seed = 1;
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--mutations" && i + 1 < argc)
            mutations = std::strtoull(argv[++i], nullptr, 10);
        else if (a == "--seed" && i + 1 < argc)
            seed = std::strtoull(argv[++i], nullptr, 10);
        else if (a == "--max-len" && i + 1 < argc)
            maxLen = std::strtoull(argv[++i], nullptr, 10);
        else
            paths.push_back(a);
    }
    const std::string target = fs::path(argv[0]).filename().string();
    std::snprintf(g_crashFile, sizeof g_crashFile, "fuzz-smoke-crash-%s.bin", target.c_str());
    for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL})
        std::signal(sig, onCrash);

    const std::vector<fs::path> files = seedFiles(paths);
    if (files.empty()) {
        std::fprintf(stderr, "fuzz smoke: no seed files given\n");
        return 2;
    }
    std::vector<Input> seeds;
    for (const auto& f : files) {
        seeds.push_back(readFile(f));
        run(seeds.back(), "seed " + f.string());
    }
    Prng rng(seed);
    for (std::size_t m = 0; m < mutations; ++m) {
        const std::size_t s = rng.below(seeds.size());
        Input in = seeds[s];
        const std::size_t n = 1 + rng.below(4);
        for (std::size_t k = 0; k < n; ++k)
            mutateOnce(in, seeds, rng, maxLen);
        run(in, "mutation " + std::to_string(m) + " (seed " + std::to_string(seed) + ") of " +
                    files[s].string());
    }
    std::vector<std::string> names;
    for (const auto& f : files)
        names.push_back(f.filename().string());
    if (!davit::fuzz::reportKnownFindings(names))
        return 1;
    std::printf("fuzz smoke %s: %zu seeds and %zu mutations (seed %llu) handled\n", target.c_str(),
                files.size(), mutations, static_cast<unsigned long long>(seed));
    return 0;
}
