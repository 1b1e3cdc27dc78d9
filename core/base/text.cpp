#include "base/text.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace davit {

std::string printable(std::string_view text, std::size_t maxChars)
{
    std::string s;
    for (char c : text.substr(0, maxChars)) {
        const auto u = static_cast<unsigned char>(c);
        s += u >= 32 && u < 127 ? c : '?';
    }
    if (text.size() > maxChars)
        s += "...";
    return s;
}

namespace {
std::size_t levenshtein(std::string_view a, std::string_view b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}
} // namespace

std::string closestName(std::string_view word, const std::vector<std::string>& candidates)
{
    if (word.size() > 200)
        return {};
    std::string best;
    std::size_t bestDistance = std::string::npos;
    for (const std::string& c : candidates) {
        const std::size_t d = levenshtein(word, c);
        const std::size_t allowed = std::max<std::size_t>(2, std::max(word.size(), c.size()) / 3);
        if (d <= allowed && d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

std::string toLower(std::string_view text)
{
    std::string s(text);
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string joinNames(const std::vector<std::string>& names, std::size_t max)
{
    std::string s;
    for (std::size_t i = 0; i < names.size() && i < max; ++i)
        s += (i ? ", " : "") + names[i];
    if (names.size() > max)
        s += ", ...";
    return s;
}

std::string formatNumber(double value)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", value);
    return buf;
}

} // namespace davit
