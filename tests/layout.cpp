// The repository's structure, as docs/architecture.md's "Code map" states it: every
// header of src/ is listed, every #include of src/ between library files is
// one the map allows, the include graph has no cycles, and verify/ includes
// nothing from src/.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path root = HEXNODE_SOURCE_DIR;

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The quoted includes of a file, with any folder: "name.h" and
/// "../src/name.h" -> name (and, with `paths`, the whole quoted path).
std::set<std::string> includes(const fs::path& p, std::set<std::string>* paths = nullptr) {
    std::set<std::string> out;
    static const std::regex inc(R"re(#\s*include\s*"((?:[^"/]*/)*([A-Za-z_0-9]+)\.h)")re");
    const std::string text = slurp(p);
    for (std::sregex_iterator it(text.begin(), text.end(), inc), end; it != end; ++it) {
        out.insert((*it)[2]);
        if (paths) paths->insert((*it)[1]);
    }
    return out;
}

/// The Code map's rows: header name -> the names it may use.
std::map<std::string, std::set<std::string>> code_map() {
    std::map<std::string, std::set<std::string>> map;
    const std::string readme = slurp(root / "docs/architecture.md");
    const auto at = readme.find("## Code map");
    REQUIRE(at != std::string::npos);
    std::istringstream in(readme.substr(at));
    static const std::regex row(R"re(^\| `([a-z_0-9]+)\.h` \| [^|]* \| ([^|]*) \|$)re");
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        std::set<std::string> uses;
        std::istringstream list(m[2].str());
        std::string item;
        while (std::getline(list, item, ',')) {
            item.erase(0, item.find_first_not_of(' '));
            item.erase(item.find_last_not_of(' ') + 1);
            if (!item.empty() && item != "—") uses.insert(item);
        }
        map[m[1]] = uses;
    }
    return map;
}

}  // namespace

TEST_CASE("layout: the code map (docs/architecture.md) lists every header and every include it allows", "[layout]") {
    const auto map = code_map();
    std::set<std::string> headers;
    for (auto& f : fs::directory_iterator(root / "src"))
        if (f.path().extension() == ".h") headers.insert(f.path().stem().string());
    std::set<std::string> listed;
    for (auto& [h, uses] : map) listed.insert(h);
    CHECK(listed == headers);
    for (auto& h : headers) {
        std::set<std::string> used;
        for (auto ext : {".h", ".cpp"}) {
            const fs::path p = root / "src" / (h + ext);
            if (fs::exists(p))
                for (auto& i : includes(p))
                    if (i != h) used.insert(i);
        }
        INFO("src/" << h << ".h and .cpp");
        const auto it = map.find(h);
        if (it == map.end()) continue;
        for (auto& u : used) {
            INFO("includes " << u << ".h");
            CHECK(it->second.count(u) == 1);
        }
    }
}

TEST_CASE("layout: the library's include graph has no cycles", "[layout]") {
    const auto map = code_map();
    std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
    std::vector<std::string> path;
    std::function<void(const std::string&)> visit = [&](const std::string& h) {
        if (state[h] == 2) return;
        if (state[h] == 1) {
            std::string cycle;
            for (auto& p : path) cycle += p + " -> ";
            FAIL("include cycle: " << cycle << h);
        }
        state[h] = 1;
        path.push_back(h);
        if (map.count(h))
            for (auto& u : map.at(h)) visit(u);
        path.pop_back();
        state[h] = 2;
    };
    for (auto& [h, uses] : map) visit(h);
    // Every header a row may use has a row of its own (else its includes
    // would go unchecked), but for the one CMake generates in the build
    // (it includes nothing), and the walk finished every one.
    const std::set<std::string> generated{"git_commit"};
    std::set<std::string> named;
    for (auto& [h, uses] : map) {
        named.insert(h);
        for (auto& u : uses) {
            INFO(h << ".h may use " << u << ".h, which has no row");
            CHECK((map.count(u) == 1 || (generated.count(u) == 1 && !fs::exists(root / "src" / (u + ".h")))));
            named.insert(u);
        }
    }
    CHECK(state.size() == named.size());
    for (auto& [h, s] : state) CHECK(s == 2);
}

TEST_CASE("layout: the verifier includes nothing from src/", "[layout]") {
    std::set<std::string> library;
    for (auto& f : fs::directory_iterator(root / "src"))
        if (f.path().extension() == ".h") library.insert(f.path().stem().string());
    for (auto& f : fs::directory_iterator(root / "verify")) {
        if (f.path().extension() != ".h" && f.path().extension() != ".cpp") continue;
        INFO(f.path().string());
        std::set<std::string> paths;
        for (auto& i : includes(f.path(), &paths)) CHECK(library.count(i) == 0);
        for (auto& q : paths) {
            INFO("includes \"" << q << "\"");
            CHECK(q.find('/') == std::string::npos);  // only verify/'s own headers
        }
    }
}
