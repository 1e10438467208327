#include "atlas.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "canonical.h"
#include "certificate_db.h"
#include "drawing.h"
#include "error.h"
#include "generator.h"
#include "hex_mesh.h"
#include "local_mesh.h"
#include "mesh_picture.h"
#include "mesh_format.h"
#include "markup.h"
#include "paper_tables.h"
#include "reader.h"
#include "recipe_drawing.h"
#include "recipe_tree.h"
#include "signature.h"
#include "singular_graph.h"
#include "vtk_mesh.h"

namespace fs = std::filesystem;

namespace hexnode {

namespace {

struct Source {
    std::string tag;   ///< enumeration | paper | mesh | recipe
    std::string text;  ///< HTML-safe after escaping
    std::string link_key;  ///< for recipe: the type whose tree holds it
};

struct Entry {
    Triangulation t;  ///< canonical labels
    std::string key, signature, id;
    std::optional<TypeRow> row;  ///< absent for types the database does not hold
    RecipeTree tree;
    std::vector<Source> sources;
    long aut = 0;
    bool chiral = false;
    Classification cls;
};

std::string h(const std::string& s) { return xml_escape(s); }

/// "(1,3,3)" -> "1.3.3"
std::string signature_digits(const Signature& s) {
    std::string str = s.str();
    std::string out;
    for (char c : str.substr(1, str.size() - 2)) out += c == ',' ? '.' : c;
    return out;
}

/// Zero-padded counts, so that string order is the order of count vectors.
std::string signature_sort_key(const Signature& s) {
    std::string out;
    for (size_t i = 0; i < s.counts.size(); ++i) {
        char b[16];
        std::snprintf(b, sizeof b, "%s%04d", i ? "." : "", s.counts[i]);
        out += b;
    }
    return out;
}

const char* kCss = R"(/* hexnode atlas */
body { font-family: system-ui, sans-serif; margin: 0; color: #222; background: #fafafa; }
nav { background: #23364a; color: #dde; padding: 0.6em 1.2em; }
nav a { color: #fff; }
main { max-width: 1200px; margin: 0 auto; padding: 1em 1.2em 3em; }
h1 .cls { font-size: 0.6em; color: #666; font-weight: normal; }
table { border-collapse: collapse; background: #fff; }
th, td { border-bottom: 1px solid #ddd; padding: 0.25em 0.7em; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
th button { font: inherit; font-weight: bold; border: none; background: none; cursor: pointer; padding: 0; text-decoration: underline dotted; }
th[aria-sort="ascending"] button::after { content: " \2191"; }
th[aria-sort="descending"] button::after { content: " \2193"; }
.tag { display: inline-block; font-size: 0.8em; padding: 0 0.4em; margin: 0 0.2em 0.1em 0; border-radius: 3px; background: #e6ecf3; }
.tag.paper { background: #fde9c8; } .tag.mesh { background: #d8f0d8; } .tag.recipe { background: #eee; }
.cols { display: flex; flex-wrap: wrap; gap: 1.5em; align-items: flex-start; }
figure { margin: 0; } figure.drawing { max-width: 482px; } figure svg { max-width: 100%; height: auto; background: #fff; border: 1px solid #ddd; }
.tree { overflow-x: auto; } .tree svg { max-width: none; }
code, pre { font-family: ui-monospace, monospace; } pre { background: #fff; border: 1px solid #ddd; padding: 0.6em; overflow-x: auto; }
.legend span { display: inline-block; width: 1.5em; line-height: 1.5em; border-radius: 50%; border: 1px solid #000; color: #fff; text-align: center; font-size: 0.8em; margin: 0 0.2em 0 0.8em; }
)";

const char* kJs = R"(// hexnode atlas: sort the index by n or by signature. Click a column head
// (again to reverse); "#sort=signature" or "#sort=-n" in the address sorts
// on load.
(function () {
  var table = document.getElementById('types');
  if (!table) return;
  var body = table.tBodies[0];
  var rows = Array.prototype.slice.call(body.rows);
  var keys = {
    n: function (r) { return [Number(r.dataset.n), r.dataset.signature, Number(r.dataset.order)]; },
    signature: function (r) { return [r.dataset.signature, Number(r.dataset.n), Number(r.dataset.order)]; }
  };
  function cmp(a, b) {
    for (var i = 0; i < a.length; ++i) { if (a[i] < b[i]) return -1; if (a[i] > b[i]) return 1; }
    return 0;
  }
  function sort(by, desc) {
    var key = keys[by];
    rows.sort(function (x, y) { return cmp(key(x), key(y)) * (desc ? -1 : 1); });
    rows.forEach(function (r) { body.appendChild(r); });
    table.querySelectorAll('th[data-sort]').forEach(function (th) {
      if (th.dataset.sort === by) th.setAttribute('aria-sort', desc ? 'descending' : 'ascending');
      else th.removeAttribute('aria-sort');
    });
    table.dataset.sortedBy = (desc ? '-' : '') + by;
  }
  table.querySelectorAll('th[data-sort] button').forEach(function (b) {
    b.addEventListener('click', function () {
      var by = b.parentNode.dataset.sort, desc = table.dataset.sortedBy === by;
      sort(by, desc);
      history.replaceState(null, '', '#sort=' + (desc ? '-' : '') + by);
    });
  });
  var m = /^#sort=(-?)(n|signature)$/.exec(location.hash);
  if (m) sort(m[2], m[1] === '-');
})();
)";

std::string page(const std::string& title, const std::string& rel, const std::string& nav, const std::string& body, bool script) {
    std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                    h(title) + "</title>\n<link rel=\"stylesheet\" href=\"" + rel + "atlas.css\">\n</head>\n<body>\n<nav>" + nav +
                    "</nav>\n<main>\n" + body + "</main>\n";
    if (script) s += "<script src=\"" + rel + "atlas.js\"></script>\n";
    return s + "</body>\n</html>\n";
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw InputError("cannot write " + p.string());
}

std::string class_text(const Classification& c) {
    if (c.kind == TypeClass::curve) return "curve (valence " + std::to_string(c.valences.at(0)) + ")";
    return c.name();
}

/// The directory swap: dir.tmp-<pid> is filled, then renamed over dir.
class StagedDir {
public:
    explicit StagedDir(fs::path dir) : dir_(dir.has_filename() ? dir : dir.parent_path()) {  // "atlas/" -> "atlas"
        if (fs::exists(dir_) && !(fs::is_directory(dir_) && (fs::exists(dir_ / "atlas.json") || fs::is_empty(dir_))))
            throw InputError(dir_.string() + " exists and is not an atlas (no atlas.json): refusing to replace it");
        tmp_ = dir_;
        tmp_ += ".tmp-" + std::to_string(::getpid());
        std::error_code ec;
        fs::remove_all(tmp_, ec);
        if (!fs::create_directories(tmp_ / "types", ec) || ec)
            throw InputError("cannot create " + (tmp_ / "types").string() + ": " + ec.message());
    }
    ~StagedDir() {
        std::error_code ec;
        if (!done_) fs::remove_all(tmp_, ec);
    }
    const fs::path& path() const { return tmp_; }
    void commit() {
        fs::path old = dir_;
        old += ".old-" + std::to_string(::getpid());
        std::error_code ec;
        if (fs::exists(dir_)) fs::rename(dir_, old, ec);
        if (ec) throw InputError("cannot move the old atlas " + dir_.string() + " aside: " + ec.message());
        fs::rename(tmp_, dir_, ec);
        if (ec) {
            std::error_code back;
            if (fs::exists(old)) fs::rename(old, dir_, back);
            throw InputError("cannot rename " + tmp_.string() + " to " + dir_.string() + ": " + ec.message());
        }
        done_ = true;
        fs::remove_all(old, ec);
    }

private:
    fs::path dir_, tmp_;
    bool done_ = false;
};

/// Builds the atlas in stages: collect the types (each with its reasons),
/// decompose them (adding every type in a tree), number them, write.
class Builder {
public:
    Builder(CertificateDb& db, const AtlasOptions& o) : db_(db), o_(o), db_class_(db.meta("class").value_or("")) {}

    void collect_enumeration();
    void collect_paper();
    void collect_meshes();
    void decompose();
    void assign_ids();
    AtlasReport write(const std::string& dir);

private:
    CertificateDb& db_;
    const AtlasOptions& o_;
    const std::string db_class_;          // how the database was built, e.g. "n<=9 slack=2 minimal"
    std::map<std::string, Entry> types_;  // by key; std::map keeps references valid on insertion
    std::vector<Entry*> order_;           // index order: n, signature, key
    AtlasReport rep_;

    void progress(const std::string& s) const {
        if (o_.progress) o_.progress(s);
    }
    Entry& add(const Triangulation& any, Source src);
    std::string type_link(const std::string& key) const {
        const Entry& e = types_.at(key);
        return "<a href=\"" + h(e.id) + ".html\">" + h(e.signature) + "</a>";
    }
    nlohmann::json write_type(const fs::path& td, size_t idx);
    std::string index_body() const;
};

Entry& Builder::add(const Triangulation& any, Source src) {
    auto cf = canonical_form(any);
    auto [it, fresh] = types_.try_emplace(cf.key);
    Entry& e = it->second;
    if (fresh) {
        e.t = any.relabelled(cf.canon);
        e.key = cf.key;
        e.signature = signature_of(e.t).str();
        e.row = db_.type(cf.key);
        e.aut = cf.aut_order;
        e.chiral = map_symmetry(e.t).chiral;
        e.cls = classify(e.t);
    }
    for (auto& s : e.sources)
        if (s.tag == src.tag && s.text == src.text && s.link_key == src.link_key) return e;
    e.sources.push_back(std::move(src));
    return e;
}

void Builder::collect_enumeration() {
    std::map<int, long> claimed, held;
    for (auto& c : db_.claims()) claimed[c.n] = c.count;
    for (int n = 4; n <= o_.max_n; ++n)
        if (!claimed.count(n) || claimed[n] != static_cast<long>(a000109(n)))
            throw InputError("database " + db_.path() + " does not claim all " + std::to_string(a000109(n)) + " types with n = " +
                             std::to_string(n) + " (atlas --max-n " + std::to_string(o_.max_n) + " needs them)");
    progress("atlas: reading the database");
    for (auto& r : db_.all_types())
        if (r.n <= o_.max_n) {
            add(CertificateDb::decode(r), {"enumeration", "n \xe2\x89\xa4 " + std::to_string(o_.max_n), ""});
            ++held[r.n];
        }
    for (int n = 4; n <= o_.max_n; ++n)
        if (held[n] != static_cast<long>(a000109(n)))
            throw InputError("database " + db_.path() + " claims the types with n = " + std::to_string(n) + " complete but holds " +
                             std::to_string(held[n]));
    rep_.enumerated = static_cast<long>(types_.size());
}

void Builder::collect_paper() {
    // Generated, not read from the database, which need not hold them all.
    progress("atlas: the paper's types");
    for (auto& p : paper_signatures())
        for (auto& t : types_with_signature(parse_signature(p.signature))) add(t, {"paper", p.signature + ": " + p.where, ""});
    GeneratorOptions g;  // the 11 types with all valences <= 5 have n <= 12
    g.max_n = 12;
    g.max_degree = 5;
    generate(g, [&](const GeneratedMap& m) { add(m.to_triangulation(), {"paper", "Table 1: all valences \xe2\x89\xa4 5", ""}); });
}

void Builder::collect_meshes() {
    for (auto& path : o_.meshes) {
        progress("atlas: scanning " + path);
        HexMesh m = read_hex_mesh(path);
        check_faces(m);
        auto g = singular_graph(m);
        std::map<std::string, std::pair<Triangulation, long>> found;  // key -> (T(v), nodes)
        for (int v : g.nodes) {
            try {
                auto t = vertex_link(m, g, v);
                auto [it, fresh] = found.try_emplace(canonical_key(t), t, 0);
                ++it->second.second;
            } catch (const InputError& e) {
                rep_.warnings.push_back(path + ": node " + std::to_string(v) + " skipped: " + e.what());
            }
        }
        const std::string name = fs::path(path).filename().string();
        for (auto& [key, tc] : found)
            add(tc.first, {"mesh", name + ": " + std::to_string(tc.second) + (tc.second == 1 ? " node" : " nodes"), ""});
    }
}

void Builder::decompose() {
    std::set<std::string> done;
    for (bool grew = true; grew;) {
        grew = false;
        std::vector<std::string> todo;
        for (auto& [key, e] : types_)
            if (!done.count(key)) todo.push_back(key);
        for (auto& key : todo) {
            done.insert(key);
            Entry& e = types_.at(key);
            progress("atlas: decomposing " + e.signature);
            e.tree = recipe_tree(&db_, e.t);
            if (e.tree.found() && e.tree.source == "on the fly") ++rep_.on_the_fly;
            for (size_t i = 1; i < e.tree.nodes.size(); ++i) {
                grew |= !types_.count(e.tree.nodes[i].key);
                add(e.tree.nodes[i].t, {"recipe", "in the decomposition of ", key});
            }
        }
    }
}

void Builder::assign_ids() {
    // i numbers the types of a signature by key, over the database's types of
    // that signature and the atlas's (so ids stay when the atlas grows).
    std::map<std::string, std::set<std::string>> keys_of_signature;
    for (auto& [key, e] : types_) {
        auto& ks = keys_of_signature[e.signature];
        if (ks.empty())
            for (auto& r : db_.types_with_signature(e.signature)) ks.insert(r.key);
        ks.insert(key);
    }
    for (auto& [key, e] : types_) {
        const auto& ks = keys_of_signature[e.signature];
        char b[16];
        std::snprintf(b, sizeof b, "n%02d-", e.t.n());
        e.id = b + signature_digits(signature_of(e.t)) + "-" + std::to_string(std::distance(ks.begin(), ks.find(key)) + 1);
        order_.push_back(&e);
    }
    std::sort(order_.begin(), order_.end(), [](const Entry* a, const Entry* b) {
        if (a->t.n() != b->t.n()) return a->t.n() < b->t.n();
        auto sa = signature_of(a->t), sb = signature_of(b->t);
        if (sa != sb) return sa < sb;
        return a->key < b->key;
    });
}

/// Writes order_[idx]'s page, drawing and local mesh; returns its manifest record.
nlohmann::json Builder::write_type(const fs::path& td, size_t idx) {
    Entry& e = *order_[idx];
    write_text(td / (e.id + ".svg"), svg_drawing(e.t));
    bool have_vtk = false;
    long hexes = 0;
    std::string vtk_error;
    try {
        auto m = local_mesh(e.t);
        std::ostringstream vtk;
        write_vtk(m, vtk, "hexnode local mesh of " + e.signature + " key " + e.key);
        write_text(td / (e.id + ".vtk"), vtk.str());
        MeshPictureOptions po;
        po.size = 320;
        write_text(td / (e.id + "-mesh.svg"), svg_mesh_picture(m, po));
        have_vtk = true;
        hexes = static_cast<long>(m.hexes.size());
        ++rep_.local_meshes;
    } catch (const InputError& err) {
        vtk_error = err.what();
        rep_.no_local_mesh.push_back(e.id);
    }

    std::string nav = "<a href=\"../index.html\">hexnode atlas</a> \xe2\x80\xba n = " + std::to_string(e.t.n()) + " \xe2\x80\xba " + h(e.signature);
    if (idx > 0) nav += " \xc2\xb7 <a href=\"" + h(order_[idx - 1]->id) + ".html\" rel=\"prev\">previous</a>";
    if (idx + 1 < order_.size()) nav += " \xc2\xb7 <a href=\"" + h(order_[idx + 1]->id) + ".html\" rel=\"next\">next</a>";

    // Drawing and facts.
    std::string b = "<h1>" + h(e.signature) + " <span class=\"cls\">" + h(class_text(e.cls)) + "</span></h1>\n<div class=\"cols\">\n";
    b += "<figure class=\"drawing\">\n" + svg_drawing(e.t) + "<figcaption>Tutte drawing, one face outside; vertex colour and number: degree "
         "(edge valence). <a href=\"" + h(e.id) + ".svg\">SVG file</a></figcaption>\n</figure>\n";
    std::vector<int> degs;
    for (int v = 0; v < e.t.n(); ++v) degs.push_back(e.t.degree(v));
    std::sort(degs.rbegin(), degs.rend());
    std::string degtext;
    for (int d : degs) {
        if (!degtext.empty()) degtext += ' ';
        degtext += std::to_string(d);
    }
    auto fact = [&](const std::string& k, const std::string& v) { b += "<tr><th scope=\"row\">" + k + "</th><td>" + v + "</td></tr>\n"; };
    b += "<table class=\"facts\">\n";
    fact("signature", h(e.signature));
    fact("vertices n (mesh edges at the node)", std::to_string(e.t.n()));
    fact("triangles (hex corners at the node)", std::to_string(2 * e.t.n() - 4));
    fact("edges", std::to_string(3 * e.t.n() - 6));
    fact("degrees (valences)", degtext);
    fact("class", h(class_text(e.cls)));
    fact("|Aut|", std::to_string(e.aut));
    fact("chiral", e.chiral ? "yes (its mirror image is another map)" : "no");
    fact("canonical key (graph6, nauty)", "<code>" + h(e.key) + "</code>");
    if (e.row) {
        fact("database", h(name(e.row->status)) +
                             (e.row->rule == Rule::none || e.row->rule == Rule::leaf ? "" : " (rule " + h(name(e.row->rule)) + ")"));
        fact("Proposition 1's construction", h(name(e.row->prop1)));
    } else {
        fact("database", "not in " + h(db_.path()));
    }
    b += "</table>\n</div>\n";

    // Decomposition: the recipe as nested lists, then the tree.
    b += "<h2>Decomposition</h2>\n";
    if (!e.tree.found()) {
        b += "<p>No decomposition found (neither in the database nor by the quick search).</p>\n";
    } else if (e.tree.nodes[0].is_leaf()) {
        b += "<p>A leaf: " + h(e.tree.nodes[0].leaf) + ". Nothing to split.</p>\n";
    } else {
        std::string how;
        if (e.tree.source == "on the fly")
            how = "found on the fly (the exact search up to 9 vertices, Proposition 1's split first above), not necessarily the fewest";
        else if (db_class_.find("order=best") != std::string::npos)
            how = "from the " + h(e.tree.source) + ", built by <code>certify --order best</code> (" + h(db_class_) +
                  "): the best tree in the order quality bound, then fewest splits, then smallest largest valence, through "
                  "types within its bounds";
        else if (db_class_.find("order=splits") != std::string::npos || db_class_.find("minimal") != std::string::npos)
            how = "from the " + h(e.tree.source) + ", built by <code>certify --order splits</code> (" + h(db_class_) +
                  "): the fewest splits through types within its bounds";
        else
            how = "from the " + h(e.tree.source) + " (" + h(db_class_) + "; the first decomposition found, not necessarily the fewest)";
        b += "<p>" + std::to_string(e.tree.splits()) + " splits, depth " + std::to_string(e.tree.depth()) + "; " + how + ". Each split <code>T = T1 +k T2</code> cuts along a k-cycle (thick in the tree) and closes each side "
             "with a vertex of degree k; in the mesh it is a sheet inflation.</p>\n";
        std::function<void(int)> li = [&](int i) {
            const auto& n = e.tree.nodes[i];
            b += "<li>" + type_link(n.key);
            if (n.is_leaf()) {
                b += " " + h(n.leaf) + "</li>\n";
                return;
            }
            b += " = " + type_link(e.tree.nodes[n.left].key) + " +" + std::to_string(n.k) + " " + type_link(e.tree.nodes[n.right].key) + "\n<ul>\n";
            li(n.left);
            li(n.right);
            b += "</ul></li>\n";
        };
        b += "<ul class=\"recipe\">\n";
        li(0);
        RecipeDrawOptions ro;
        ro.box = 180;
        b += "</ul>\n<figure class=\"tree\">\n" + svg_recipe_tree(e.tree, ro) +
             "<figcaption>The decomposition tree: each split's cycle is drawn thick; T1 is on the left. "
             "As one SVG file: <code>hexnode draw-recipe</code> (below).</figcaption>\n</figure>\n";
    }

    // Where it is met, local mesh, data.
    b += "<h2>Where it is met</h2>\n<ul>\n";
    std::vector<const Entry*> in_trees_of;
    for (auto& s : e.sources) {
        if (s.tag == "recipe") {
            in_trees_of.push_back(&types_.at(s.link_key));
            continue;
        }
        b += "<li><span class=\"tag " + s.tag + "\">" + s.tag + "</span> " + h(s.text) + "</li>\n";
    }
    if (!in_trees_of.empty()) {
        std::sort(in_trees_of.begin(), in_trees_of.end(), [&](const Entry* x, const Entry* y) {
            return std::find(order_.begin(), order_.end(), x) < std::find(order_.begin(), order_.end(), y);
        });
        b += "<li><span class=\"tag recipe\">recipe</span> in the decomposition" + std::string(in_trees_of.size() > 1 ? "s" : "") + " of";
        for (size_t i = 0; i < in_trees_of.size(); ++i) b += (i ? ", " : " ") + type_link(in_trees_of[i]->key);
        b += "</li>\n";
    }
    b += "</ul>\n<h2>Local mesh</h2>\n";
    if (have_vtk)
        b += "<figure class=\"drawing\"><img src=\"" + h(e.id) + "-mesh.svg\" width=\"320\" height=\"344\" alt=\"the local mesh of " + h(e.signature) +
             "\"><figcaption>Its boundary shaded, the singular edges through the centre coloured by valence as the drawing colours degrees; the "
             "front faces translucent.</figcaption></figure>\n<p><a href=\"" + h(e.id) + ".vtk\" download>" + h(e.id) +
             ".vtk</a>: the star of a node of this type, " + std::to_string(hexes) +
             " hexahedra (one per triangle), legacy VTK for ParaView; hexnode scan finds this node in it.</p>\n";
    else
        b += "<p>No local mesh: " + h(vtk_error) + "</p>\n";
    b += "<h2>Data and commands</h2>\n<details><summary>plantri ascii code (canonical labels, counter-clockwise)</summary>\n<pre>" +
         h(serialise(e.t, Format::ascii)) + "</pre></details>\n";
    const std::string sel = "'" + e.signature + "' --key '" + e.key + "'";
    b += "<pre>hexnode draw " + h(sel) + " -o t.svg\nhexnode draw-recipe " + h(sel) + " -o tree.svg\nhexnode local-mesh " + h(sel) +
         " -o t.vtk\nhexnode splits '" + h(e.signature) + "'</pre>\n";
    write_text(td / (e.id + ".html"), page(e.signature + " \xc2\xb7 hexnode atlas", "../", nav, b, false));

    nlohmann::json j{{"id", e.id},           {"key", e.key},         {"n", e.t.n()},
                     {"signature", e.signature}, {"class", e.cls.str()}, {"aut", e.aut},
                     {"chiral", e.chiral},   {"page", "types/" + e.id + ".html"}, {"drawing", "types/" + e.id + ".svg"}};
    j["splits"] = e.tree.found() ? nlohmann::json(e.tree.splits()) : nlohmann::json(nullptr);
    j["tree_source"] = e.tree.source;
    j["local_mesh"] = have_vtk ? nlohmann::json("types/" + e.id + ".vtk") : nlohmann::json(nullptr);
    j["local_mesh_picture"] = have_vtk ? nlohmann::json("types/" + e.id + "-mesh.svg") : nlohmann::json(nullptr);
    j["sources"] = nlohmann::json::array();
    for (auto& s : e.sources)
        j["sources"].push_back({{"tag", s.tag}, {"text", s.text + (s.link_key.empty() ? "" : types_.at(s.link_key).signature)}});
    return j;
}

std::string Builder::index_body() const {
    std::map<int, long> count_n;
    std::map<std::string, long> count_tag;
    for (auto* e : order_) {
        ++count_n[e->t.n()];
        std::set<std::string> tags;
        for (auto& s : e->sources) tags.insert(s.tag);
        for (auto& t : tags) ++count_tag[t];
    }
    std::string b = "<h1>hexnode atlas: singular node types and their decompositions</h1>\n";
    b += "<p>A node of a hex mesh is described by its sphere triangulation T: one triangle per hex corner at the node, one vertex per "
         "mesh edge, of degree the edge's valence. This atlas lists " + std::to_string(order_.size()) + " types: all " +
         std::to_string(count_tag["enumeration"]) + " with n \xe2\x89\xa4 " + std::to_string(o_.max_n) + " vertices";
    if (o_.paper) b += ", the " + std::to_string(count_tag["paper"]) + " named in the paper (its nodes, recipes and Table 1)";
    if (!o_.meshes.empty()) b += ", the " + std::to_string(count_tag["mesh"]) + " met in " + std::to_string(o_.meshes.size()) + " hex meshes";
    b += ", and every type in their decompositions. Each links to its page: drawing, facts, decomposition tree and local mesh.</p>\n";
    b += "<p class=\"legend\">Vertices are coloured by degree (the edge's valence): <span style=\"background:#d62728\">3</span> red, "
         "<span style=\"background:#9e9e9e\">4</span> grey (regular), <span style=\"background:#2ca02c\">5</span> green, "
         "<span style=\"background:#1f5fbf\">6</span> blue for 6 and more. Trees from " + h(db_.path()) + ".</p>\n";
    b += "<p>Types per n:";
    for (auto& [n, c] : count_n) b += " " + std::to_string(n) + ": " + std::to_string(c) + ";";
    b.back() = '.';
    b += " Sort by clicking <em>n</em> or <em>signature</em>.</p>\n";
    b += "<table id=\"types\">\n<thead><tr><th data-sort=\"n\" aria-sort=\"ascending\"><button type=\"button\">n</button></th>"
         "<th data-sort=\"signature\"><button type=\"button\">signature</button></th><th>class</th><th>|Aut|</th><th>splits</th>"
         "<th>met in</th></tr></thead>\n<tbody>\n";
    for (size_t idx = 0; idx < order_.size(); ++idx) {
        const Entry& e = *order_[idx];
        std::set<std::string> tags;
        std::string met;
        for (auto& s : e.sources)
            if (tags.insert(s.tag).second) met += "<span class=\"tag " + s.tag + "\">" + s.tag + "</span>";
        b += "<tr class=\"type\" data-n=\"" + std::to_string(e.t.n()) + "\" data-signature=\"" + signature_sort_key(signature_of(e.t)) +
             "\" data-order=\"" + std::to_string(idx) + "\"><td class=\"num\">" + std::to_string(e.t.n()) + "</td><td><a href=\"types/" +
             h(e.id) + ".html\">" + h(e.signature) + "</a></td><td>" + h(class_text(e.cls)) + "</td><td class=\"num\">" +
             std::to_string(e.aut) + "</td><td class=\"num\">" + (e.tree.found() ? std::to_string(e.tree.splits()) : "?") + "</td><td>" +
             met + "</td></tr>\n";
    }
    b += "</tbody>\n</table>\n<p>Machine-readable: <a href=\"atlas.json\">atlas.json</a>. Regenerate with <code>hexnode atlas --db " +
         h(db_.path()) + " -o DIR</code>.</p>\n";
    return b;
}

AtlasReport Builder::write(const std::string& dir) {
    StagedDir out(dir);
    write_text(out.path() / "atlas.css", kCss);
    write_text(out.path() / "atlas.js", kJs);
    nlohmann::json manifest;
    manifest["generator"] = std::string("hexnode atlas ") + HEXNODE_VERSION;
    manifest["database"] = db_.path();
    manifest["max_n"] = o_.max_n;
    manifest["paper"] = o_.paper;
    manifest["meshes"] = nlohmann::json::array();
    for (auto& m : o_.meshes) manifest["meshes"].push_back(fs::path(m).filename().string());
    manifest["types"] = nlohmann::json::array();
    for (size_t idx = 0; idx < order_.size(); ++idx) {
        progress("atlas: page " + std::to_string(idx + 1) + "/" + std::to_string(order_.size()) + " " + order_[idx]->signature);
        manifest["types"].push_back(write_type(out.path() / "types", idx));
    }
    write_text(out.path() / "index.html", page("hexnode atlas", "", "hexnode atlas", index_body(), true));
    write_text(out.path() / "atlas.json", manifest.dump(1) + "\n");
    out.commit();
    rep_.types = static_cast<long>(order_.size());
    for (auto* e : order_) {
        std::set<std::string> tags;
        for (auto& s : e->sources) tags.insert(s.tag);
        rep_.paper += tags.count("paper");
        rep_.from_meshes += tags.count("mesh");
        rep_.from_recipes += tags.count("recipe");
    }
    return rep_;
}

}  // namespace

AtlasReport write_atlas(CertificateDb& db, const std::string& dir, const AtlasOptions& o) {
    kAtlasMaxN.check(o.max_n);
    Builder b(db, o);
    b.collect_enumeration();
    if (o.paper) b.collect_paper();
    b.collect_meshes();
    b.decompose();
    b.assign_ids();
    return b.write(dir);
}

}  // namespace hexnode
