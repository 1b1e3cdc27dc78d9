#pragma once
// The davit::Error family. Every error names the problem, the offending value, the limit it
// broke and what the user can do about it, e.g.
//   "panel 412 has zero area (got 0 m², limit > 1e-12 m²): remove degenerate panels or re-mesh"
// Bad input -> InputError (the CLI exits 1 with the message), a file that cannot be read ->
// FileError (names file and line), a numerical breakdown -> NumericalError, a cancelled run ->
// CancelledError, a broken internal invariant (programmer error) -> InternalError.

#include <stdexcept>
#include <string>

namespace davit {

class Error : public std::runtime_error {
public:
    /// @param problem what is wrong; @param value what was found; @param limit what is allowed;
    /// @param fix what to do. Empty parts are left out of what().
    explicit Error(std::string problem, std::string value = {}, std::string limit = {},
                   std::string fix = {});

    const std::string& problem() const noexcept { return m_problem; }
    const std::string& value() const noexcept { return m_value; }
    const std::string& limit() const noexcept { return m_limit; }
    const std::string& fix() const noexcept { return m_fix; }

    /// "problem (got value, limit limit): fix"
    static std::string compose(const std::string& problem, const std::string& value,
                               const std::string& limit, const std::string& fix);

private:
    std::string m_problem, m_value, m_limit, m_fix;
};

/// Bad input from the user: parameters, study files, meshes.
class InputError : public Error {
public:
    using Error::Error;
};

/// A file that cannot be opened, parsed or written, or holds a bad value. what() starts with
/// "file:line: " (line 0: "file: "), then Error::compose(problem, value, limit, fix).
class FileError : public InputError {
public:
    FileError(std::string path, long line, std::string problem, std::string fix = {});
    FileError(std::string path, long line, std::string problem, std::string value,
              std::string limit, std::string fix);
    const std::string& path() const noexcept { return m_path; }
    long line() const noexcept { return m_line; }

private:
    std::string m_path;
    long m_line = 0;
};

/// A numerical breakdown: singular matrix, NaN/Inf after assembly or solve, no convergence.
class NumericalError : public Error {
public:
    using Error::Error;
};

/// The user cancelled the work through Feedback::cancel().
class CancelledError : public Error {
public:
    CancelledError() : Error("cancelled by the user") {}
};

/// A broken internal invariant (a bug in Davit, not in the input).
class InternalError : public Error {
public:
    using Error::Error;
};

namespace detail {
[[noreturn]] void failAssert(const char* expr, const char* file, int line);
}

} // namespace davit

/// Always-on check of user input: throws davit::InputError(args...) when cond is false.
#define DAVIT_REQUIRE(cond, ...)                                                                   \
    do {                                                                                           \
        if (!(cond))                                                                               \
            throw ::davit::InputError(__VA_ARGS__);                                                \
    } while (false)

/// Debug-only check of an internal invariant: throws davit::InternalError naming file and line.
#ifdef NDEBUG
#define DAVIT_ASSERT(cond) ((void)0)
#else
#define DAVIT_ASSERT(cond)                                                                         \
    ((cond) ? (void)0 : ::davit::detail::failAssert(#cond, __FILE__, __LINE__))
#endif
