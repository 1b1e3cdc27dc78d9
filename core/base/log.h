#pragma once
// Logging that the CLI (stderr) and the GUI (messages panel) both forward. One process-wide
// sink, thread-safe. Without a sink, warnings and errors go to stderr and the rest is dropped.

#include <functional>
#include <string>
#include <string_view>

namespace davit {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = std::function<void(LogLevel, std::string_view message)>;

/// Installs the sink (empty function: back to the default). Returns the previous one.
LogSink setLogSink(LogSink sink);
void log(LogLevel level, std::string_view message);
inline void logDebug(std::string_view m)
{
    log(LogLevel::Debug, m);
}
inline void logInfo(std::string_view m)
{
    log(LogLevel::Info, m);
}
inline void logWarning(std::string_view m)
{
    log(LogLevel::Warning, m);
}
inline void logError(std::string_view m)
{
    log(LogLevel::Error, m);
}
const char* toString(LogLevel level);

} // namespace davit
