// The documents' figures and sizes, held to what they describe (issue 44,
// item 7).
//
// A figure is a measurement with a unit: a time (s, min, minutes, hours,
// CPU-s ..., and "about a minute"), a size (KB, MB, GB, TB, bytes) or a
// ratio ("0.87x"). Each one
// must carry the commit it was measured at (a short hash, 7 to 12 hex
// digits) in its own unit of text:
//
//   | unit of text            | where its commit may stand                        |
//   |-------------------------|---------------------------------------------------|
//   | a paragraph, list item  | in it                                             |
//   | a table row             | in it, in the table's header row, or in the       |
//   |                         | paragraph just before the table (its caption)     |
//   | a line of a code block  | in it, or in the paragraph just before the block  |
//
// A generated report dates all its figures at once: its first paragraph
// says "Measured at commit <hash>" (results/decompose/run.sh, rescue.sh).
// Not measurements, and not held to a commit: a number after "every " (a
// setting: "one line at most every 10 seconds"), after an operator (" - ",
// " + ", " * ": "6n - 10 bytes", a format's size) or before " of memory" (a
// machine's size). Every commit cited must be in the repository's history
// (checked when the source tree is a git clone).
//
// A stated size of a file ("`sphere.h` (213 lines)", "about 300 lines",
// "2,805 lines in `verify/`") must be its size: exact, or within 10% after
// "about"; and verify/README.md's reading order names every source of
// verify/.
#include <catch2/catch.hpp>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fixtures.h"

namespace {

namespace fs = std::filesystem;
using fixtures::run;
using fixtures::slurp;
using fixtures::temp_dir;

const fs::path kSource = HEXNODE_SOURCE_DIR;

/// The documents whose figures are held to a commit, relative to the root.
std::vector<std::string> documents() {
    std::vector<std::string> docs = {"README.md", "verify/README.md", "results/README.md",
                                     "results/decompose/summary.md"};
    for (const char* folder : {"docs", "results/decompose/rescue"})
        for (auto& f : fs::directory_iterator(kSource / folder))
            if (f.path().extension() == ".md") docs.push_back(fs::relative(f.path(), kSource).string());
    return docs;
}

/// One unit of text (see the table above) and the text its commit may come
/// from besides itself.
struct Unit {
    int line;             ///< 1-based line where it starts
    std::string text;     ///< the unit, lines joined by spaces
    std::string context;  ///< header row and caption, for a row or a code line
};

std::vector<Unit> units_of(const std::string& text) {
    std::vector<Unit> units;
    std::istringstream in(text);
    std::string line, paragraph, caption, header;
    int at = 0, start = 0;
    bool in_code = false, in_table = false;
    auto end_paragraph = [&] {
        if (paragraph.empty()) return;
        units.push_back({start, paragraph, ""});
        caption = paragraph;
        paragraph.clear();
    };
    while (std::getline(in, line)) {
        ++at;
        const bool row = !in_code && line.rfind("|", 0) == 0;
        if (!row) in_table = false;
        if (line.rfind("```", 0) == 0) {
            end_paragraph();
            in_code = !in_code;
            continue;
        }
        if (in_code || row) {
            end_paragraph();
            if (row && !in_table) header = line, in_table = true;
            units.push_back({at, line, caption + " " + (row ? header : "")});
            continue;
        }
        if (line.find_first_not_of(" \t") == std::string::npos) {
            end_paragraph();
            continue;
        }
        if (paragraph.empty()) start = at, caption.clear();
        paragraph += (paragraph.empty() ? "" : " ") + line;
    }
    end_paragraph();
    return units;
}

const std::regex kFigure(
    R"((^|[^\w.,])(\d[\d,]*(\.\d+)?)\s?(ms|s|seconds?|minutes?|min|hours?|CPU-s|CPU-seconds|CPU-minutes|CPU-hours|KB|MB|GB|TB|bytes)\b|\b\d+(\.\d+)?x\b|\b(about|in) (a|an|a few) (minutes?|hours?)\b)");
const std::regex kCommit(R"(\b[0-9a-f]{7,12}\b)");

/// The commits cited in `text`: hex words of 7-12 digits with a letter and a digit.
std::vector<std::string> commits_in(const std::string& text) {
    std::vector<std::string> found;
    for (std::sregex_iterator it(text.begin(), text.end(), kCommit), end; it != end; ++it) {
        const std::string word = it->str();
        const bool letter = word.find_first_of("abcdef") != std::string::npos;
        const bool digit = word.find_first_of("0123456789") != std::string::npos;
        if (letter && digit) found.push_back(word);
    }
    return found;
}

/// The figures of `text` (their matched text), those that are not
/// measurements (see the top of this file) left out.
std::vector<std::string> figures_in(const std::string& text) {
    std::vector<std::string> found;
    for (std::sregex_iterator it(text.begin(), text.end(), kFigure), end; it != end; ++it) {
        const std::string before = text.substr(0, static_cast<size_t>(it->position()) + 1);
        const std::string after = text.substr(static_cast<size_t>(it->position() + it->length()));
        auto ends_with = [&](const char* tail) {
            const std::string t = tail;
            return before.size() >= t.size() && before.compare(before.size() - t.size(), t.size(), t) == 0;
        };
        if (ends_with("every ") || ends_with(" - ") || ends_with(" + ") || ends_with(" * ")) continue;
        if (after.rfind(" of memory", 0) == 0) continue;
        found.push_back(it->str());
    }
    return found;
}

/// The number (thousands commas allowed) that ends just before `at`, or -1.
long number_before(const std::string& text, size_t at) {
    size_t b = at;
    while (b > 0 && (std::isdigit(static_cast<unsigned char>(text[b - 1])) || text[b - 1] == ',')) --b;
    std::string digits;
    for (size_t i = b; i < at; ++i)
        if (text[i] != ',') digits += text[i];
    return digits.empty() ? -1 : std::stol(digits);
}

long lines_of(const fs::path& file) {
    std::ifstream in(file);
    long lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    return lines;
}

}  // namespace

TEST_CASE("documents: every figure carries the commit it was measured at", "[readme]") {
    std::set<std::string> cited;
    for (const auto& doc : documents()) {
        const std::string text = slurp((kSource / doc).string());
        const auto units = units_of(text);
        // A generated report: "Measured at commit" in its first paragraph
        // after the title.
        const bool report = units.size() > 1 && units[1].text.find("Measured at commit ") != std::string::npos &&
                            !commits_in(units[1].text).empty();
        for (const auto& unit : units) {
            for (auto& c : commits_in(unit.text)) cited.insert(c);
            const auto figures = figures_in(unit.text);
            if (figures.empty()) continue;
            const bool dated = report || !commits_in(unit.text).empty() || !commits_in(unit.context).empty();
            INFO(doc << ":" << unit.line << ": \"" << figures.front() << "\" in: " << unit.text.substr(0, 200));
            CHECK(dated);
        }
    }
    REQUIRE(cited.size() > 20);
    if (!fs::exists(kSource / ".git")) {
        WARN("[skipped] the cited commits' presence: the source tree is not a git clone");
        return;
    }
    // One git call for every commit cited: "<hash> missing" for the unknown ones.
    const fs::path list = fs::path(temp_dir()) / "commits.txt";
    {
        std::ofstream out(list);
        for (auto& c : cited) out << c << "^{commit}\n";
    }
    std::string out;
    REQUIRE(run("git -C '" + kSource.string() + "' cat-file --batch-check < '" + list.string() + "'", out) == 0);
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        INFO("a commit the documents cite is not in the history: " << line);
        CHECK(line.find("missing") == std::string::npos);
    }
}

TEST_CASE("documents: every stated size of a file is its size", "[readme]") {
    // "`name` (N lines" with name found beside the document, in its folder's
    // parent, or from the root; "(about N lines" after such a name within
    // the same sentence.
    const std::regex stated(R"(`([\w./-]+)` \((about )?(the [^)]*?, )?(about )?([\d,]+) lines)");
    int checked = 0;
    for (const auto& doc : documents()) {
        const std::string text = slurp((kSource / doc).string());
        for (std::sregex_iterator it(text.begin(), text.end(), stated), end; it != end; ++it) {
            const std::string name = (*it)[1];
            const bool about = (*it)[2].matched || (*it)[4].matched;
            const long n = number_before(text, static_cast<size_t>(it->position(5) + it->length(5)));
            fs::path file;
            for (const fs::path& base : {(kSource / doc).parent_path(), kSource})
                if (fs::is_regular_file(base / name)) file = base / name;
            INFO(doc << ": `" << name << "` stated as " << (about ? "about " : "") << n << " lines");
            REQUIRE(!file.empty());
            const long actual = lines_of(file);
            INFO("it has " << actual);
            if (about)
                CHECK(std::abs(actual - n) * 10 <= n);
            else
                CHECK(actual == n);
            ++checked;
        }
    }
    CHECK(checked >= 2);
}

TEST_CASE("documents: verify/README.md's reading order names every source of verify/", "[readme]") {
    const std::string text = slurp((kSource / "verify/README.md").string());
    const size_t from = text.find("## Reading order");
    REQUIRE(from != std::string::npos);
    const std::string order = text.substr(from, text.find("\n## ", from + 1) - from);
    for (auto& f : fs::directory_iterator(kSource / "verify")) {
        const std::string name = f.path().filename().string();
        if (f.path().extension() != ".cpp" && f.path().extension() != ".h") continue;
        INFO("verify/" << name << " is not in verify/README.md's reading order");
        CHECK(order.find("`" + name + "`") != std::string::npos);
    }
}

namespace {
/// The lines of verify/'s sources (*.cpp, *.h), and those that are neither
/// blank nor only a // comment.
std::pair<long, long> verifier_lines() {
    long all = 0, code = 0;
    for (auto& f : fs::directory_iterator(kSource / "verify")) {
        if (f.path().extension() != ".cpp" && f.path().extension() != ".h") continue;
        std::ifstream in(f.path());
        for (std::string line; std::getline(in, line);) {
            ++all;
            const size_t at = line.find_first_not_of(" \t");
            code += at != std::string::npos && line.compare(at, 2, "//") != 0;
        }
    }
    return {all, code};
}

/// The number just before the first `suffix` in `doc`, or -1.
long stated_before(const std::string& doc, const std::string& suffix) {
    const std::string text = slurp((kSource / doc).string());
    const size_t at = text.find(suffix);
    return at == std::string::npos ? -1 : number_before(text, at);
}
}  // namespace

TEST_CASE("documents: the verifier's size, as the documents state it, is its size", "[readme]") {
    const auto [all, code] = verifier_lines();
    CHECK(stated_before("docs/verifier.md", " lines in `verify/`") == all);
    CHECK(stated_before("verify/README.md", " lines, ") == all);
    CHECK(stated_before("verify/README.md", " of code)") == code);
}

TEST_CASE("documents: the file lists of README.md and results/README.md are the files", "[readme]") {
    // README's table of documents: every docs/*.md, and each one it links exists.
    const std::string readme = slurp((kSource / "README.md").string());
    for (auto& f : fs::directory_iterator(kSource / "docs")) {
        if (f.path().extension() != ".md") continue;
        const std::string name = "docs/" + f.path().filename().string();
        INFO(name << " is not in README.md's table of documents");
        CHECK(readme.find("| [" + name + "](" + name + ") |") != std::string::npos);
    }
    const std::regex link(R"(\]\(([\w./-]+\.md)\))");
    for (std::sregex_iterator it(readme.begin(), readme.end(), link), end; it != end; ++it) {
        INFO("README.md links " << (*it)[1] << ", which does not exist");
        CHECK(fs::exists(kSource / (*it)[1].str()));
    }
    // results/README.md's table: a row per entry of results/ (its README and
    // SCHEMA.md aside), and no row for an entry that is not there.
    const std::string results = slurp((kSource / "results/README.md").string());
    std::set<std::string> listed, present;
    const std::regex row(R"((^|\n)\| `([\w.-]+/?)[`/])");
    for (std::sregex_iterator it(results.begin(), results.end(), row), end; it != end; ++it) {
        std::string name = (*it)[2];
        if (!name.empty() && name.back() == '/') name.pop_back();
        listed.insert(name);
    }
    for (auto& f : fs::directory_iterator(kSource / "results")) {
        const std::string name = f.path().filename().string();
        if (name != "README.md" && name != "SCHEMA.md" && name[0] != '.') present.insert(name);
    }
    CHECK(listed == present);
}
