// The HTML atlas: contents, valid HTML, no broken links, a real browser.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "atlas.h"
#include "certificate_db.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "hex_mesh.h"
#include "local_mesh.h"
#include "vtk_mesh.h"

using namespace hexnode;
namespace fs = std::filesystem;

namespace {

const std::string kDb = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";  // as results/atlas

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

size_t count(const std::string& s, const std::string& what) {
    size_t c = 0;
    for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++c;
    return c;
}

/// The atlas of the committed database (n <= 9, the paper's types, and the
/// local mesh of the icosahedron as a "mesh"), built once for these tests.
const std::string& atlas_dir() {
    static const std::string dir = [] {
        const std::string d = fixtures::temp_dir();
        std::ofstream vtk(d + "/ico.vtk");
        write_vtk(local_mesh(fixtures::from(fixtures::gyroelongated_bipyramid(5))), vtk, "icosahedron");
        vtk.close();
        CertificateDb db(kDb, DbAccess::read_only);
        AtlasOptions o;
        o.meshes = {d + "/ico.vtk"};
        write_atlas(db, d + "/atlas", o);
        return d + "/atlas";
    }();
    return dir;
}

std::vector<fs::path> files_with(const std::string& dir, const std::string& ext) {
    std::vector<fs::path> out;
    for (auto& f : fs::recursive_directory_iterator(dir))
        if (f.path().extension() == ext) out.push_back(f.path());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("atlas: the types, their reasons and files, exactly", "[atlas]") {
    CertificateDb db(kDb, DbAccess::read_only);
    AtlasOptions o;
    o.paper = false;
    auto r = write_atlas(db, fixtures::temp_dir() + "/a", o);
    CHECK(r.types == 75);  // n <= 9 and two types with n = 10 in their best trees
    CHECK(r.enumerated == 73);
    CHECK(r.from_recipes == 18);
    CHECK(r.on_the_fly == 0);
    CHECK(r.local_meshes == 75);

    auto j = nlohmann::json::parse(slurp(atlas_dir() + "/atlas.json"));
    REQUIRE(j["types"].size() == 78);
    std::map<int, long> per_n;
    std::set<std::string> ids, keys;
    std::map<std::string, std::set<std::string>> tags_of;
    for (auto& t : j["types"]) {
        ++per_n[t["n"].get<int>()];
        ids.insert(t["id"].get<std::string>());
        keys.insert(t["key"].get<std::string>());
        for (auto& s : t["sources"]) tags_of[t["signature"].get<std::string>()].insert(s["tag"].get<std::string>());
        for (const char* f : {"page", "drawing", "local_mesh", "local_mesh_picture"})
            if (!t[f].is_null()) CHECK(fs::exists(atlas_dir() + "/" + t[f].get<std::string>()));
    }
    CHECK(ids.size() == 78);
    CHECK(keys.size() == 78);
    for (int n = 4; n <= 9; ++n) CHECK(per_n[n] == static_cast<long>(a000109(n)));
    CHECK(per_n == std::map<int, long>{{4, 1}, {5, 1}, {6, 2}, {7, 5}, {8, 14}, {9, 50}, {10, 3}, {11, 1}, {12, 1}});
    CHECK(tags_of["(0,0,12)"] == std::set<std::string>{"paper", "mesh"});
    CHECK(tags_of["(4,0,0)"] == std::set<std::string>{"enumeration", "paper"});
    CHECK(tags_of["(0,2,8,1)"].count("paper") == 1);
    for (auto& t : j["types"]) {
        // the database's best trees (the icosahedron's is the paper's recipe: 9 splits, valence-5 curves)
        if (t["signature"] == "(0,0,12)") CHECK(t["tree_source"] == "database " + kDb);
        if (t["signature"] == "(0,0,12)") CHECK(t["splits"] == 9);
        if (t["signature"] == "(0,2,8)") CHECK(t["splits"] == 5);  // the paper's five inflations
        if (t["signature"] == "(2,0,6)") CHECK(t["splits"] == 4);  // the paper needs seven
    }
    CHECK(fs::exists(atlas_dir() + "/types/n07-1.3.3-1.html"));
    CHECK(fs::exists(atlas_dir() + "/types/n12-0.0.12-1.vtk"));
    // The icosahedron's local mesh, rendered: its twelve valence-5 edges and the node.
    const std::string picture = slurp(atlas_dir() + "/types/n12-0.0.12-1-mesh.svg");
    CHECK(count(picture, "<title>valence 5</title>") == 12);
    CHECK(count(picture, "<circle ") == 1);
    CHECK(count(picture, "<polygon ") == 60);  // 20 hexes x 3 boundary faces each
}

TEST_CASE("atlas: the index lists every type once, pages show drawing and tree", "[atlas]") {
    const auto index = slurp(atlas_dir() + "/index.html");
    CHECK(count(index, "<tr class=\"type\"") == 78);
    CHECK(files_with(atlas_dir() + "/types", ".html").size() == 78);
    const auto page = slurp(atlas_dir() + "/types/n09-0.3.6-1.html");
    CHECK(count(page, "<svg ") == 2);  // the drawing and the tree
    CHECK(page.find("<li><a href=\"n09-0.3.6-1.html\">(0,3,6)</a> = <a href=\"n08-0.4.4-1.html\">(0,4,4)</a> +5 <a href=\"n08-0.4.4-1.html\">(0,4,4)</a>") !=
          std::string::npos);
    CHECK(page.find("3 splits, depth 2") != std::string::npos);
    CHECK(page.find("<code>HEutZhj</code>") != std::string::npos);
    const auto leaf = slurp(atlas_dir() + "/types/n06-0.6.0-1.html");
    CHECK(leaf.find("A leaf: regular.") != std::string::npos);
    CHECK(count(leaf, "<svg ") == 1);
}

TEST_CASE("atlas: every page is valid HTML (HTML Tidy, no warnings)", "[atlas]") {
    std::string out;
    if (fixtures::run("tidy -v", out) != 0) FAIL("HTML Tidy is missing: apt-get install tidy (README, Quick start)");
    auto pages = files_with(atlas_dir(), ".html");
    REQUIRE(pages.size() == 79);
    for (auto& p : pages) {
        INFO(p.string());
        CHECK(slurp(p).rfind("<!DOCTYPE html>\n<html lang=\"en\">", 0) == 0);
        std::string msg;
        CHECK(fixtures::run("tidy -q -e '" + p.string() + "' 2>&1", msg) == 0);
        CHECK(msg.empty());
    }
}

TEST_CASE("atlas: no broken links, no network", "[atlas]") {
    const std::regex attr("(?:href|src)=\"([^\"]*)\"");
    long links = 0;
    for (const char* ext : {".html", ".svg"})
        for (auto& p : files_with(atlas_dir(), ext)) {
            const auto text = slurp(p);
            for (auto it = std::sregex_iterator(text.begin(), text.end(), attr); it != std::sregex_iterator(); ++it) {
                std::string target = (*it)[1];
                INFO(p.string() << " links to " << target);
                CHECK(target.find("://") == std::string::npos);
                CHECK(!target.empty());
                std::string frag;
                if (auto h = target.find('#'); h != std::string::npos) frag = target.substr(h + 1), target.resize(h);
                const fs::path file = target.empty() ? p : p.parent_path() / target;
                CHECK(fs::is_regular_file(file));
                if (!frag.empty() && fs::is_regular_file(file)) CHECK(slurp(file).find("id=\"" + frag + "\"") != std::string::npos);
                ++links;
            }
        }
    CHECK(links > 1000);  // every page links the index, its neighbours, its recipe types and files
}

TEST_CASE("atlas: deterministic, replaces only an atlas, names bad requests", "[atlas][errors]") {
    CertificateDb db(kDb, DbAccess::read_only);
    const auto d = fixtures::temp_dir();
    AtlasOptions o;
    o.max_n = 6;
    write_atlas(db, d + "/x", o);
    const auto first = slurp(d + "/x/index.html");
    write_atlas(db, d + "/x", o);  // replaces the old atlas as a whole
    CHECK(slurp(d + "/x/index.html") == first);
    CHECK(!fs::exists(d + "/x.tmp-" + std::to_string(::getpid())));

    fs::create_directories(d + "/precious");
    std::ofstream(d + "/precious/thesis.tex") << "x";
    CHECK_THROWS_WITH(write_atlas(db, d + "/precious", o), Catch::Contains("is not an atlas"));
    CHECK(fs::exists(d + "/precious/thesis.tex"));

    o.max_n = 13;
    CHECK_THROWS_WITH(write_atlas(db, d + "/y", o), Catch::Contains("4..12"));
    o.max_n = 9;
    o.meshes = {d + "/missing.vtk"};
    CHECK_THROWS_AS(write_atlas(db, d + "/y", o), InputError);
    CHECK(!fs::exists(d + "/y"));

    // A database that holds only n <= 6 cannot give the n <= 9 atlas.
    CertificateDb small(d + "/small.sqlite", DbAccess::create);
    small.claim_complete({4, 1, 0});
    o.meshes.clear();
    CHECK_THROWS_WITH(write_atlas(small, d + "/y", o), Catch::Contains("does not claim all"));
}

TEST_CASE("atlas: headless Chromium renders the index and a type page", "[atlas][browser]") {
    std::string out;
    if (fixtures::run("command -v chromium", out) != 0) FAIL("Chromium is missing: apt-get install chromium (README, Quick start)");
    const auto d = fixtures::temp_dir();
    const std::string a = fs::absolute(atlas_dir()).string();
    // A harness page reads the two pages through iframes once everything
    // (scripts included) has run, and writes what it saw into its own DOM.
    std::ofstream(d + "/harness.html") << R"(<!DOCTYPE html><html><body>
<iframe id="a" src="file://)" << a << R"(/index.html#sort=-signature"></iframe>
<iframe id="b" src="file://)" << a << R"(/types/n09-0.3.6-1.html"></iframe>
<script>
window.addEventListener('load', function () {
  var r = {};
  try {
    var d = document.getElementById('a').contentDocument;
    var rows = d.querySelectorAll('#types tbody tr.type');
    r.rows = rows.length;
    r.first = rows[0].cells[1].textContent;
    r.last = rows[rows.length - 1].cells[1].textContent;
    r.sorted = d.getElementById('types').dataset.sortedBy || '';
    var p = document.getElementById('b').contentDocument;
    r.svgs = Array.prototype.map.call(p.querySelectorAll('main svg'), function (s) {
      var b = s.getBBox();
      return [s.querySelectorAll('circle').length, Math.round(b.width), Math.round(b.height)];
    });
  } catch (e) { r.error = String(e); }
  var out = document.createElement('pre');
  out.id = 'result';
  out.textContent = JSON.stringify(r);
  document.body.appendChild(out);
});
</script></body></html>
)";
    const std::string cmd = "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
                            "--disable-extensions --disable-dev-shm-usage --no-first-run --allow-file-access-from-files --user-data-dir='" +
                            d + "/profile' --virtual-time-budget=10000 --dump-dom 'file://" + d + "/harness.html' 2>/dev/null";
    REQUIRE(fixtures::run(cmd, out) == 0);
    std::smatch m;
    REQUIRE(std::regex_search(out, m, std::regex("<pre id=\"result\">(.*)</pre>")));
    auto r = nlohmann::json::parse(m[1].str());
    INFO(r.dump());
    CHECK(!r.contains("error"));
    CHECK(r["rows"] == 78);
    CHECK(r["sorted"] == "-signature");  // the script ran: sorted by signature, descending
    CHECK(r["first"] == "(4,1,0,2,2)");
    CHECK(r["last"] == "(0,0,12)");
    REQUIRE(r["svgs"].size() == 2);
    CHECK(r["svgs"][0][0] == 9);   // the drawing of (0,3,6): nine vertices
    CHECK(r["svgs"][1][0] == 9 + 8 + 8 + 4 * 7);  // the tree: (0,3,6), two (0,4,4), four (0,5,2)
    for (auto& s : r["svgs"]) {
        CHECK(s[1].get<int>() > 100);  // rendered, not empty
        CHECK(s[2].get<int>() > 100);
    }
}
