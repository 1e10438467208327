#include "paper_tables.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "canonical.h"
#include "generator.h"
#include "proposition1.h"
#include "recipe.h"
#include "recipe_tree.h"
#include "split_orbits.h"
#include "tree_order.h"
#include "error.h"
#include "minimal_tree.h"
#include "signature.h"

namespace hexnode {

namespace {

std::string fmt3(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", x);
    return b;
}

std::string fmt4(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", x);
    return b;
}

/// The curve valence of a leaf signature ("regular" for the octahedron).
std::string leaf_name(const std::string& sig) {
    auto s = parse_signature(sig);
    for (size_t i = 0; i < s.counts.size(); ++i)
        if (i != 1 && s.counts[i] == 2) return std::to_string(i + 3);
    return "regular";
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) {
        if (i) s += sep;
        s += v[i];
    }
    return s;
}

/// First split of a certified type, in recipe notation.
std::string db_recipe(CertificateDb& db, const TypeRow& r) {
    if (r.status == TypeStatus::leaf) return "leaf";
    auto s = db.split_of(r.key);
    if (!s) return name(r.status);
    auto a = db.type(s->child1), b = db.type(s->child2);
    if (!a || !b) throw InputError("database: a child of " + r.key + " is missing");
    return r.signature + " = " + a->signature + " +" + std::to_string(s->k) + " " + b->signature;
}

/// Leaf curve valences of the stored tree below key (recipe_tree.h reads it).
void db_leaves(CertificateDb& db, const std::string& key, std::vector<std::string>& out) {
    for (const auto& x : database_tree(db, key).nodes)
        if (x.is_leaf()) out.push_back(leaf_name(x.signature));
}

std::string sorted_leaves(std::vector<std::string> v) {
    std::sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) {
        return a.size() != b.size() ? a.size() < b.size() : a < b;
    });
    return join(v, ", ");
}

struct PaperNode {
    std::string signature, recipe, recipe_source;
    int inflations;
    std::string bound;  ///< its Table 1 upper bound after decomposition
};

// The paper's recipes and inflation counts (sections 3-4 and figure captions).
const std::vector<PaperNode>& paper_nodes() {
    static const std::vector<PaperNode> v{
        {"(4,0,0)", "(4,0,0)=(2,3,0)+4(2,3,0)", "Fig. 4 (two valence-3 curves)", 1, "0.866"},
        {"(2,2,2)", "(2,2,2)=(2,3,0)+4(0,5,2)", "Fig. 4 (valence-3 and valence-5 curves; k forced by the sizes)", 1, "0.866"},
        {"(0,4,4)", "(0,4,4)=(0,5,2)+4(0,5,2)", "Fig. 4 (two valence-5 curves; k forced by the sizes)", 1, "0.951"},
        {"(1,3,3)", "", "Fig. 5 (two inflations; curves 3, 5, 5; no recipe given)", 2, "0.866"},
        {"(0,3,6)", "(0,3,6)=(0,4,4)+5(0,4,4)", "Sec. 3", 3, "0.951"},
        {"(0,2,8)", "(0,2,8)=(0,3,6)+5(0,4,4)", "Sec. 3", 5, "0.951"},
        {"(2,0,6)", "(2,0,6)=(1,3,3)+4(1,3,3)", "Sec. 3", 7, "0.866"},
        {"(0,0,12)", "(0,0,12)=(0,2,8,1)+6(0,4,4,1)", "Sec. 3", 7, "0.951"},
    };
    return v;
}

}  // namespace

std::vector<PaperSignature> paper_signatures() {
    std::vector<PaperSignature> out;
    auto add = [&](const std::string& sig, const std::string& where) {
        for (auto& p : out)
            if (p.signature == sig) return;
        out.push_back({sig, where});
    };
    for (auto& p : paper_nodes()) add(p.signature, "node (" + p.recipe_source + ")");
    for (auto& p : paper_nodes()) {
        if (p.recipe.empty()) continue;
        auto r = parse_recipe(p.recipe);
        add(r.left.str(), "in the recipe of " + p.signature);
        add(r.right.str(), "in the recipe of " + p.signature);
    }
    return out;
}

namespace {

Table table1(CertificateDb& db, int threads) {
    Table t;
    t.id = "table1_valence5";
    t.title = "The 11 types with all valences <= 5";
    t.columns = {"signature", "n", "|Aut|", "class", "paper's recipe", "confirmed", "paper's inflations", "paper's bound",
                 "hexnode's recipe (database)", "splits", "curves at the leaves", "quality bound", "exact",
                 "fewest splits (any bound)", "best bound reachable"};
    std::vector<TypeRow> rows;
    for (auto& r : db.all_types())
        if (r.max_valence <= 5) rows.push_back(r);
    if (rows.size() != 11) throw InputError("database holds " + std::to_string(rows.size()) + " of the 11 types with valences <= 5");
    std::sort(rows.begin(), rows.end(), [](const TypeRow& a, const TypeRow& b) {
        return a.n != b.n ? a.n < b.n : a.signature > b.signature;
    });
    std::map<std::string, PaperNode> paper;
    for (auto& p : paper_nodes()) paper[p.signature] = p;
    for (auto& r : rows) {
        std::vector<std::string> row{r.signature, std::to_string(r.n), std::to_string(r.aut), name(r.cls)};
        auto p = paper.find(r.signature);
        if (r.status == TypeStatus::leaf) {
            const std::string q = fmt3(leaf_quality(CertificateDb::decode(r)));
            row.insert(row.end(), {"leaf", "", "0", "", "leaf", "0", leaf_name(r.signature), q, "yes", "0", q});
            t.rows.push_back(row);
            continue;
        }
        if (p == paper.end()) throw InputError("no paper entry for " + r.signature);
        if (p->second.recipe.empty()) {
            row.push_back("—");
            row.push_back("");
        } else {
            auto rec = parse_recipe(p->second.recipe);
            auto c = check_recipe(rec, threads);
            rec.k = c.k;
            row.push_back(rec.str());
            row.push_back(c.exists ? "yes" : "no");
        }
        row.push_back(std::to_string(p->second.inflations));
        row.push_back(p->second.bound);
        // The database's tree, and what the search says of it.
        const RecipeTree tree = database_tree(db, r.key);
        std::vector<std::string> leaves;
        db_leaves(db, r.key, leaves);
        row.push_back(db_recipe(db, r));
        row.push_back(std::to_string(r.tree_size));
        row.push_back(sorted_leaves(leaves));
        row.push_back(fmt3(tree.quality_bound()));
        const auto ann = db.annotation(r.key);
        row.push_back(!ann ? "not claimed" : r.tree_size == ann->optimum ? "yes" : "gap " + std::to_string(r.tree_size - ann->optimum));
        // The exact trade-off, searched now within the database's universe.
        MinimalOptions mo;
        mo.max_vertices = std::max(12, r.n);
        const auto pareto = pareto_trees(CertificateDb::decode(r), mo);
        if (pareto.empty()) throw InputError("no decomposition of " + r.signature + " within 12 splits");
        row.push_back(std::to_string(pareto.back().tree.cost) + " (bound " + fmt3(pareto.back().quality) + ")");
        const int c = pareto.front().tree.cost;
        row.push_back(fmt3(pareto.front().quality) + " (" + std::to_string(c) + (c == 1 ? " split)" : " splits)"));
        t.rows.push_back(row);
    }
    t.notes = {"paper's recipe: as printed, or read off the figure captions (source per node: "
               "(4,0,0), (2,2,2), (0,4,4): Fig. 4; (1,3,3): Fig. 5, no recipe given; the others: Sec. 3); "
               "confirmed: hexnode check-recipe finds such a split (exhaustive search); paper's bound: its Table 1 upper bound "
               "after decomposition.",
               "hexnode's recipe: the stored tree of the database, best in the order of certify --order best (quality bound, "
               "then fewest splits, then smallest largest valence); splits, curves at the leaves and quality bound (the smallest "
               "sin(2 pi/k) over the leaf curves) are that tree's; exact: yes when no tree with the same bound within the "
               "database's universe has fewer splits (the annotation of certify's second Knuth run), else the gap.",
               "fewest splits (any bound) and best bound reachable: the two ends of the exact trade-off (hexnode minimal --all, "
               "iterative deepening A* with the defect lower bound) within the universe of types with at most max(12, n) "
               "vertices."};
    return t;
}

Table table2(CertificateDb& db) {
    Table t;
    t.id = "table2_valence6";
    t.title = "The valence-6 intermediate nodes named in the paper";
    t.columns = {"signature", "key", "n", "|Aut|", "hexnode's recipe (database)", "splits", "rule"};
    for (std::string sig : {"(0,4,4,1)", "(0,2,8,1)", "(1,3,3,1)", "(2,3,0,2)", "(3,0,3,1)"}) {
        auto rows = db.types_with_signature(sig);
        if (rows.empty()) throw InputError("database has no type with signature " + sig);
        for (auto& r : rows) t.rows.push_back({sig, r.key, std::to_string(r.n), std::to_string(r.aut), db_recipe(db, r),
                                               std::to_string(r.tree_size), name(r.rule)});
    }
    t.notes = {"every type of each signature (a signature can be shared by several types); splits: size of the stored tree; "
               "rule: how certify settled it (prop1 = Proposition 1's construction, fixpoint = needs a non-shrinking split)."};
    return t;
}

Table table3(CertificateDb& db, int threads) {
    Table t;
    t.id = "table3_icosahedron";
    t.title = "(0,0,12) = (0,4,4) +n (0,2,8)? And the splits of (0,0,12)";
    t.columns = {"k", "T1", "T2", "splits up to symmetry", "cycles", "both smaller"};
    auto rec = parse_recipe("(0,0,12)=(0,4,4)+n(0,2,8)");
    auto c = check_recipe(rec, threads);
    auto ico = db.types_with_signature("(0,0,12)");
    if (ico.size() != 1) throw InputError("database: expected one (0,0,12) type");
    auto tri = CertificateDb::decode(ico[0]);
    std::map<std::tuple<int, std::string, std::string>, std::pair<long, long>> groups;
    std::map<std::tuple<int, std::string, std::string>, bool> shrink;
    for (auto& s : all_splits(tri)) {
        auto a = s.sig1, b = s.sig2;
        if (b < a) std::swap(a, b);
        auto key = std::make_tuple(s.k, a, b);
        groups[key].first += 1;
        groups[key].second += s.orbit;
        shrink[key] = s.shrinking;
    }
    for (auto& [k, v] : groups)
        t.rows.push_back({std::to_string(std::get<0>(k)), std::get<1>(k), std::get<2>(k), std::to_string(v.first),
                          std::to_string(v.second), shrink[k] ? "yes" : "no"});
    t.notes = {"(0,0,12) = (0,4,4) +n (0,2,8): the sizes force n = 8 + 10 - 12 - 2 = " + std::to_string(c.k) + "; " +
                   (c.exists ? std::string("such a split EXISTS") : "no such split exists") + " (exhaustive: all " +
                   std::to_string(c.cycles) + " simple " + std::to_string(c.k) + "-cycles of the icosahedron checked). "
                   "The paper could not find one; none exists.",
               "rows: every pair of signatures (T1, T2) that splits (0,0,12) along a k-cycle; splits up to the 120 symmetries "
               "of the icosahedron, and the number of cycles (undirected) giving them. Splits along a vertex link are omitted."};
    return t;
}

Table table4(const nlohmann::json* prove) {
    Table t;
    t.id = "table4_proposition1";
    t.title = "Proposition 1 per n (the theorem run)";
    t.columns = {"n", "types", "leaf", "base", "Prop. 1", "other shrinking", "exceptions", "unresolved", "Prop. 1: no path",
                 "Prop. 1: not shrinking"};
    if (!prove) {
        t.notes = {"no theorem run given (hexnode tables --prove results/prove-n18.json)"};
        return t;
    }
    long total = 0;
    for (auto& r : prove->at("rows")) {
        t.rows.push_back({std::to_string(r.at("n").get<int>()), std::to_string(r.at("total").get<long>()),
                          std::to_string(r.at("leaf").get<long>()), std::to_string(r.at("base").get<long>()),
                          std::to_string(r.at("prop1").get<long>()), std::to_string(r.at("shrinking").get<long>()),
                          std::to_string(r.at("exceptions").get<long>()), std::to_string(r.at("unresolved").get<long>()),
                          std::to_string(r.at("prop1_no_path").get<long>()), std::to_string(r.at("prop1_not_shrinking").get<long>())});
        total += r.at("total").get<long>();
    }
    std::vector<std::string> exc;
    for (auto& e : prove->at("exceptions"))
        exc.push_back(e.at("signature").get<std::string>() + " (" + (e.at("resolved").get<bool>() ? "resolved, " + std::to_string(e.at("splits").get<int>()) + " splits: " +
                                                                                                     join(e.at("recipe").get<std::vector<std::string>>(), "; ")
                                                                                               : std::string("UNRESOLVED")) + ")");
    t.notes = {std::to_string(total) + " types in all. leaf: curves and the octahedron; base: all valences <= 5 (certified in the database); "
               "Prop. 1: settled by Proposition 1's construction; other shrinking: by another split with both children smaller; "
               "exceptions: none of these (resolved by the exact decomposition search).",
               "exceptions: " + (exc.empty() ? std::string("none") : join(exc, "; ")),
               "Prop. 1: no path / not shrinking: types with a vertex of degree >= 6 where the construction finds no path, "
               "or only a split that does not shrink both sides (the gaps in the proof)."};
    return t;
}

Table table5(CertificateDb& db) {
    Table t;
    t.id = "table5_valence_counts";
    t.title = "Node types per n and maximum valence (n <= 12)";
    t.columns = {"n", "types"};
    for (int d = 3; d <= 11; ++d) t.columns.push_back("max " + std::to_string(d));
    std::map<int, std::map<int, long>> c;
    std::map<int, long> tot;
    for (auto& r : db.all_types())
        if (r.n <= 12) ++c[r.n][r.max_valence], ++tot[r.n];
    for (auto& c : db.claims())
        if (c.n <= 12 && tot[c.n] != c.count)
            throw InputError("database: n = " + std::to_string(c.n) + " holds " + std::to_string(tot[c.n]) + " types but claims " + std::to_string(c.count));
    for (int n = 4; n <= 12; ++n) {
        std::vector<std::string> row{std::to_string(n), std::to_string(tot[n])};
        for (int d = 3; d <= 11; ++d) row.push_back(std::to_string(c[n][d]));
        t.rows.push_back(row);
    }
    t.notes = {"counts of sphere triangulations with minimum degree 3 (node types, mirror images identified) by their largest "
               "degree; the totals are OEIS A000109."};
    return t;
}

Table table6(CertificateDb& db) {
    Table t;
    t.id = "table6_scaled_jacobian";
    t.title = "Upper bounds on the minimum scaled Jacobian (paper, Sec. 5.2 and Table 1)";
    t.columns = {"singularity", "formula", "value", "paper"};
    const double pi = std::acos(-1.0);
    t.rows.push_back({"(4,0,0) node", "4/(3 sqrt 3)", fmt4(4.0 / (3.0 * std::sqrt(3.0))), ".7698"});
    t.rows.push_back({"(0,0,12) node", "sqrt(2 (5 + sqrt 5)) / 5", fmt4(std::sqrt(2.0 * (5.0 + std::sqrt(5.0))) / 5.0), ".761"});
    t.rows.push_back({"valence-3 curve", "sin(2 pi/3)", fmt4(std::sin(2 * pi / 3)), ".866"});
    t.rows.push_back({"valence-5 curve", "sin(2 pi/5)", fmt4(std::sin(2 * pi / 5)), ".951 (printed as sin(2 pi/3))"});
    // The bound after decomposition: the smallest bound among the leaf curves.
    std::map<std::string, std::string> paper_after;
    for (auto& p : paper_nodes()) paper_after[p.signature] = p.bound;
    for (auto& [sig, paper] : paper_after) {
        auto rows = db.types_with_signature(sig);
        if (rows.size() != 1) throw InputError("database: expected one type " + sig);
        std::vector<std::string> leaves;
        db_leaves(db, rows[0].key, leaves);
        double b = 1.0;
        std::set<std::string> vals(leaves.begin(), leaves.end());
        for (auto& v : vals)
            if (v != "regular") b = std::min(b, std::sin(2 * pi / std::stoi(v)));
        t.rows.push_back({sig + " decomposed (curves " + join(std::vector<std::string>(vals.begin(), vals.end()), ", ") + ")",
                          "min over its curves", fmt4(b), paper});
    }
    t.notes = {"the paper's text gives the valence-5 bound as sin(2 pi/3) = .951: a misprint, sin(2 pi/3) = 0.8660 and the value .951 "
               "is sin(2 pi/5) = 0.9511.",
               "decomposed rows: the curves at the leaves of hexnode's stored decomposition; the bound is the smallest over them "
               "(valence k: sin(2 pi/k)), against the paper's Table 1 upper-bound column."};
    return t;
}

std::string tex_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '\\': o += "\\textbackslash{}"; break;
            case '{': o += "\\{"; break;
            case '}': o += "\\}"; break;
            case '~': o += "\\textasciitilde{}"; break;
            case '^': o += "\\textasciicircum{}"; break;
            case '_': o += "\\_"; break;
            case '&': o += "\\&"; break;
            case '%': o += "\\%"; break;
            case '$': o += "\\$"; break;
            case '#': o += "\\#"; break;
            case '|': o += "\\textbar{}"; break;
            case '<': o += "\\textless{}"; break;
            case '>': o += "\\textgreater{}"; break;
            default: o += c;
        }
    }
    // "—" is UTF-8; LaTeX with inputenc utf8 handles it.
    return o;
}

std::string md_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (std::string("\\`*_{}[]<>()#+-.!|~^").find(c) != std::string::npos && c != '(' && c != ')' && c != '-' && c != '.' &&
            c != '+')
            o += '\\';
        o += c;
    }
    return o;
}

}  // namespace

std::vector<Table> paper_tables(CertificateDb& db, const std::string& db_label, const nlohmann::json* prove,
                                const std::string& prove_label, int threads) {
    std::vector<Table> out{table1(db, threads), table2(db), table3(db, threads), table4(prove), table5(db), table6(db)};
    const std::string src = "source: database " + db_label + (prove ? ", theorem run " + prove_label : std::string()) +
                            "; regenerate with: hexnode tables --db " + db_label + (prove ? " --prove " + prove_label : std::string()) +
                            " --out paper_tables";
    for (auto& t : out) t.notes.push_back(src);
    return out;
}

std::string to_markdown(const Table& t) {
    std::string s = "## " + t.title + "\n\n|";
    auto cell = [&](const std::string& c) {
        s += ' ';
        s += md_escape(c);
        s += " |";
    };
    for (auto& c : t.columns) cell(c);
    s += "\n|";
    for (size_t i = 0; i < t.columns.size(); ++i) s += "---|";
    s += "\n";
    for (auto& r : t.rows) {
        s += "|";
        for (auto& c : r) cell(c);
        s += "\n";
    }
    if (!t.notes.empty()) s += "\n";
    for (auto& n : t.notes) s += md_escape(n) + "\n\n";
    return s;
}

std::string to_latex(const Table& t) {
    std::string s = "% " + t.notes.back() + "\n\\begin{table}\n  \\centering\n  \\caption{" + tex_escape(t.title) + "}\n  \\begin{tabular}{";
    for (size_t i = 0; i < t.columns.size(); ++i) s += "l";
    s += "}\n    \\toprule\n    ";
    for (size_t i = 0; i < t.columns.size(); ++i) {
        if (i) s += " & ";
        s += tex_escape(t.columns[i]);
    }
    s += " \\\\\n    \\midrule\n";
    for (auto& r : t.rows) {
        s += "    ";
        for (size_t i = 0; i < r.size(); ++i) {
            if (i) s += " & ";
            s += tex_escape(r[i]);
        }
        s += " \\\\\n";
    }
    s += "    \\bottomrule\n  \\end{tabular}\n";
    for (size_t i = 0; i + 1 < t.notes.size(); ++i) s += "  \\par\\smallskip\\footnotesize " + tex_escape(t.notes[i]) + "\n";
    s += "\\end{table}\n";
    return s;
}

std::string to_csv(const Table& t) {
    auto field = [](const std::string& x) {
        if (x.find_first_of(",\"\n") == std::string::npos) return x;
        std::string o = "\"";
        for (char c : x) o += c == '"' ? std::string("\"\"") : std::string(1, c);
        return o + "\"";
    };
    std::string s;
    for (size_t i = 0; i < t.columns.size(); ++i) {
        if (i) s += ',';
        s += field(t.columns[i]);
    }
    s += "\n";
    for (auto& r : t.rows) {
        for (size_t i = 0; i < r.size(); ++i) {
            if (i) s += ',';
            s += field(r[i]);
        }
        s += "\n";
    }
    return s;
}

}  // namespace hexnode
