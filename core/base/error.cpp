#include "base/error.h"

namespace davit {

std::string Error::compose(const std::string& problem, const std::string& value,
                           const std::string& limit, const std::string& fix)
{
    std::string s = problem;
    if (!value.empty() || !limit.empty()) {
        s += " (";
        if (!value.empty())
            s += "got " + value;
        if (!value.empty() && !limit.empty())
            s += ", ";
        if (!limit.empty())
            s += "limit " + limit;
        s += ")";
    }
    if (!fix.empty())
        s += ": " + fix;
    return s;
}

Error::Error(std::string problem, std::string value, std::string limit, std::string fix)
    : std::runtime_error(compose(problem, value, limit, fix)), m_problem(std::move(problem)),
      m_value(std::move(value)), m_limit(std::move(limit)), m_fix(std::move(fix))
{
}

static std::string fileLocation(const std::string& path, long line)
{
    return line > 0 ? path + ":" + std::to_string(line) + ": " : path + ": ";
}

FileError::FileError(std::string path, long line, std::string problem, std::string fix)
    : InputError(fileLocation(path, line) + problem, {}, {}, std::move(fix)),
      m_path(std::move(path)), m_line(line)
{
}

FileError::FileError(std::string path, long line, std::string problem, std::string value,
                     std::string limit, std::string fix)
    : InputError(fileLocation(path, line) + problem, std::move(value), std::move(limit),
                 std::move(fix)),
      m_path(std::move(path)), m_line(line)
{
}

namespace detail {
void failAssert(const char* expr, const char* file, int line)
{
    throw InternalError(std::string("internal check failed: ") + expr + " at " + file + ":" +
                            std::to_string(line),
                        {}, {}, "please report this as a bug in Davit");
}
} // namespace detail

} // namespace davit
