#include "base/json_reader.h"

#include "base/error.h"
#include "base/text.h"

#include <algorithm>

namespace davit {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxDepth = 64;

long lineAt(const std::string& text, std::size_t byte)
{
    const auto end = text.begin() + static_cast<long>(std::min(byte, text.size()));
    return 1 + static_cast<long>(std::count(text.begin(), end, '\n'));
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix, on one line.
std::string plainMessage(const char* what)
{
    std::string s = what;
    const auto p = s.find("] ");
    if (s.rfind("[json.exception.", 0) == 0 && p != std::string::npos)
        s.erase(0, p + 2);
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 32)
            c = ' ';
    return s;
}

/// Builds the document like nlohmann's own DOM parser, and also refuses duplicate keys and
/// deep nesting, and remembers where and why parsing stopped.
class StrictSax {
public:
    explicit StrictSax(json& root) : m_root(root) {}

    bool null() { return put(json(nullptr)); }
    bool boolean(bool b) { return put(json(b)); }
    bool number_integer(json::number_integer_t v) { return put(json(v)); }
    bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
    bool number_float(json::number_float_t v, const json::string_t&) { return put(json(v)); }
    bool string(json::string_t& s) { return put(json(std::move(s))); }
    bool binary(json::binary_t&)
    {
        m_problem = "binary data is not JSON";
        return false;
    }
    bool start_object(std::size_t) { return open(json::object()); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(json::string_t& k)
    {
        Frame& f = m_stack.back();
        if (!f.keys.insert(k).second) {
            m_problem = "key '" + path(printable(k, 60)) + "' is given twice in the same object";
            m_fix = "keep one of the two (JSON readers differ in which one they use)";
            return false;
        }
        f.key = k;
        return true;
    }
    bool parse_error(std::size_t position, const std::string& token, const json::exception& e)
    {
        m_position = position;
        m_hasPosition = true;
        if (e.id == 406) {
            m_problem = "the number '" + printable(token, 40) +
                        "' is outside the range of a double (about ±1.8e308)";
            m_fix = "give a finite number in SI units";
        } else {
            m_problem = "not valid JSON: " + plainMessage(e.what());
            m_fix = "fix the JSON syntax";
        }
        return false;
    }

    std::string m_problem, m_fix;
    std::size_t m_position = 0;
    bool m_hasPosition = false;

private:
    struct Frame {
        json* node;
        std::set<std::string> keys;
        std::string key;
        std::size_t index = 0;
        std::string name; ///< key path of this container
    };

    std::string path(const std::string& last) const
    {
        const std::string base = m_stack.empty() ? std::string() : m_stack.back().name;
        return base.empty() ? last : base + "." + last;
    }
    std::string childName()
    {
        if (m_stack.empty())
            return {};
        Frame& f = m_stack.back();
        if (f.node->is_object())
            return f.name.empty() ? printable(f.key, 60) : f.name + "." + printable(f.key, 60);
        return f.name + "[" + std::to_string(f.index) + "]";
    }
    json* slot()
    {
        if (m_stack.empty())
            return &m_root;
        Frame& f = m_stack.back();
        if (f.node->is_object())
            return &(*f.node)[f.key];
        f.node->push_back(nullptr);
        ++f.index;
        return &f.node->back();
    }
    bool put(json&& v)
    {
        *slot() = std::move(v);
        return true;
    }
    bool open(json&& v)
    {
        if (m_stack.size() >= kMaxDepth) {
            m_problem =
                "the document is nested deeper than " + std::to_string(kMaxDepth) + " levels";
            m_fix = "this is not a Davit file";
            return false;
        }
        std::string name = childName();
        json* s = slot();
        *s = std::move(v);
        m_stack.push_back({s, {}, {}, 0, std::move(name)});
        return true;
    }
    bool close()
    {
        m_stack.pop_back();
        return true;
    }

    json& m_root;
    std::vector<Frame> m_stack;
};

std::string quoted(const std::string& s)
{
    return "'" + printable(s, 60) + "'";
}

} // namespace

json parseStrictJson(const std::string& text, const std::string& source)
{
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw FileError(source, 0, "the file is empty", "give a JSON document");
    json doc;
    StrictSax sax(doc);
    bool ok = false;
    try {
        ok = json::sax_parse(text, &sax, json::input_format_t::json, true, false);
    } catch (const json::exception& e) { // not expected: the handler reports every error
        throw FileError(source, 0, "not valid JSON: " + plainMessage(e.what()),
                        "fix the JSON syntax");
    }
    if (!ok)
        throw FileError(source, sax.m_hasPosition ? lineAt(text, sax.m_position) : 0,
                        sax.m_problem.empty() ? "not valid JSON" : sax.m_problem, sax.m_fix);
    return doc;
}

std::string describeJson(const json& v)
{
    switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return v.get<bool>() ? "boolean true" : "boolean false";
    case json::value_t::string:
        return "string \"" + printable(v.get_ref<const std::string&>()) + "\"";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "number " + formatNumber(v.get<double>());
    case json::value_t::array: return "a list of " + std::to_string(v.size()) + " values";
    case json::value_t::object: return "an object";
    default: return v.type_name();
    }
}

JsonReader::JsonReader(const json& value, std::string source, std::string help, std::string path)
    : m_value(value), m_source(std::move(source)), m_help(std::move(help)), m_path(std::move(path))
{
    if (!m_value.is_object()) {
        if (m_path.empty())
            throw FileError(m_source, 0, "the document must be a JSON object { ... }",
                            describeJson(m_value), {}, m_help);
        throw FileError(m_source, 0, "key '" + m_path + "' must be an object { ... }",
                        describeJson(m_value), {},
                        m_value.is_null() ? "remove the key to use the defaults, or give an "
                                            "object"
                                          : m_help);
    }
}

std::string JsonReader::keyPath(const std::string& k) const
{
    return m_path.empty() ? k : m_path + "." + k;
}

void JsonReader::fail(const std::string& k, const std::string& problem, const std::string& found,
                      const std::string& expected, const std::string& fix) const
{
    throw FileError(m_source, 0, "key " + quoted(keyPath(k)) + " " + problem, found, expected,
                    fix.empty() ? m_help : fix);
}

bool JsonReader::has(const std::string& k)
{
    if (m_knownSet.insert(k).second)
        m_known.push_back(k);
    return m_value.contains(k);
}

const json& JsonReader::raw(const std::string& k)
{
    if (!has(k))
        fail(k, "is missing", {}, {}, "add it (" + m_help + ")");
    return m_value.at(k);
}

double JsonReader::numberOf(const json& v, const std::string& key) const
{
    if (!v.is_number())
        fail(key, "must be a number", describeJson(v));
    return v.get<double>();
}

double JsonReader::number(const std::string& k)
{
    return numberOf(raw(k), k);
}

double JsonReader::number(const std::string& k, double fallback)
{
    return has(k) ? number(k) : fallback;
}

double JsonReader::positive(const std::string& k)
{
    const double d = number(k);
    if (!(d > 0.0))
        fail(k, "must be positive", formatNumber(d), "> 0");
    return d;
}

long long JsonReader::integer(const std::string& k)
{
    const json& v = raw(k);
    if (!v.is_number_integer())
        fail(k, "must be a whole number", describeJson(v));
    if (v.is_number_unsigned() && v.get<unsigned long long>() > 1ULL << 62)
        fail(k, "is too large", describeJson(v), "< 2^62");
    return v.get<long long>();
}

std::string JsonReader::string(const std::string& k)
{
    const json& v = raw(k);
    if (!v.is_string())
        fail(k, "must be a string \"...\"", describeJson(v));
    return v.get<std::string>();
}

std::string JsonReader::string(const std::string& k, const std::string& fallback)
{
    return has(k) ? string(k) : fallback;
}

bool JsonReader::boolean(const std::string& k, bool fallback)
{
    if (!has(k))
        return fallback;
    const json& v = m_value.at(k);
    if (!v.is_boolean())
        fail(k, "must be true or false", describeJson(v));
    return v.get<bool>();
}

Eigen::VectorXd JsonReader::vector(const std::string& k, int n)
{
    const json& v = raw(k);
    if (!v.is_array() || static_cast<int>(v.size()) != n)
        fail(k, "must be a list of " + std::to_string(n) + " numbers", describeJson(v));
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i)
        out(i) = numberOf(v[static_cast<std::size_t>(i)], k + "[" + std::to_string(i) + "]");
    return out;
}

Eigen::MatrixXd JsonReader::matrix(const std::string& k, int rows, int cols)
{
    const json& v = raw(k);
    const std::string shape = std::to_string(rows) + " lists of " + std::to_string(cols);
    if (!v.is_array() || static_cast<int>(v.size()) != rows)
        fail(k, "must be " + shape + " numbers", describeJson(v));
    Eigen::MatrixXd m(rows, cols);
    for (int r = 0; r < rows; ++r) {
        const json& row = v[static_cast<std::size_t>(r)];
        const std::string rk = k + "[" + std::to_string(r) + "]";
        if (!row.is_array() || static_cast<int>(row.size()) != cols)
            fail(rk, "must be a list of " + std::to_string(cols) + " numbers", describeJson(row));
        for (int c = 0; c < cols; ++c)
            m(r, c) =
                numberOf(row[static_cast<std::size_t>(c)], rk + "[" + std::to_string(c) + "]");
    }
    return m;
}

std::vector<double> JsonReader::numbers(const std::string& k, std::size_t maxCount)
{
    const json& v = raw(k);
    if (!v.is_array())
        fail(k, "must be a list of numbers", describeJson(v));
    if (v.size() > maxCount)
        fail(k, "has too many values", std::to_string(v.size()),
             "at most " + std::to_string(maxCount), "give fewer values");
    std::vector<double> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        out.push_back(numberOf(v[i], k + "[" + std::to_string(i) + "]"));
    return out;
}

JsonReader JsonReader::object(const std::string& k)
{
    return JsonReader(raw(k), m_source, m_help, keyPath(k));
}

std::optional<JsonReader> JsonReader::optionalObject(const std::string& k)
{
    if (!has(k))
        return std::nullopt;
    return object(k);
}

std::vector<JsonReader> JsonReader::objects(const std::string& k)
{
    std::vector<JsonReader> out;
    if (!has(k))
        return out;
    const json& v = m_value.at(k);
    if (!v.is_array())
        fail(k, "must be a list [ ... ] of objects", describeJson(v));
    for (std::size_t i = 0; i < v.size(); ++i)
        out.emplace_back(v[i], m_source, m_help, keyPath(k) + "[" + std::to_string(i) + "]");
    return out;
}

std::vector<std::string> JsonReader::keys()
{
    std::vector<std::string> out;
    for (auto it = m_value.begin(); it != m_value.end(); ++it) {
        has(it.key());
        out.push_back(it.key());
    }
    return out;
}

void JsonReader::requireFormat(const std::string& format, long long version, bool formatRequired)
{
    const std::string fix = "is this a \"" + format + "\" file? (" + m_help + ")";
    if (has("format") || formatRequired) {
        const json& f = raw("format");
        if (!f.is_string() || f.get<std::string>() != format)
            fail("format", "must be the string \"" + format + "\"", describeJson(f), {}, fix);
    }
    if (has("version") || formatRequired) {
        const json& v = raw("version");
        if (!v.is_number_integer() || v.get<long long>() != version)
            fail("version",
                 "must be the whole number " + std::to_string(version) +
                     " (the version this Davit reads)",
                 describeJson(v), {},
                 "write \"version\": " + std::to_string(version) +
                     " (a file written by a newer Davit needs that Davit)");
    }
}

void JsonReader::finish() const
{
    for (auto it = m_value.begin(); it != m_value.end(); ++it) {
        if (m_knownSet.count(it.key()))
            continue;
        const std::string near = closestName(it.key(), m_known);
        std::string fix = "remove it or correct its spelling; the keys of " +
                          (m_path.empty() ? std::string("the document") : quoted(m_path)) +
                          " are " + joinNames(m_known);
        fail(it.key(),
             near.empty() ? "is not a known key"
                          : "is not a known key (did you mean " + quoted(near) + "?)",
             {}, {}, fix);
    }
}

} // namespace davit
