#pragma once
// The one strict way Davit reads its JSON documents (studies, vessel files): every mistake is
// a FileError naming the file, the key path ("placement.gap_m", "appendages.fins[0].area"),
// what was found and what was expected, and what to do.
//
//   - syntax errors name the line; a number outside the range of a double (1e999) is named as
//     such; a key given twice in one object is an error (JSON would keep the last silently);
//     nesting deeper than 64 levels is refused;
//   - a key the reader does not know is an error, with a "did you mean 'gap_m'?" suggestion
//     (finish()): a typo must never silently fall back to a default;
//   - a value of the wrong type is an error (an object given as a number, string, list or
//     null; a number given as a string; ...). null is never "absent": remove the key instead;
//   - numbers are finite by construction (JSON has no NaN/Inf and overflow is refused).
//
// This header includes <nlohmann/json.hpp>: a target whose sources include it links
// nlohmann_json itself (PRIVATE), as core/motion, core/study and davit-cli do. davit_base links
// it PRIVATE for json_reader.cpp; no public header of core includes this one.
//
// Use:
//   const nlohmann::json doc = parseStrictJson(text, path);
//   JsonReader r(doc, path, "see docs/cli.md, study files");
//   double gap = r.object("placement").number("gap_m", 1.5);   // each object: ... .finish()
//   r.finish();

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace davit {

/// Parses `text`, the content of the file `source` (named in messages). Throws FileError with
/// the line for syntax errors, overflowing numbers, duplicate keys, too deep nesting, an empty
/// file.
nlohmann::json parseStrictJson(const std::string& text, const std::string& source);

/// "string \"abc\"", "number 20", "boolean true", "null", "a list of 3 values", "an object".
std::string describeJson(const nlohmann::json& value);

/// Typed, key-tracking access to one JSON object of a document.
class JsonReader {
public:
    /// `value` must be an object (FileError otherwise); `path` is its key path ("" for the
    /// document itself); `help` ends messages that have no more specific fix (where the format
    /// is documented). The reader keeps a reference to `value`.
    JsonReader(const nlohmann::json& value, std::string source, std::string help,
               std::string path = {});

    /// Full key path of key `k` of this object ("placement.gap_m").
    std::string keyPath(const std::string& k) const;
    const std::string& path() const { return m_path; }
    const std::string& source() const { return m_source; }

    /// Throws FileError: "<file>: key '<path.k>' <problem> (got <found>, limit <expected>): fix"
    [[noreturn]] void fail(const std::string& k, const std::string& problem,
                           const std::string& found = {}, const std::string& expected = {},
                           const std::string& fix = {}) const;

    /// Marks `k` as known and tells whether it is present (a null value counts as present and
    /// is then refused by the typed getters).
    bool has(const std::string& k);
    /// The value of a required key (FileError "is missing" otherwise).
    const nlohmann::json& raw(const std::string& k);

    double number(const std::string& k);
    double number(const std::string& k, double fallback);
    /// A number that must be > 0.
    double positive(const std::string& k);
    /// A whole number (a JSON integer, not 1.0).
    long long integer(const std::string& k);
    std::string string(const std::string& k);
    std::string string(const std::string& k, const std::string& fallback);
    bool boolean(const std::string& k, bool fallback);
    /// Exactly n numbers.
    Eigen::VectorXd vector(const std::string& k, int n);
    /// rows lists of cols numbers.
    Eigen::MatrixXd matrix(const std::string& k, int rows, int cols);
    /// A list of at most maxCount numbers (any length up to that).
    std::vector<double> numbers(const std::string& k, std::size_t maxCount);
    /// A required object.
    JsonReader object(const std::string& k);
    /// An optional object (absent: nullopt; present but not an object: FileError).
    std::optional<JsonReader> optionalObject(const std::string& k);
    /// An optional list of objects (absent: empty).
    std::vector<JsonReader> objects(const std::string& k);
    /// Keys of this object in file order (for objects of free names such as "points"); marks
    /// them all as known.
    std::vector<std::string> keys();

    /// "format" must be the string `format` and "version" the integer `version`.
    void requireFormat(const std::string& format, long long version, bool formatRequired);

    /// Unknown keys are an error naming the key, the closest known one and the known keys.
    void finish() const;

    const nlohmann::json& value() const { return m_value; }

private:
    double numberOf(const nlohmann::json& v, const std::string& key) const;

    const nlohmann::json& m_value;
    std::string m_source, m_help, m_path;
    std::vector<std::string> m_known; ///< in the order asked (for messages)
    std::set<std::string> m_knownSet;
};

} // namespace davit
