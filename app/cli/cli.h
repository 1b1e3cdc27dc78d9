#pragma once
// The davit-cli framework: argument list, command registry, terminal progress.
// Each subcommand lives in its own file app/cli/cmd_<name>.cpp and registers itself with
// DAVIT_CLI_COMMAND. Exit codes: 0 ok, 1 bad input (one line on stderr), 2 usage, 130 cancelled.

#include "base/feedback.h"
#include "base/units.h"

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace davit::cli {

/// Wrong command-line usage: exit code 2 and the command's usage text.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// An allowed interval for a numeric option: lo <= x <= hi (lo < x when lowOpen).
struct Range {
    double lo, hi;
    const char* unit; ///< "m", "rad/s", ... ("" for none)
    const char* fix;  ///< what to give instead
    bool lowOpen = false;
};

// The ranges every command uses for the same quantity (docs/cli.md, "Numbers").
inline const Range kRhoRange{500.0, 2000.0, "kg/m³", "give the water density, 1025 for sea water"};
inline const Range kGravityRange{9.0, 10.5, "m/s²", "give the gravity, 9.80665 m/s²"};
inline const Range kOmegaRange{kOmegaMin, kOmegaMax, "rad/s",
                               "give wave frequencies in rad/s, e.g. 0.2:2.0:19"};
inline const Range kHeadingRange{-720.0, 720.0, "deg",
                                 "give headings in degrees (0 following, 180 head seas)"};
inline const Range kSpeedKnRange{0.0, 60.0, "kn", "give ship speeds in knots"};
inline const Range kLengthRange{0.0, 1e4, "m", "give a positive length in metres", true};
inline const Range kPositionRange{-1e5, 1e5, "m", "give coordinates in metres"};
inline const Range kAngleRange{-90.0, 90.0, "deg", "give the angle in degrees"};
inline const Range kPanelsRange{20.0, 20000.0, "panels",
                                "choose a panel count between 20 and 20000"};
/// Most values a number list may hold (as the {from, to, step} ranges of a study).
inline constexpr std::size_t kMaxListValues = 100000;

/// Throws InputError "<what> is out of range (got v unit, limit lo .. hi unit): fix".
void checkRange(const std::string& what, double value, const Range& range);

/// Command-line tokens after the subcommand name. Options are consumed by name; what is left
/// after all options are taken are the positionals. finish() rejects unknown options.
class Args {
public:
    explicit Args(std::vector<std::string> tokens) : m_tokens(std::move(tokens)) {}

    /// Removes and returns true if the flag (e.g. "--json") is present.
    bool flag(const std::string& name);
    /// Removes "--name VALUE" or "--name=VALUE" and returns VALUE (last occurrence wins).
    std::optional<std::string> option(const std::string& name);
    /// All values of a repeated option, in order.
    std::vector<std::string> options(const std::string& name);
    /// Number-valued option; throws UsageError naming the option when not a number, InputError
    /// when it is not finite ("1e999", "inf", "nan").
    std::optional<double> number(const std::string& name);
    /// As number(), and the value must lie in `range` (InputError naming option, value, range).
    std::optional<double> number(const std::string& name, const Range& range);
    /// Remaining tokens; throws UsageError for a leftover "--option".
    std::vector<std::string> finish() const;
    /// The raw remaining tokens (for commands whose option order matters).
    std::vector<std::string>& tokens() { return m_tokens; }

private:
    std::vector<std::string> m_tokens;
};

/// Parses "1.0,2.0,3.5" or "a:b:n" (n values from a to b inclusive) into numbers: at most
/// kMaxListValues values, each finite and (when given) within `range`. Syntax errors are
/// UsageErrors, values out of range or too many values InputErrors.
std::vector<double> parseNumberList(const std::string& text, const std::string& optionName,
                                    const Range* range = nullptr);

using CommandFn = int (*)(Args& args);

struct Command {
    const char* name;
    const char* summary; ///< one line for --help
    const char* usage;   ///< full usage text for "davit-cli NAME --help"
    CommandFn run;
};

void registerCommand(const Command& command);
const std::vector<Command>& commands();

struct Registrar {
    explicit Registrar(const Command& c) { registerCommand(c); }
};

/// Progress bar on stderr when it is a terminal; silent when piped or with --quiet.
/// SIGINT (Ctrl-C) cancels it.
class TerminalFeedback final : public Feedback {
public:
    explicit TerminalFeedback(bool quiet = false);
    ~TerminalFeedback() override;
    void progress(double fraction) override;
    void stage(std::string_view text) override;
    bool isCancelled() const noexcept override;

private:
    void draw();
    bool m_enabled;
    double m_fraction = 0.0;
    std::string m_stage;
    int m_lastPercent = -1;
    double m_start = 0.0; ///< monotonic seconds at construction (for the time-left estimate)
};

/// Whether --quiet was given or the environment asks for quiet output.
bool quietRequested(Args& args);

} // namespace davit::cli

#define DAVIT_CLI_CONCAT2(a, b) a##b
#define DAVIT_CLI_CONCAT(a, b) DAVIT_CLI_CONCAT2(a, b)
/// DAVIT_CLI_COMMAND({"mesh", "summary", "usage", &runMesh});
#define DAVIT_CLI_COMMAND(...)                                                                     \
    static const ::davit::cli::Registrar DAVIT_CLI_CONCAT(davitCliRegistrar_, __LINE__)            \
    {                                                                                              \
        ::davit::cli::Command __VA_ARGS__                                                          \
    }
