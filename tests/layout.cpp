// The repository's structure, as docs/architecture.md's "Code map" states it:
// src/ is one folder per library, each a hexnode_library() call in
// CMakeLists.txt using exactly the libraries its row names; every header is
// listed; every #include of a library file stays inside its library or goes
// to one its row reaches; neither libraries nor headers include in a cycle;
// verify/ includes nothing from src/.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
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
/// "../src/core/name.h" -> name (and, with `paths`, the whole quoted path).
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

/// "a, b" or "—" -> {a, b} or {}.
std::set<std::string> list_of(const std::string& text) {
    std::set<std::string> out;
    std::istringstream list(text);
    std::string item;
    while (std::getline(list, item, ',')) {
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        if (!item.empty() && item != "—") out.insert(item);
    }
    return out;
}

/// The Code map's tables: library -> the libraries it uses (its row), and
/// header ("core/error") -> its library.
struct CodeMap {
    std::map<std::string, std::set<std::string>> uses;
    std::map<std::string, std::string> header_library;
};

CodeMap code_map() {
    CodeMap map;
    const std::string doc = slurp(root / "docs/architecture.md");
    const auto at = doc.find("## Code map");
    REQUIRE(at != std::string::npos);
    std::istringstream in(doc.substr(at, doc.find("\n## ", at + 1) - at));
    static const std::regex library_row(R"re(^\| `([a-z_0-9]+)` \| [^|]* \| [^|]* \| ([^|]*) \|$)re");
    static const std::regex header_row(R"re(^\| `(([a-z_0-9]+)/[a-z_0-9]+)\.h` \| [^|]* \|$)re");
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_match(line, m, library_row)) map.uses[m[1]] = list_of(m[2]);
        else if (std::regex_match(line, m, header_row)) map.header_library[m[1]] = m[2];
    }
    return map;
}

/// The libraries a library may include from: itself and every one its
/// row reaches (CMake's PUBLIC links put their headers on its path).
std::set<std::string> reach(const CodeMap& map, const std::string& library) {
    std::set<std::string> out{library};
    std::function<void(const std::string&)> walk = [&](const std::string& l) {
        if (!map.uses.count(l)) return;
        for (auto& u : map.uses.at(l))
            if (out.insert(u).second) walk(u);
    };
    walk(library);
    return out;
}

/// Fails with the cycle when the graph has one; else every node is done.
void check_acyclic(const std::map<std::string, std::set<std::string>>& graph, const char* what) {
    std::map<std::string, int> state;  // absent new, 1 on the path, 2 done
    std::vector<std::string> path;
    std::function<void(const std::string&)> visit = [&](const std::string& v) {
        if (state[v] == 2) return;
        if (state[v] == 1) {
            std::string cycle;
            for (auto& p : path) cycle += p + " -> ";
            FAIL(what << " cycle: " << cycle << v);
        }
        state[v] = 1;
        path.push_back(v);
        if (graph.count(v))
            for (auto& u : graph.at(v)) visit(u);
        path.pop_back();
        state[v] = 2;
    };
    for (auto& [v, out] : graph) visit(v);
    for (auto& [v, s] : state) CHECK(s == 2);
}

/// The headers in src/, as "library/name".
std::set<std::string> headers_in_src() {
    std::set<std::string> out;
    for (auto& f : fs::recursive_directory_iterator(root / "src"))
        if (f.path().extension() == ".h")
            out.insert(fs::relative(f.path(), root / "src").replace_extension().string());
    return out;
}

}  // namespace

TEST_CASE("layout: src/ has one folder per library of the code map, and every header a row", "[layout]") {
    const auto map = code_map();
    std::set<std::string> folders, libraries;
    for (auto& f : fs::directory_iterator(root / "src")) {
        INFO(f.path().string());
        CHECK(f.is_directory());  // nothing loose in src/
        folders.insert(f.path().filename().string());
    }
    for (auto& [l, uses] : map.uses) libraries.insert(l);
    CHECK(folders == libraries);
    CHECK(libraries.size() >= 5);
    std::set<std::string> listed;
    for (auto& [h, l] : map.header_library) {
        INFO(h);
        CHECK(map.uses.count(l) == 1);
        listed.insert(h);
    }
    CHECK(listed == headers_in_src());
}

TEST_CASE("layout: CMakeLists.txt builds each library from its folder, using what its row names", "[layout]") {
    const auto map = code_map();
    const std::string cmake = slurp(root / "CMakeLists.txt");
    static const std::regex call(R"re(\nhexnode_library\(([a-z_0-9]+)\s+SOURCES([^)]*?)(?:\s+USES([^)]*?))?(?:\s+PRIVATE[^)]*?)?(?:\s+PUBLIC[^)]*?)?\s*\))re");
    std::set<std::string> built;
    for (std::sregex_iterator it(cmake.begin(), cmake.end(), call), end; it != end; ++it) {
        const std::string l = (*it)[1];
        INFO("hexnode_library(" << l << ")");
        built.insert(l);
        std::set<std::string> sources, uses;
        std::istringstream s((*it)[2].str()), u((*it)[3].str());
        for (std::string w; s >> w;) sources.insert(w);
        for (std::string w; u >> w;) {
            CHECK(w.rfind("hexnode_", 0) == 0);
            uses.insert(w.substr(std::string("hexnode_").size()));
        }
        REQUIRE(map.uses.count(l) == 1);
        CHECK(uses == map.uses.at(l));
        std::set<std::string> in_folder;
        for (auto& f : fs::directory_iterator(root / "src" / l))
            if (f.path().extension() == ".cpp") in_folder.insert(f.path().filename().string());
        CHECK(sources == in_folder);
    }
    std::set<std::string> libraries;
    for (auto& [l, uses] : map.uses) libraries.insert(l);
    CHECK(built == libraries);
}

TEST_CASE("layout: every #include of src/ stays in its library or goes to one its row reaches", "[layout]") {
    const auto map = code_map();
    std::map<std::string, std::string> library_of;  // "error" -> "core"
    for (auto& [h, l] : map.header_library) library_of[fs::path(h).filename().string()] = l;
    const std::set<std::string> generated{"git_commit"};  // written by CMake, into the build
    std::map<std::string, std::set<std::string>> graph;   // header -> headers its pair includes
    for (auto& f : fs::recursive_directory_iterator(root / "src")) {
        const auto ext = f.path().extension();
        if (ext != ".h" && ext != ".cpp") continue;
        const std::string library = f.path().parent_path().filename().string();
        const std::string name = f.path().stem().string();
        const auto allowed = reach(map, library);
        INFO(fs::relative(f.path(), root).string());
        std::set<std::string> paths;
        for (auto& i : includes(f.path(), &paths)) {
            INFO("includes " << i << ".h");
            if (generated.count(i)) {
                CHECK(library == "certify");  // the only library with the generated folder on its path
                continue;
            }
            REQUIRE(library_of.count(i) == 1);
            CHECK(allowed.count(library_of.at(i)) == 1);
            if (i != name) graph[name].insert(i);
        }
        for (auto& q : paths) {
            INFO("includes \"" << q << "\"");
            CHECK(q.find('/') == std::string::npos);  // by name, found through the library's path
        }
    }
    check_acyclic(graph, "include");
    check_acyclic(map.uses, "library");
}

TEST_CASE("layout: the verifier includes nothing from src/", "[layout]") {
    std::set<std::string> library;
    for (auto& h : headers_in_src()) library.insert(fs::path(h).filename().string());
    REQUIRE(library.count("triangulation") == 1);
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
