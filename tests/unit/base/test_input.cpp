// Unit tests of the input side of core/base (issue 15): the strict JSON reader every Davit
// document uses, the safe whole-file reader, and the message helpers.
#include "base/error.h"
#include "base/input_file.h"
#include "base/json_reader.h"
#include "base/text.h"

#include <QtTest>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace davit;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The message of the FileError that f throws ("" when it throws nothing or something else).
template <class F> std::string fileError(F&& f)
{
    try {
        f();
    } catch (const FileError& e) {
        return e.what();
    } catch (...) {
        return "(another exception)";
    }
    return {};
}

bool has(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

fs::path tempDir()
{
    const fs::path d = fs::temp_directory_path() / ("davit_test_input_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
}

} // namespace

class TestInput : public QObject {
    Q_OBJECT
private slots:
    void cleanupTestCase() { fs::remove_all(tempDir()); }

    // ---- parseStrictJson ----
    void overflowingNumberIsNamedWithItsLine()
    {
        const std::string e =
            fileError([] { parseStrictJson("{\n  \"a\": 1,\n  \"b\": 1e999\n}", "f.json"); });
        QVERIFY2(has(e, "f.json:3: ") && has(e, "'1e999'") && has(e, "range of a double"),
                 e.c_str());
        QVERIFY2(!has(e, "json.exception"), e.c_str());
    }
    void duplicateKeysAreRefusedWithTheirPath()
    {
        QVERIFY(has(fileError([] { parseStrictJson(R"({"a": 1, "a": 2})", "f.json"); }),
                    "key 'a' is given twice"));
        const std::string e = fileError(
            [] { parseStrictJson(R"({"sea": {"hs_m": 1, "tp_s": 2, "hs_m": 3}})", "f.json"); });
        QVERIFY2(has(e, "key 'sea.hs_m' is given twice"), e.c_str());
        // The same key in two different objects is no duplicate.
        const json j = parseStrictJson(
            R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 3}, {"x": 4}]})", "f.json");
        QCOMPARE(j["c"][1]["x"].get<int>(), 4);
    }
    void deepNestingIsRefused()
    {
        const std::string text = std::string(100, '[') + std::string(100, ']');
        QVERIFY(has(fileError([&] { parseStrictJson(text, "f.json"); }), "nested deeper than 64"));
        // 64 levels are fine.
        QVERIFY(parseStrictJson(std::string(64, '[') + std::string(64, ']'), "f.json").is_array());
    }
    void syntaxErrorsNameTheLineWithoutLibraryJargon()
    {
        const std::string e = fileError([] { parseStrictJson("{\n\n  oops\n}", "f.json"); });
        QVERIFY2(has(e, "f.json:3: not valid JSON") && !has(e, "[json.exception"), e.c_str());
        QVERIFY(has(fileError([] { parseStrictJson("  \n ", "f.json"); }), "the file is empty"));
        QVERIFY(has(fileError([] { parseStrictJson("{} {}", "f.json"); }), "not valid JSON"));
    }
    void parsedValuesAreKept()
    {
        const json j = parseStrictJson(R"({"n": -1.5e3, "i": 7, "s": "x", "b": true, "z": null,
                                           "l": [1, [2, 3]], "o": {"k": {}}})",
                                       "f.json");
        QCOMPARE(j["n"].get<double>(), -1500.0);
        QVERIFY(j["i"].is_number_integer());
        QCOMPARE(j["l"][1][1].get<int>(), 3);
        QVERIFY(j["z"].is_null());
        QVERIFY(j["o"]["k"].is_object());
    }

    // ---- JsonReader ----
    void unknownKeysSuggestTheNearestKnownOne()
    {
        const json j = parseStrictJson(R"({"placement": {"side": "port", "gap": 20}})", "s.davit");
        JsonReader r(j, "s.davit", "see the docs");
        JsonReader p = r.object("placement");
        QCOMPARE(p.string("side", "starboard"), std::string("port"));
        QCOMPARE(p.number("gap_m", 1.5), 1.5);
        const std::string e = fileError([&] { p.finish(); });
        QVERIFY2(has(e, "s.davit: key 'placement.gap' is not a known key (did you mean 'gap_m'?)"),
                 e.c_str());
        QVERIFY2(has(e, "the keys of 'placement' are side, gap_m"), e.c_str());
        // No near name: no suggestion, but the list of keys.
        const json k = parseStrictJson(R"({"zzzzzz": 1})", "s.davit");
        JsonReader q(k, "s.davit", "see the docs");
        (void)q.number("hs_m", 1.0);
        const std::string e2 = fileError([&] { q.finish(); });
        QVERIFY2(has(e2, "'zzzzzz' is not a known key") && !has(e2, "did you mean"), e2.c_str());
    }
    void wrongTypesAreNamed()
    {
        const json j = parseStrictJson(
            R"({"hs": "big", "sea": null, "env": [1], "lids": 1, "pt": [1, 2], "n": [1, "x"]})",
            "s.davit");
        JsonReader r(j, "s.davit", "help");
        QVERIFY(has(fileError([&] { r.number("hs"); }),
                    "key 'hs' must be a number (got string \"big\")"));
        QVERIFY(has(fileError([&] { r.object("sea"); }),
                    "key 'sea' must be an object { ... } (got null)"));
        QVERIFY(has(fileError([&] { r.optionalObject("env"); }), "(got a list of 1 values)"));
        QVERIFY(has(fileError([&] { r.boolean("lids", true); }),
                    "must be true or false (got number 1)"));
        QVERIFY(has(fileError([&] { r.vector("pt", 3); }), "key 'pt' must be a list of 3 numbers"));
        QVERIFY(has(fileError([&] { r.numbers("n", 10); }), "key 'n[1]' must be a number"));
        QVERIFY(has(fileError([&] { r.number("absent"); }), "key 'absent' is missing"));
        QVERIFY(!r.optionalObject("also_absent"));
    }
    void listsAreCapped()
    {
        const json j = parseStrictJson(R"({"w": [1, 2, 3, 4]})", "s.davit");
        JsonReader r(j, "s.davit", "help");
        QCOMPARE(r.numbers("w", 4).size(), std::size_t(4));
        QVERIFY(
            has(fileError([&] { r.numbers("w", 3); }), "too many values (got 4, limit at most 3)"));
    }
    void formatAndVersionAreExact()
    {
        const auto check = [](const char* text) {
            const json j = parseStrictJson(text, "v.json");
            return fileError([&] {
                JsonReader r(j, "v.json", "help");
                r.requireFormat("davit-vessel", 1, true);
            });
        };
        QVERIFY(check(R"({"format": "davit-vessel", "version": 1})").empty());
        QVERIFY(has(check(R"({"format": "davit-vessel", "version": true})"), "(got boolean true)"));
        QVERIFY(has(check(R"({"format": "davit-vessel", "version": 1.0})"), "whole number 1"));
        QVERIFY(has(check(R"({"format": "davit-vessel", "version": 2})"), "(got number 2)"));
        QVERIFY(has(check(R"({"format": 7, "version": 1})"), "key 'format' must be the string"));
        QVERIFY(has(check(R"({"version": 1})"), "key 'format' is missing"));
        QVERIFY(has(check(R"([1, 2])"), "the document must be a JSON object"));
    }
    void nearestNames()
    {
        QCOMPARE(closestName("Hs_m", {"hs_m", "tp_s"}), std::string("hs_m"));
        QCOMPARE(closestName("speed_kn", {"speeds_kn", "headings_deg"}), std::string("speeds_kn"));
        QCOMPARE(closestName("xyz", {"hs_m", "tp_s"}), std::string());
        QCOMPARE(printable(std::string("a\x01\xff") + "b"), std::string("a??b"));
        QCOMPARE(printable("abcdef", 3), std::string("abc..."));
    }

    // ---- readInputFile ----
    void regularFilesAreReadWhole()
    {
        const fs::path p = tempDir() / "a.txt";
        std::ofstream(p) << "hello\nworld\n";
        QCOMPARE(readInputFile(p, "test file", 100), std::string("hello\nworld\n"));
        const fs::path e = tempDir() / "empty.txt";
        std::ofstream(e).flush();
        QCOMPARE(readInputFile(e, "test file", 100), std::string());
        // /proc files report size 0 but have content: read up to the limit.
        QVERIFY(!readInputFile("/proc/self/status", "test file", 1 << 20).empty());
    }
    void nonRegularFilesAreRefusedBeforeReading()
    {
        QVERIFY(has(fileError([] { readInputFile(tempDir(), "study file", 100); }),
                    "is a folder, not a study file"));
        const fs::path fifo = tempDir() / "pipe";
        QVERIFY(mkfifo(fifo.c_str(), 0600) == 0);
        // Would block forever in a plain open()/read(): refused from its type.
        QVERIFY(has(fileError([&] { readInputFile(fifo, "mesh file", 100); }),
                    "is a FIFO (named pipe), not a mesh file"));
        QVERIFY(has(fileError([] { readInputFile("/dev/zero", "vessel file", 100); }),
                    "/dev/zero: is a character device, not a vessel file"));
        QVERIFY(has(fileError([] { readInputFile("/nonexistent/x.json", "vessel file", 100); }),
                    "does not exist"));
        QVERIFY(
            has(fileError([] { readInputFile("", "vessel file", 100); }), "no vessel file given"));
    }
    void largeFilesAreRefusedFromTheirSize()
    {
        const fs::path p = tempDir() / "big.txt";
        std::ofstream(p) << std::string(101, 'x');
        QVERIFY(has(fileError([&] { readInputFile(p, "study file", 100); }),
                    "the study file is too large (got 101 bytes, limit at most 100 bytes"));
        QCOMPARE(readInputFile(p, "study file", 101).size(), std::size_t(101));
    }
};

QTEST_APPLESS_MAIN(TestInput)
#include "test_input.moc"
