#include "cli/cli.h"

#include "base/error.h"
#include "base/text.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace davit::cli {

namespace {
std::vector<Command>& registry()
{
    static std::vector<Command> r;
    return r;
}
std::atomic<bool> g_sigint{false};
void onSigint(int)
{
    g_sigint.store(true);
}

/// True when `s` is a number (possibly not finite: "1e999", "inf", "nan").
bool parseDouble(const std::string& s, double& out)
{
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
        return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end && *end == '\0';
}

std::string show(const std::string& s)
{
    return printable(s, 40);
}

void requireFinite(const std::string& what, const std::string& text, double v)
{
    if (!std::isfinite(v))
        throw InputError(what + " is not a finite number", "'" + show(text) + "'",
                         "a finite number (|x| < 1.8e308)", "give an ordinary number");
}
} // namespace

void checkRange(const std::string& what, double value, const Range& r)
{
    const bool ok =
        std::isfinite(value) && (r.lowOpen ? value > r.lo : value >= r.lo) && value <= r.hi;
    if (!ok) {
        const std::string unit = *r.unit ? std::string(" ") + r.unit : std::string();
        throw InputError(what + " is out of range", formatNumber(value) + unit,
                         formatNumber(r.lo) + (r.lowOpen ? " < x <= " : " <= x <= ") +
                             formatNumber(r.hi) + unit,
                         r.fix);
    }
}

void registerCommand(const Command& command)
{
    registry().push_back(command);
}

const std::vector<Command>& commands()
{
    auto& r = registry();
    std::sort(r.begin(), r.end(),
              [](const Command& a, const Command& b) { return std::string(a.name) < b.name; });
    return r;
}

bool Args::flag(const std::string& name)
{
    auto it = std::find(m_tokens.begin(), m_tokens.end(), name);
    if (it == m_tokens.end())
        return false;
    m_tokens.erase(it);
    return true;
}

std::optional<std::string> Args::option(const std::string& name)
{
    auto all = options(name);
    if (all.empty())
        return std::nullopt;
    return all.back();
}

std::vector<std::string> Args::options(const std::string& name)
{
    std::vector<std::string> values;
    for (std::size_t i = 0; i < m_tokens.size();) {
        const std::string& t = m_tokens[i];
        if (t == name) {
            if (i + 1 >= m_tokens.size())
                throw UsageError("option " + name + " needs a value");
            values.push_back(m_tokens[i + 1]);
            m_tokens.erase(m_tokens.begin() + static_cast<long>(i),
                           m_tokens.begin() + static_cast<long>(i) + 2);
        } else if (t.rfind(name + "=", 0) == 0) {
            values.push_back(t.substr(name.size() + 1));
            m_tokens.erase(m_tokens.begin() + static_cast<long>(i));
        } else {
            ++i;
        }
    }
    return values;
}

std::optional<double> Args::number(const std::string& name)
{
    auto v = option(name);
    if (!v)
        return std::nullopt;
    double d = 0;
    if (!parseDouble(*v, d))
        throw UsageError("option " + name + " needs a number, got '" + show(*v) + "'");
    requireFinite("option " + name, *v, d);
    return d;
}

std::optional<double> Args::number(const std::string& name, const Range& range)
{
    const auto v = number(name);
    if (v)
        checkRange("option " + name, *v, range);
    return v;
}

std::vector<std::string> Args::finish() const
{
    for (const auto& t : m_tokens)
        if (t.size() > 1 && t[0] == '-' && !std::isdigit(static_cast<unsigned char>(t[1])) &&
            t[1] != '.')
            throw UsageError("unknown option " + t);
    return m_tokens;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& optionName,
                                    const Range* range)
{
    std::vector<double> out;
    const auto bad = [&](const std::string& why) {
        return UsageError(optionName + " '" + show(text) + "': " + why +
                          " (give a list like 0.5,1.0,1.5 or a range a:b:n)");
    };
    const auto tooMany = [&](const std::string& count) {
        return InputError(optionName + " has too many values", count,
                          "at most " + std::to_string(kMaxListValues),
                          "give fewer values or a coarser range a:b:n");
    };
    const auto take = [&](double v, const std::string& token) {
        requireFinite(optionName + " value", token, v);
        if (range)
            checkRange(optionName + " value", v, *range);
        out.push_back(v);
    };
    if (std::count(text.begin(), text.end(), ':') == 2) {
        const auto p1 = text.find(':'), p2 = text.find(':', p1 + 1);
        double a = 0, b = 0, n = 0;
        if (!parseDouble(text.substr(0, p1), a) ||
            !parseDouble(text.substr(p1 + 1, p2 - p1 - 1), b) ||
            !parseDouble(text.substr(p2 + 1), n) || !(n >= 1) || n != std::floor(n))
            throw bad("not a range of numbers with a whole count n >= 1");
        if (n > static_cast<double>(kMaxListValues))
            throw tooMany(formatNumber(n));
        requireFinite(optionName + " range start", text.substr(0, p1), a);
        requireFinite(optionName + " range end", text.substr(p1 + 1, p2 - p1 - 1), b);
        const int count = static_cast<int>(n);
        for (int i = 0; i < count; ++i)
            take(count == 1 ? a : a + (b - a) * i / (count - 1), text);
        return out;
    }
    if (static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) >= kMaxListValues)
        throw tooMany(std::to_string(std::count(text.begin(), text.end(), ',') + 1));
    std::size_t start = 0;
    while (start <= text.size()) {
        auto end = text.find(',', start);
        if (end == std::string::npos)
            end = text.size();
        const std::string token = text.substr(start, end - start);
        double d = 0;
        if (!parseDouble(token, d))
            throw bad("'" + show(token) + "' is not a number");
        take(d, token);
        start = end + 1;
    }
    return out;
}

bool quietRequested(Args& args)
{
    const bool q = args.flag("--quiet") || args.flag("-q");
    return q || std::getenv("DAVIT_QUIET") != nullptr;
}

namespace {
double monotonicSeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace

TerminalFeedback::TerminalFeedback(bool quiet)
    : m_enabled(!quiet && isatty(STDERR_FILENO)), m_start(monotonicSeconds())
{
    g_sigint.store(false);
    std::signal(SIGINT, onSigint);
}

TerminalFeedback::~TerminalFeedback()
{
    std::signal(SIGINT, SIG_DFL);
    if (m_enabled && m_lastPercent >= 0)
        std::fputs("\n", stderr);
}

void TerminalFeedback::progress(double fraction)
{
    m_fraction = std::clamp(fraction, 0.0, 1.0);
    draw();
}

void TerminalFeedback::stage(std::string_view text)
{
    m_stage = std::string(text);
    m_lastPercent = -2; // force a redraw
    draw();
}

bool TerminalFeedback::isCancelled() const noexcept
{
    return g_sigint.load() || Feedback::isCancelled();
}

void TerminalFeedback::draw()
{
    if (!m_enabled)
        return;
    const int percent = static_cast<int>(m_fraction * 100.0 + 0.5);
    if (percent == m_lastPercent)
        return;
    m_lastPercent = percent;
    constexpr int width = 30;
    const int filled = percent * width / 100;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, ' ');
    // Time left from the average rate so far (shown once 2 % is done).
    char eta[32] = "";
    const double elapsed = monotonicSeconds() - m_start;
    if (m_fraction > 0.02 && m_fraction < 1.0) {
        const int left = static_cast<int>(elapsed * (1.0 - m_fraction) / m_fraction);
        std::snprintf(eta, sizeof eta, " ~%d:%02d left", left / 60, left % 60);
    }
    std::fprintf(stderr, "\r[%s] %3d%%%s %-40.40s", bar.c_str(), percent, eta, m_stage.c_str());
    std::fflush(stderr);
}

} // namespace davit::cli
