// type_query.cpp - see type_query.h.
#include "type_query.h"

#include <iomanip>
#include <sstream>

#include "certificate_db.h"
#include "error.h"
#include "recipe_tree.h"
#include "vocabulary.h"

namespace hexnode {

int class_max_n(const std::string& cls) {
    if (cls.rfind("n<=", 0) != 0) return 0;
    try {
        return std::stoi(cls.substr(3));
    } catch (const std::exception&) {
        return 0;
    }
}

namespace {

/// Why a signature has no stored type: Euler's formula, or the database's
/// class holds every type of that size and none has it, or it is outside
/// the class (and how to get its recipe anyway).
std::string no_type_message(const Signature& sig, const std::string& db_path, const std::string& cls) {
    if (!sig.euler_consistent()) {
        long sum = 0;
        for (size_t i = 0; i < sig.counts.size(); ++i) sum += (6 - static_cast<long>(i + 3)) * sig.counts[i];
        return "no triangulation has signature " + sig.str() + ": the sum over the degrees d of (6 - d) x count must be 12 "
               "(Euler's formula), and here it is " + std::to_string(sum);
    }
    const int max_n = class_max_n(cls);
    if (sig.n() <= max_n)
        return "no triangulation has signature " + sig.str() + ": " + db_path + " holds every type with n <= " +
               std::to_string(max_n) + " (class " + cls + ") and none has it";
    return "signature " + sig.str() + " has n = " + std::to_string(sig.n()) + ", outside " + db_path + " (class " + cls +
           "); decompose it on the fly: hexnode minimal \"" + sig.str() + "\" --order best, or hexnode draw-recipe \"" +
           sig.str() + "\" -o tree.svg";
}

/// "(2,3,0) curve, valence 3": a leaf's line in a recipe.
std::string leaf_line(const RecipeTree::Node& x) { return x.signature + " " + x.leaf; }

/// The JSON of the database tree below node i: the type's stored facts, and
/// its leaf line or its split with both children.
nlohmann::json tree_json(const RecipeTree& tree, int i) {
    const auto& x = tree.nodes[i];
    const TypeRow& r = *x.row;
    nlohmann::json j{{"key", r.key}, {"signature", r.signature}, {"n", r.n}, {"class", name(r.cls)},
                     {"status", name(r.status)}, {"tree_size", r.tree_size}, {"depth", r.depth}};
    if (x.is_leaf()) {
        j["leaf"] = leaf_line(x);
        return j;
    }
    j["split"] = {{"k", x.k}, {"cycle", x.cycle}, {"rule", name(r.rule)}, {"left", tree_json(tree, x.left)},
                  {"right", tree_json(tree, x.right)}};
    return j;
}

/// The JSON of a type with no certificate in the database.
nlohmann::json uncertified_json(const TypeRow& r) {
    return {{"key", r.key}, {"signature", r.signature}, {"n", r.n}, {"class", name(r.cls)},
            {"status", name(r.status)}, {"tree_size", r.tree_size}, {"depth", r.depth}};
}

/// "among trees whose types have at most 12 vertices (14 where needed)"
/// from a class text "n<=12 slack=2 order=best [explore_slack=1]".
std::string universe_text(const std::string& cls) {
    auto num = [&](const std::string& word, int dflt) {
        auto p = cls.find(word);
        if (p == std::string::npos) return dflt;
        try {
            return std::stoi(cls.substr(p + word.size()));
        } catch (const std::exception&) {
            return dflt;
        }
    };
    const int n = class_max_n(cls), slack = num(" slack=", 0), explore = num("explore_slack=", 0);
    std::string s = "among trees whose types have at most " + std::to_string(n + explore) + " vertices";
    if (slack > explore) s += " (" + std::to_string(n + slack) + " for types with no tree there)";
    return s;
}

/// What the stored tree is, in words, and the same facts into j.
std::string tree_claim(CertificateDb& db, const TypeRow& r, const RecipeTree& tree, const std::string& cls, nlohmann::json& j) {
    const double q = tree.quality_bound();
    const auto ann = db.annotation(r.key);
    const bool ordered = cls.find("order=best") != std::string::npos || cls.find("order=splits") != std::string::npos ||
                         cls.find(" minimal") != std::string::npos;
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "quality bound " << q << " (leaves:";
    for (int v : tree.leaf_valences()) s << " " << v;
    s << "); ";
    j["quality_bound"] = q;
    j["class"] = cls;
    if (!ordered || !ann) {
        s << "the first decomposition found (database class " << cls << "), not optimised";
        j["order"] = "first";
        j["exact"] = false;
        return s.str();
    }
    const bool best = cls.find("order=best") != std::string::npos;
    const long gap = r.tree_size - ann->optimum;
    j["order"] = best ? "best" : "splits";
    j["optimum"] = ann->optimum;
    j["gap"] = gap;
    j["exact"] = gap == 0;
    s << (best ? "best by quality bound, then splits, then largest valence" : "fewest splits") << " " << universe_text(cls) << "; ";
    if (gap == 0)
        s << "exact: no tree" << (best ? " with this quality bound" : "") << " has fewer splits";
    else
        s << "best found in the stored trees: the optimum" << (best ? " at this bound" : "") << " has " << ann->optimum
          << " splits (gap " << gap << ")";
    return s.str();
}

}  // namespace

std::vector<TypeRow> query_rows(CertificateDb& db, const Signature& sig) {
    std::vector<TypeRow> rows = db.types_with_signature(sig.str());
    if (rows.empty()) throw InputError(no_type_message(sig, db.path(), db.meta("class").value_or("?")));
    return rows;
}

TypeQuery query_type(CertificateDb& db, const TypeRow& r) {
    const std::string cls = db.meta("class").value_or("?");
    const RecipeTree tree = database_tree(db, r.key);
    TypeQuery q;
    q.json = tree.found() ? tree_json(tree, 0) : uncertified_json(r);
    const std::string claim = tree.found() ? tree_claim(db, r, tree, cls, q.json) : "";
    std::string head = r.signature + "  key=" + r.key + "  n=" + std::to_string(r.n) + "  aut=" + std::to_string(r.aut) + "  class=" + name(r.cls);
    if (r.status == TypeStatus::leaf) {
        q.lines.push_back(head + "  (a leaf: " + leaf_line(tree.nodes.at(0)) + ")");
        return q;
    }
    q.lines.push_back(head + "  splits=" + std::to_string(r.tree_size) + "  depth=" + std::to_string(r.depth) + "  rule=" + name(r.rule));
    if (!tree.found()) q.lines.push_back("  " + r.signature + " has no certificate (status " + name(r.status) + ")");
    if (!claim.empty()) q.lines.push_back("  " + claim);
    for (auto& l : tree.lines()) q.lines.push_back("  " + l);
    return q;
}

}  // namespace hexnode
