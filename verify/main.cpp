// hexnode-verify DB [--json] [--stats] [--max-failures N]
//
// The independent checker of a certificate database (results/SCHEMA.md). It
// trusts nothing that wrote the database: it recomputes every split from the
// stored parent and cycle, follows the stored vertex maps, and compares. It
// searches nothing. Exit 0 with "VERIFIED: ..." only when every check held;
// otherwise exit 1 with "NOT VERIFIED" and the first failures; exit 2 for a
// bad command line.
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <unordered_map>
#include <set>

#include "sphere.h"

using verify::Rotation;

namespace {

struct Type {
    std::string key, signature, cls, code, status, rule;
    long n = 0, max_valence = 0, aut = 0, chiral = 0, tree_size = 0, depth = 0;
    Rotation rot;
    bool ok = false;  // parsed and valid
};

struct Split {
    std::string parent, child1, child2;
    std::vector<int> cycle, map1, map2;
    long k = 0, tree_size = 0, depth = 0;
};

struct Report {
    std::vector<std::string> failures;
    void fail(const std::string& s) { failures.push_back(s); }
};

// OEIS A000109, n = 4..16: every class a complete claim must reach.
long a000109(long n) {
    static const long v[] = {1, 1, 2, 5, 14, 50, 233, 1249, 7595, 49566, 339722, 2406841, 17490241};
    return n >= 4 && n <= 16 ? v[n - 4] : -1;
}

/// "0,3,5" -> {0, 3, 5}; false on anything else (empty items, signs, junk).
bool parse_ints(const std::string& s, std::vector<int>& out) {
    out.clear();
    long cur = 0;
    int digits = 0;
    for (char c : s) {
        if (c >= '0' && c <= '9') {
            cur = cur * 10 + (c - '0');
            if (++digits > 9) return false;
        } else if (c == ',' && digits > 0) {
            out.push_back(static_cast<int>(cur));
            cur = digits = 0;
        } else {
            return false;
        }
    }
    if (digits == 0) return false;
    out.push_back(static_cast<int>(cur));
    return true;
}

class Db {
public:
    sqlite3* db = nullptr;
    ~Db() { sqlite3_close(db); }
};

/// Column readers that insist on the stored type.
bool col_text(sqlite3_stmt* s, int i, std::string& out) {
    if (sqlite3_column_type(s, i) != SQLITE_TEXT) return false;
    out.assign(reinterpret_cast<const char*>(sqlite3_column_text(s, i)), sqlite3_column_bytes(s, i));
    return true;
}
bool col_blob(sqlite3_stmt* s, int i, std::string& out) {
    if (sqlite3_column_type(s, i) != SQLITE_BLOB) return false;
    out.assign(static_cast<const char*>(sqlite3_column_blob(s, i)), sqlite3_column_bytes(s, i));
    return true;
}
bool col_int(sqlite3_stmt* s, int i, long& out) {
    if (sqlite3_column_type(s, i) != SQLITE_INTEGER) return false;
    out = sqlite3_column_int64(s, i);
    return true;
}

/// Run a query; calls row(stmt) per row. Returns "" or the error.
template <class F>
std::string query(sqlite3* db, const char* sql, F row) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) return sqlite3_errmsg(db);
    int rc;
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) row(s);
    std::string err = rc == SQLITE_DONE ? "" : sqlite3_errmsg(db);
    sqlite3_finalize(s);
    return err;
}

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        o += c;
    }
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    std::string path;
    bool json = false, stats = false;
    size_t max_failures = 20;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--json") json = true;
        else if (a == "--stats") stats = true;
        else if (a == "--max-failures" && i + 1 < argc) max_failures = std::strtoul(argv[++i], nullptr, 10);
        else if (a == "-h" || a == "--help") {
            std::cout << "usage: hexnode-verify DB [--json] [--stats] [--max-failures N]\n"
                         "Checks a hexnode certificate database without search; exit 0 only when everything holds.\n";
            return 0;
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "hexnode-verify: unknown option " << a << "\n";
            return 2;
        } else if (path.empty()) path = a;
        else {
            std::cerr << "hexnode-verify: more than one database given\n";
            return 2;
        }
    }
    if (path.empty()) {
        std::cerr << "usage: hexnode-verify DB [--json] [--stats] [--max-failures N]\n";
        return 2;
    }
    const auto t0 = std::chrono::steady_clock::now();
    Report rep;
    std::unordered_map<std::string, Type> types;
    std::unordered_map<std::string, Split> splits;
    std::vector<std::tuple<long, long, long>> claims;  // n, count, max_valence
    double split_seconds = 0;
    Db db;
    [&] {
        if (sqlite3_open_v2(path.c_str(), &db.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
            return rep.fail("cannot open " + path + ": " + sqlite3_errmsg(db.db));
        std::string integrity;
        std::string e = query(db.db, "PRAGMA integrity_check", [&](sqlite3_stmt* s) {
            std::string r;
            col_text(s, 0, r);
            if (r != "ok") integrity += (integrity.empty() ? "" : "; ") + r;
        });
        if (!e.empty()) return rep.fail("database file is damaged: " + e);
        if (!integrity.empty()) return rep.fail("database file is damaged: " + integrity);
        std::string version;
        e = query(db.db, "SELECT value FROM meta WHERE key = 'schema_version'", [&](sqlite3_stmt* s) { col_text(s, 0, version); });
        if (!e.empty()) return rep.fail("no meta table: " + e);
        if (version != "1") return rep.fail("schema_version is \"" + version + "\", expected 1");

        // 1. Types.
        e = query(db.db,
                  "SELECT key, n, signature, max_valence, aut, chiral, class, planar_code, status, rule, tree_size, depth FROM types",
                  [&](sqlite3_stmt* s) {
                      Type t;
                      bool ok = col_text(s, 0, t.key) && col_int(s, 1, t.n) && col_text(s, 2, t.signature) &&
                                col_int(s, 3, t.max_valence) && col_int(s, 4, t.aut) && col_int(s, 5, t.chiral) &&
                                col_text(s, 6, t.cls) && col_blob(s, 7, t.code) && col_text(s, 8, t.status) &&
                                col_text(s, 9, t.rule) && col_int(s, 10, t.tree_size) && col_int(s, 11, t.depth);
                      if (!ok) return rep.fail("type " + t.key + ": row cannot be parsed (a column has the wrong type)");
                      const std::string who = "type " + t.key + ": ";
                      std::string m = verify::decode_planar_code(t.code, t.rot);
                      if (m.empty()) m = verify::check_sphere(t.rot);
                      if (!m.empty()) return rep.fail(who + "stored triangulation is invalid: " + m);
                      if (static_cast<long>(t.rot.size()) != t.n) rep.fail(who + "stored n = " + std::to_string(t.n) + " but the triangulation has " + std::to_string(t.rot.size()) + " vertices");
                      if (verify::signature(t.rot) != t.signature) rep.fail(who + "stored signature " + t.signature + " but the triangulation has " + verify::signature(t.rot));
                      if (verify::type_class(t.rot) != t.cls) rep.fail(who + "stored class " + t.cls + " but the triangulation is " + verify::type_class(t.rot));
                      if (verify::max_degree(t.rot) != t.max_valence) rep.fail(who + "stored max valence " + std::to_string(t.max_valence) + " but it is " + std::to_string(verify::max_degree(t.rot)));
                      if (verify::graph6(t.rot) != t.key) rep.fail(who + "the key is not the graph6 of the stored triangulation (" + verify::graph6(t.rot) + ")");
                      long aut = 0;
                      bool chiral = false;
                      verify::symmetry(t.rot, aut, chiral);
                      if (aut != t.aut) rep.fail(who + "stored |Aut| = " + std::to_string(t.aut) + " but it is " + std::to_string(aut));
                      if (chiral != (t.chiral != 0)) rep.fail(who + "stored chirality is wrong");
                      const bool leafy = t.cls == "regular" || t.cls == "curve";
                      if (t.status == "leaf") {
                          if (!leafy) rep.fail(who + "status leaf but class " + verify::type_class(t.rot));
                          if (t.tree_size != 0 || t.depth != 0) rep.fail(who + "a leaf with tree size/depth != 0");
                      } else if (t.status == "certified") {
                          // Any class: a curve may be decomposed further when
                          // the run forbade high-valence leaves.
                      } else if (t.status == "open") {
                          rep.fail(who + "open: no decomposition is certified");
                      } else {
                          rep.fail(who + "unknown status \"" + t.status + "\"");
                      }
                      t.ok = true;
                      if (!types.emplace(t.key, t).second) rep.fail(who + "stored twice");
                  });
        if (!e.empty()) return rep.fail("reading types: " + e);

        // 2. Splits.
        const auto ts = std::chrono::steady_clock::now();
        e = query(db.db, "SELECT parent, cycle, k, child1, child2, map1, map2, tree_size, depth FROM splits", [&](sqlite3_stmt* s) {
            Split sp;
            std::string cyc, m1, m2;
            bool ok = col_text(s, 0, sp.parent) && col_text(s, 1, cyc) && col_int(s, 2, sp.k) && col_text(s, 3, sp.child1) &&
                      col_text(s, 4, sp.child2) && col_text(s, 5, m1) && col_text(s, 6, m2) && col_int(s, 7, sp.tree_size) &&
                      col_int(s, 8, sp.depth) && parse_ints(cyc, sp.cycle) && parse_ints(m1, sp.map1) && parse_ints(m2, sp.map2);
            const std::string who = "split of " + sp.parent + ": ";
            if (!ok) return rep.fail(who + "row cannot be parsed");
            splits[sp.parent] = sp;
            auto p = types.find(sp.parent);
            if (p == types.end()) return rep.fail(who + "the parent type is missing");
            if (p->second.status != "certified") rep.fail(who + "the parent's status is " + p->second.status);
            if (static_cast<long>(sp.cycle.size()) != sp.k)
                rep.fail(who + "the cycle has " + std::to_string(sp.cycle.size()) + " vertices but k = " + std::to_string(sp.k));
            Rotation left, right;
            std::string m = verify::split(p->second.rot, sp.cycle, left, right);
            if (!m.empty()) return rep.fail(who + "the cycle is not a simple cycle of the parent: " + m);
            int side = 1;
            for (auto [child, map, key] : {std::tuple{&left, &sp.map1, sp.child1}, std::tuple{&right, &sp.map2, sp.child2}}) {
                const std::string w = who + "child " + std::to_string(side++) + " ";
                auto c = types.find(key);
                if (c == types.end()) {
                    rep.fail(w + key + " is missing from types");
                    continue;
                }
                Rotation mapped;
                m = verify::relabel(*child, *map, mapped);
                if (!m.empty()) {
                    rep.fail(w + "(" + key + "): " + m);
                    continue;
                }
                if (!verify::same_map_up_to_reversal(mapped, c->second.rot))
                    rep.fail(w + "(" + key + "): the child computed from the cycle, mapped by the stored vertex map, is not the stored child");
            }
        });
        split_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
        if (!e.empty()) return rep.fail("reading splits: " + e);
        for (auto& [k, t] : types)
            if (t.status == "certified" && !splits.count(k)) rep.fail("type " + k + ": certified but has no split");

        // 4. Well-founded, and tree sizes.
        std::unordered_map<std::string, int> color;  // 0 new, 1 on stack, 2 done
        std::unordered_map<std::string, std::pair<long, long>> size;
        std::vector<std::string> stack;
        std::function<bool(const std::string&)> visit = [&](const std::string& k) -> bool {
            auto t = types.find(k);
            if (t == types.end()) return false;
            if (color[k] == 2) return true;
            if (color[k] == 1) {
                std::string cyc;
                auto at = std::find(stack.begin(), stack.end(), k);
                for (auto it = at; it != stack.end(); ++it) cyc += *it + " -> ";
                rep.fail("the split graph has a cycle: " + cyc + k);
                return false;
            }
            if (t->second.status == "leaf") {
                color[k] = 2;
                size[k] = {0, 0};
                return true;
            }
            auto s = splits.find(k);
            if (s == splits.end()) return false;
            color[k] = 1;
            stack.push_back(k);
            bool ok = visit(s->second.child1) && visit(s->second.child2);
            stack.pop_back();
            color[k] = 2;
            if (!ok) return false;
            auto a = size[s->second.child1], b = size[s->second.child2];
            size[k] = {1 + a.first + b.first, 1 + std::max(a.second, b.second)};
            if (size[k].first != t->second.tree_size || size[k].first != s->second.tree_size)
                rep.fail("type " + k + ": stored tree size " + std::to_string(t->second.tree_size) + " but the tree has " + std::to_string(size[k].first) + " splits");
            if (size[k].second != t->second.depth || size[k].second != s->second.depth)
                rep.fail("type " + k + ": stored depth " + std::to_string(t->second.depth) + " but the tree has depth " + std::to_string(size[k].second));
            return true;
        };
        for (auto& [k, t] : types)
            if (t.status == "certified" && color[k] == 0 && !visit(k)) rep.fail("type " + k + ": its decomposition does not reach only leaves");

        // 5. Completeness claims.
        e = query(db.db, "SELECT n, count, max_valence FROM complete", [&](sqlite3_stmt* s) {
            long n, c, mv;
            if (!col_int(s, 0, n) || !col_int(s, 1, c) || !col_int(s, 2, mv)) return rep.fail("complete: row cannot be parsed");
            claims.emplace_back(n, c, mv);
        });
        if (!e.empty()) return rep.fail("reading complete: " + e);
        for (auto [n, count, mv] : claims) {
            std::set<std::string> codes;  // canonical codes, as bytes
            long have = 0;
            for (auto& [k, t] : types) {
                if (t.n != n || (mv && t.max_valence > mv)) continue;
                ++have;
                const auto code = verify::canonical_code(t.rot);
                if (!codes.insert(std::string(code.begin(), code.end())).second)
                    rep.fail("n = " + std::to_string(n) + ": type " + k + " is isomorphic to another stored type");
            }
            const std::string claim = "claim n = " + std::to_string(n) + (mv ? ", valence <= " + std::to_string(mv) : "") + ": ";
            if (have != count) rep.fail(claim + std::to_string(count) + " types claimed, " + std::to_string(have) + " stored");
            if (mv == 0 && a000109(n) >= 0 && count != a000109(n))
                rep.fail(claim + std::to_string(count) + " types claimed, but there are " + std::to_string(a000109(n)) + " (OEIS A000109)");
        }
    }();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    long max_complete = 0;
    bool contiguous = true;
    std::sort(claims.begin(), claims.end());
    for (size_t i = 0; i < claims.size(); ++i) {
        if (std::get<0>(claims[i]) != static_cast<long>(4 + i)) contiguous = false;
        if (contiguous) max_complete = std::get<0>(claims[i]);
    }
    const bool ok = rep.failures.empty() && !types.empty();
    if (types.empty() && rep.failures.empty()) rep.fail("the database holds no types");
    const double rate = split_seconds > 0 ? splits.size() / split_seconds : 0;
    if (json) {
        std::cout << "{\"verified\": " << (ok ? "true" : "false") << ", \"types\": " << types.size() << ", \"splits\": " << splits.size()
                  << ", \"complete_up_to\": " << max_complete << ", \"seconds\": " << secs << ", \"splits_per_second\": " << rate
                  << ", \"failures\": [";
        for (size_t i = 0; i < rep.failures.size() && i < max_failures; ++i)
            std::cout << (i ? ", " : "") << "\"" << escape(rep.failures[i]) << "\"";
        std::cout << "], \"failure_count\": " << rep.failures.size() << "}\n";
    } else if (ok) {
        std::cout << "VERIFIED: " << types.size() << " types, " << splits.size() << " splits, n <= " << max_complete << " complete\n";
    } else {
        std::cout << "NOT VERIFIED: " << rep.failures.size() << " failure" << (rep.failures.size() == 1 ? "" : "s") << "\n";
        for (size_t i = 0; i < rep.failures.size() && i < max_failures; ++i) std::cout << "  " << rep.failures[i] << "\n";
    }
    if (stats)
        std::cerr << "hexnode-verify: " << types.size() << " types, " << splits.size() << " splits in " << secs << " s; splits checked at "
                  << static_cast<long>(rate) << " /s\n";
    return ok ? 0 : 1;
}
