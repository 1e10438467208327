// hexnode-verify DB [--threads T] [--json] [--stats] [--max-failures N] [--reference]
//
// The independent checker of a certificate database (results/SCHEMA.md). It
// trusts nothing that wrote the database: it recomputes every split from the
// stored parent and cycle, follows the stored vertex maps, and compares. It
// searches nothing. Exit 0 with "VERIFIED: ..." only when every check held;
// otherwise exit 1 with "NOT VERIFIED" and the first failures; exit 2 for a
// bad command line.
//
// The claims, one function each (run in this order; each says in one line
// what it establishes, and tests/verify.cpp holds a tampered database that
// only that check rejects):
//
//   check_file               the file is an intact SQLite database of schema version 1
//   read_types               every `types` row parses and its triangulation is a sphere triangulation, min degree 3
//   check_type_facts         n, signature, class, max valence, key (graph6), |Aut| and chirality are the triangulation's
//   check_type_status        the status is leaf or certified; a leaf is a curve or regular, with tree size and depth 0;
//                            the rule is leaf exactly for leaves; prop1 is not_applicable exactly without a degree >= 6
//   read_and_check_splits    every split's cycle is a simple k-cycle of a certified parent, and the mapped children are the stored ones;
//                            prop1 and shrinking splits have smaller children, a prop1 split has Proposition 1's shape
//   check_certified_split    every certified type has a split
//   check_trees              the split graph is acyclic, reaches only leaves, and stored tree sizes and depths are right
//   check_annotations        each annotation's type exists, its quality bound is its stored tree's, 0 <= optimum <= tree size
//                            (that the optimum is the fewest splits is the search's claim: counted, reported unchecked)
//   check_claims             each completeness claim: the count is stored, is OEIS A000109's (bound D >= n - 1 = none) or,
//                            under a real bound D and n <= 16, plantri's count with maximum degree <= D, and the types
//                            are pairwise non-isomorphic
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <cerrno>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <set>
#include <thread>
#include <unordered_map>

#include "counts.h"
#include "reference.h"
#include "sphere.h"
#include "join.h"
#include "sha256.h"
#include "theorem.h"

using verify::Rotation;

namespace {

/// A `types` row as read; read_types checks it whole.
struct Row {
    std::string key, signature, cls, code, status, rule, prop1;
    long n = 0, max_valence = 0, aut = 0, chiral = 0, tree_size = 0, depth = 0;
};

/// What the later checks need of a type, kept for every type: of the
/// triangulation only its planar code (decoded again where needed:
/// rotation_of), so that memory stays small.
struct Type {
    std::string code, status, rule;
    long n = 0, max_valence = 0, tree_size = 0, depth = 0;
    uint64_t canon_hash = 0;  // code_hash of the canonical code (check_type_facts)
    // check_trees: 0 new, 1 on the stack, 2 done; then the recomputed tree
    // size, depth and quality bound (quality < 0: no tree reached).
    int color = 0;
    long tree_splits = 0, tree_depth = 0;
    double quality = -1;
};

/// The triangulation of a type read by read_types (whose planar code was
/// checked there, so decoding cannot fail).
Rotation rotation_of(const Type& t) {
    Rotation r;
    verify::decode_planar_code(t.code, r);
    return r;
}

/// The same into `r`, reusing its storage (the split check's hot path).
const Rotation& rotation_of(const Type& t, Rotation& r) {
    verify::decode_planar_code(t.code, r);
    return r;
}

/// A `splits` row as read and checked (check_split).
struct Split {
    std::string parent, child1, child2;
    std::vector<int> cycle, map1, map2;
    long k = 0, tree_size = 0, depth = 0;
};

/// What check_trees needs of a split, kept for every type after check_split.
struct Link {
    std::string child1, child2;
    long tree_size = 0, depth = 0;
};

struct Claim {
    long n = 0, count = 0, max_valence = 0;
};

/// What the checks read and found.
struct State {
    sqlite3* db = nullptr;
    std::unordered_map<std::string, Type> types;
    std::unordered_map<std::string, Link> splits;
    std::vector<Claim> claims;
    std::vector<std::string> failures;
    long annotations = 0;
    long prop1_unchecked = 0;  // Proposition 1 outcomes that only a search could confirm
    long bounded_claims = 0;   // completeness claims with a real valence bound outside the table of counts
    long bounded_checked = 0;  // and those checked against it
    double split_seconds = 0;
    int threads = 1;           // workers for the per-row checks (in_slices)
    void fail(const std::string& s) { failures.push_back(s); }
    ~State() { sqlite3_close(db); }
};

/// What a per-row check found (one per worker; merged by in_slices).
struct Sink {
    std::vector<std::string> failures;
    long prop1_unchecked = 0;
    void fail(const std::string& s) { failures.push_back(s); }
};

/// Rows are read in batches of this many, each checked by in_slices.
constexpr size_t kBatch = 8192;

/// Run check(i, sink) for every i < count on st.threads workers, each over
/// one contiguous slice, and append their findings to st in slice order, so
/// that the failures come in row order whatever the number of threads. The
/// checks only read shared state.
template <class Check>
void in_slices(State& st, size_t count, const Check& check) {
    const size_t T = std::max<size_t>(1, std::min<size_t>(static_cast<size_t>(st.threads), count / 256 + 1));
    std::vector<Sink> sinks(T);
    // A worker's exception is kept and rethrown after the join (a bad_alloc
    // in a thread would otherwise end the process through std::terminate).
    std::vector<std::exception_ptr> thrown(T);
    auto slice = [&](size_t t) {
        try {
            for (size_t i = count * t / T; i < count * (t + 1) / T; ++i) check(i, sinks[t]);
        } catch (...) {
            thrown[t] = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (size_t t = 1; t < T; ++t) pool.emplace_back(slice, t);
    slice(0);
    for (auto& th : pool) th.join();
    for (auto& e : thrown)
        if (e) std::rethrow_exception(e);
    for (auto& s : sinks) {
        st.failures.insert(st.failures.end(), s.failures.begin(), s.failures.end());
        st.prop1_unchecked += s.prop1_unchecked;
    }
}

using verify::a000109;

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

/// The end of a --json report: its failures (the first max) and their count.
void print_failures_json(const std::vector<std::string>& failures, size_t max) {
    std::cout << "\"failures\": [";
    for (size_t i = 0; i < failures.size() && i < max; ++i) std::cout << (i ? ", " : "") << "\"" << escape(failures[i]) << "\"";
    std::cout << "], \"failure_count\": " << failures.size() << "}\n";
}

/// The NOT VERIFIED verdict and the first max failures.
void print_not_verified(const std::vector<std::string>& failures, size_t max) {
    std::cout << "NOT VERIFIED: " << failures.size() << " failure" << (failures.size() == 1 ? "" : "s") << "\n";
    for (size_t i = 0; i < failures.size() && i < max; ++i) std::cout << "  " << failures[i] << "\n";
}

/// How long a lock held by another process (a writer inside a
/// transaction) is waited for.
constexpr int kBusyMilliseconds = 5000;

/// The file is an intact SQLite database of schema version 1.
bool check_file(State& st, const std::string& path) {
    // Only a regular file is opened: SQLite would block for ever on a FIFO.
    struct stat sb;
    if (::stat(path.c_str(), &sb) != 0) {
        st.fail("cannot open " + path + ": " + std::strerror(errno));
        return false;
    }
    if (!S_ISREG(sb.st_mode)) {
        st.fail("cannot open " + path + ": " + (S_ISDIR(sb.st_mode) ? "a folder" : S_ISFIFO(sb.st_mode) ? "a FIFO (a named pipe)" : "not a regular file") +
                ", not a database file");
        return false;
    }
    if (sqlite3_open_v2(path.c_str(), &st.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        st.fail("cannot open " + path + ": " + sqlite3_errmsg(st.db));
        return false;
    }
    // A writer's lock is waited for a bounded time, then named as a lock.
    sqlite3_busy_timeout(st.db, kBusyMilliseconds);
    // A hot journal (a writer killed mid-transaction) cannot be rolled back
    // by a read-only connection: the file is sound, this checker will not
    // write it, so it says what to do.
    sqlite3_extended_result_codes(st.db, 1);
    sqlite3_stmt* probe = nullptr;
    const int rc = sqlite3_prepare_v2(st.db, "SELECT count(*) FROM sqlite_master", -1, &probe, nullptr);
    sqlite3_finalize(probe);
    if (rc == SQLITE_READONLY_ROLLBACK) {
        st.fail("cannot read " + path + " yet: it has a hot journal, " + path +
                "-journal, left by a writer interrupted mid-transaction; the file is not damaged, but its last committed state "
                "must first be restored by a process that may write it: run  sqlite3 '" + path + "' 'PRAGMA quick_check'  (or any "
                "hexnode command that reads the database), then verify again");
        return false;
    }
    const auto locked = [&](int code) { return (code & 0xff) == SQLITE_BUSY || (code & 0xff) == SQLITE_LOCKED; };
    const auto fail_locked = [&] {
        st.fail("cannot read " + path + ": it is locked by another process (waited " + std::to_string(kBusyMilliseconds / 1000) +
                " s; the file is not known to be damaged): verify it when that process has finished");
        return false;
    };
    if (locked(rc)) return fail_locked();
    std::string integrity;
    std::string e = query(st.db, "PRAGMA integrity_check", [&](sqlite3_stmt* s) {
        std::string r;
        col_text(s, 0, r);
        if (r != "ok") integrity += (integrity.empty() ? "" : "; ") + r;
    });
    if (!e.empty() && locked(sqlite3_errcode(st.db))) return fail_locked();
    if (!e.empty() || !integrity.empty()) {
        st.fail("database file " + path + " is damaged: " + (e.empty() ? integrity : e));
        return false;
    }
    std::string version;
    e = query(st.db, "SELECT value FROM meta WHERE key = 'schema_version'", [&](sqlite3_stmt* s) { col_text(s, 0, version); });
    if (!e.empty()) {
        st.fail("no meta table: " + e);
        return false;
    }
    if (version != "1") {
        st.fail("schema_version is \"" + version + "\", expected 1");
        return false;
    }
    return true;
}

/// n, signature, class, max valence, key (graph6), |Aut| and chirality of a
/// type are those of its stored triangulation.
/// Returns the canonical code's hash.
uint64_t check_type_facts(Sink& st, const Row& t, const Rotation& rot) {
    const std::string who = "type " + t.key + ": ";
    if (static_cast<long>(rot.size()) != t.n)
        st.fail(who + "stored n = " + std::to_string(t.n) + " but the triangulation has " + std::to_string(rot.size()) + " vertices");
    if (verify::signature(rot) != t.signature)
        st.fail(who + "stored signature " + t.signature + " but the triangulation has " + verify::signature(rot));
    if (verify::type_class(rot) != t.cls) st.fail(who + "stored class " + t.cls + " but the triangulation is " + verify::type_class(rot));
    if (verify::max_degree(rot) != t.max_valence)
        st.fail(who + "stored max valence " + std::to_string(t.max_valence) + " but it is " + std::to_string(verify::max_degree(rot)));
    if (verify::graph6(rot) != t.key) st.fail(who + "the key is not the graph6 of the stored triangulation (" + verify::graph6(rot) + ")");
    long aut = 0;
    bool chiral = false;
    std::vector<uint8_t> code;
    verify::symmetry(rot, aut, chiral, &code);
    if (aut != t.aut) st.fail(who + "stored |Aut| = " + std::to_string(t.aut) + " but it is " + std::to_string(aut));
    if (t.chiral != 0 && t.chiral != 1)
        st.fail(who + "stored chiral = " + std::to_string(t.chiral) + ", not 0 or 1");
    else if (chiral != (t.chiral != 0))
        st.fail(who + "stored chiral = " + std::to_string(t.chiral) + " but the map is " + (chiral ? "chiral" : "not chiral"));
    return verify::code_hash(code);
}

/// The status is leaf or certified (an open type has no certificate); a
/// leaf is a curve or regular, with tree size and depth 0. A certified type
/// may be of any class: a curve is decomposed further when the run forbade
/// high-valence leaves.
void check_type_status(Sink& st, const Row& t, const Rotation& rot) {
    const std::string who = "type " + t.key + ": ";
    // The rule: leaf exactly for leaves; a certified type names how its
    // split was found (prop1 and shrinking: both children smaller, checked
    // with the split).
    if (t.status == "leaf" && t.rule != "leaf") st.fail(who + "status leaf but rule \"" + t.rule + "\"");
    if (t.status == "certified" && t.rule != "prop1" && t.rule != "shrinking" && t.rule != "fixpoint")
        st.fail(who + "certified with rule \"" + t.rule + "\" (not prop1, shrinking or fixpoint)");
    // Proposition 1's outcome: not_applicable exactly when no degree is >= 6
    // (leaves: never run); found when the rule is prop1 (its cycle is checked
    // with the split); the other outcomes are the construction's claims.
    const bool big = verify::max_degree(rot) >= 6;
    if (t.prop1 != "not_applicable" && t.prop1 != "no_path" && t.prop1 != "found" && t.prop1 != "found_not_shrinking")
        st.fail(who + "unknown prop1 \"" + t.prop1 + "\"");
    else if (t.status == "leaf" && t.prop1 != "not_applicable")
        st.fail(who + "a leaf with prop1 " + t.prop1 + " (the construction is not run on leaves)");
    else if (t.status == "certified" && (t.prop1 == "not_applicable") == big)
        st.fail(who + "prop1 " + t.prop1 + " but the largest degree is " + std::to_string(verify::max_degree(rot)));
    else if (t.rule == "prop1" && t.prop1 != "found")
        st.fail(who + "rule prop1 but prop1 " + t.prop1);
    else if (t.status == "certified" && big && t.rule != "prop1")
        ++st.prop1_unchecked;
    if (t.status == "leaf") {
        if (t.cls != "regular" && t.cls != "curve") st.fail(who + "status leaf but class " + verify::type_class(rot));
        if (t.tree_size != 0 || t.depth != 0) st.fail(who + "a leaf with tree size/depth != 0");
    } else if (t.status == "open") {
        st.fail(who + "open: no decomposition is certified");
    } else if (t.status != "certified") {
        st.fail(who + "unknown status \"" + t.status + "\"");
    }
}

/// Every `types` row parses and holds a sphere triangulation with minimum
/// degree 3; each key is stored once. Runs the per-type checks.
bool read_types(State& st) {
    std::vector<Row> batch;
    std::vector<char> valid;
    std::vector<Type> kept;
    auto flush = [&] {
        valid.assign(batch.size(), 0);
        kept.assign(batch.size(), Type());
        in_slices(st, batch.size(), [&](size_t i, Sink& out) {
            Row& t = batch[i];
            thread_local Rotation rot;
            std::string m = verify::decode_planar_code(t.code, rot);
            if (m.empty()) m = verify::check_sphere(rot);
            if (!m.empty()) return out.fail("type " + t.key + ": stored triangulation is invalid: " + m);
            Type& k = kept[i];
            k.canon_hash = check_type_facts(out, t, rot);
            check_type_status(out, t, rot);
            k.code = std::move(t.code), k.status = std::move(t.status), k.rule = std::move(t.rule);
            k.n = t.n, k.max_valence = t.max_valence, k.tree_size = t.tree_size, k.depth = t.depth;
            valid[i] = 1;
        });
        for (size_t i = 0; i < batch.size(); ++i)
            if (valid[i] && !st.types.emplace(batch[i].key, std::move(kept[i])).second) st.fail("type " + batch[i].key + ": stored twice");
        batch.clear();
    };
    std::string e = query(st.db, "SELECT key, n, signature, max_valence, aut, chiral, class, planar_code, status, rule, tree_size, depth, prop1 FROM types",
                          [&](sqlite3_stmt* s) {
                              Row t;
                              bool ok = col_text(s, 0, t.key) && col_int(s, 1, t.n) && col_text(s, 2, t.signature) &&
                                        col_int(s, 3, t.max_valence) && col_int(s, 4, t.aut) && col_int(s, 5, t.chiral) &&
                                        col_text(s, 6, t.cls) && col_blob(s, 7, t.code) && col_text(s, 8, t.status) &&
                                        col_text(s, 9, t.rule) && col_int(s, 10, t.tree_size) && col_int(s, 11, t.depth) &&
                                        col_text(s, 12, t.prop1);
                              if (!ok) return st.fail("type " + t.key + ": row cannot be parsed (a column has the wrong type)");
                              batch.push_back(std::move(t));
                              if (batch.size() == kBatch) flush();
                          });
    flush();
    if (!e.empty()) st.fail("reading types: " + e);
    return e.empty();
}

/// Proposition 1's shape: some cycle vertex u of degree >= 6 whose two cycle
/// neighbours a, b are at least 3 apart in u's rotation (both ways round),
/// and no other cycle vertex is u's neighbour.
bool is_prop1_cycle(const Rotation& rot, const std::vector<int>& cycle) {
    const size_t k = cycle.size();
    for (size_t i = 0; i < k; ++i) {
        const auto& nb = rot[cycle[i]];
        const long d = static_cast<long>(nb.size());
        if (d < 6) continue;
        const int a = cycle[(i + k - 1) % k], b = cycle[(i + 1) % k];
        const long pa = std::find(nb.begin(), nb.end(), a) - nb.begin(), pb = std::find(nb.begin(), nb.end(), b) - nb.begin();
        if (pa == d || pb == d) continue;
        const long gap = std::abs(pa - pb);
        if (std::min(gap, d - gap) < 3) continue;
        bool off = true;
        for (size_t j = 0; j < k && off; ++j)
            if (j != i && j != (i + k - 1) % k && j != (i + 1) % k)
                off = std::find(nb.begin(), nb.end(), cycle[j]) == nb.end();
        if (off) return true;
    }
    return false;
}

/// The split's cycle is a simple cycle of length k of its certified parent,
/// and each child split() computes, relabelled by the stored vertex map, is
/// the stored child (up to a global reversal of the rotation).
void check_split(const State& db, Sink& st, const Split& sp) {
    const std::string who = "split of " + sp.parent + ": ";
    auto p = db.types.find(sp.parent);
    if (p == db.types.end()) return st.fail(who + "the parent type is missing");
    if (p->second.status != "certified") st.fail(who + "the parent's status is " + p->second.status);
    if (static_cast<long>(sp.cycle.size()) != sp.k)
        st.fail(who + "the cycle has " + std::to_string(sp.cycle.size()) + " vertices but k = " + std::to_string(sp.k));
    thread_local Rotation left, right, parent_rot, mapped, stored;
    const Rotation& prot = rotation_of(p->second, parent_rot);
    std::string m = verify::split(prot, sp.cycle, left, right);
    if (!m.empty()) return st.fail(who + "the cycle is not a simple cycle of the parent: " + m);
    const Type& parent = p->second;
    if (parent.rule == "prop1" || parent.rule == "shrinking")
        for (auto* c : {&left, &right})
            if (static_cast<long>(c->size()) >= parent.n)
                st.fail(who + "rule " + parent.rule + " but a child has " + std::to_string(c->size()) + " vertices, not fewer than " +
                        std::to_string(parent.n));
    if (parent.rule == "prop1" && !is_prop1_cycle(prot, sp.cycle))
        st.fail(who + "rule prop1 but the cycle is not Proposition 1's: no vertex u of degree >= 6 on it whose cycle "
                      "neighbours are 3 apart around u with the rest of the cycle off u's link");
    int side = 1;
    for (auto [child, map, key] : {std::tuple{&left, &sp.map1, sp.child1}, std::tuple{&right, &sp.map2, sp.child2}}) {
        const std::string w = who + "child " + std::to_string(side++) + " ";
        auto c = db.types.find(key);
        if (c == db.types.end()) {
            st.fail(w + key + " is missing from types");
            continue;
        }
        m = verify::relabel(*child, *map, mapped);
        if (!m.empty()) {
            st.fail(w + "(" + key + "): " + m);
            continue;
        }
        if (!verify::same_map_up_to_reversal(mapped, rotation_of(c->second, stored)))
            st.fail(w + "(" + key + "): the child computed from the cycle, mapped by the stored vertex map, is not the stored child");
    }
}

/// Every `splits` row parses; runs check_split on each.
bool read_and_check_splits(State& st) {
    const auto ts = std::chrono::steady_clock::now();
    std::vector<Split> batch;
    auto flush = [&] {
        in_slices(st, batch.size(), [&](size_t i, Sink& out) { check_split(st, out, batch[i]); });
        for (auto& sp : batch) st.splits[sp.parent] = Link{std::move(sp.child1), std::move(sp.child2), sp.tree_size, sp.depth};
        batch.clear();
    };
    std::string e = query(st.db, "SELECT parent, cycle, k, child1, child2, map1, map2, tree_size, depth FROM splits", [&](sqlite3_stmt* s) {
        Split sp;
        std::string cyc, m1, m2;
        bool ok = col_text(s, 0, sp.parent) && col_text(s, 1, cyc) && col_int(s, 2, sp.k) && col_text(s, 3, sp.child1) &&
                  col_text(s, 4, sp.child2) && col_text(s, 5, m1) && col_text(s, 6, m2) && col_int(s, 7, sp.tree_size) &&
                  col_int(s, 8, sp.depth) && parse_ints(cyc, sp.cycle) && parse_ints(m1, sp.map1) && parse_ints(m2, sp.map2);
        if (!ok) return st.fail("split of " + sp.parent + ": row cannot be parsed");
        batch.push_back(std::move(sp));
        if (batch.size() == kBatch) flush();
    });
    flush();
    st.split_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    if (!e.empty()) st.fail("reading splits: " + e);
    return e.empty();
}

/// Every certified type has a split.
void check_certified_split(State& st) {
    for (auto& [k, t] : st.types)
        if (t.status == "certified" && !st.splits.count(k)) st.fail("type " + k + ": certified but has no split");
}

/// The split graph is acyclic, every certified type reaches only leaves, and
/// the tree size (1 + the children's) and depth (1 + the deeper child's)
/// stored with each type and its split are the recomputed ones.
/// The bound a leaf puts on the minimum scaled Jacobian: 1 for the
/// octahedron, sin(2 pi/k) for a valence-k curve (k = 3 as sin(2 pi/6), the
/// same number). Precondition: a checked leaf (at most one degree != 4).
double leaf_quality(const Rotation& rot) {
    int k = 4;
    for (size_t v = 0; v < rot.size(); ++v)
        if (rot[v].size() != 4) k = static_cast<int>(rot[v].size());
    if (k == 4) return 1;
    return std::sin(2 * 3.14159265358979323846 / (k == 3 ? 6 : k));
}

void check_trees(State& st) {
    std::vector<std::string> stack;
    std::function<bool(const std::string&)> visit = [&](const std::string& k) -> bool {
        auto t = st.types.find(k);
        if (t == st.types.end()) return false;
        Type& x = t->second;
        if (x.color == 2) return true;
        if (x.color == 1) {
            std::string cyc;
            auto at = std::find(stack.begin(), stack.end(), k);
            for (auto it = at; it != stack.end(); ++it) cyc += *it + " -> ";
            st.fail("the split graph has a cycle: " + cyc + k);
            return false;
        }
        if (x.status == "leaf") {
            x.color = 2;
            x.tree_splits = x.tree_depth = 0;
            x.quality = leaf_quality(rotation_of(x));
            return true;
        }
        auto s = st.splits.find(k);
        if (s == st.splits.end()) return false;
        const Link& sp = s->second;
        x.color = 1;
        stack.push_back(k);
        bool ok = visit(sp.child1) && visit(sp.child2);
        stack.pop_back();
        x.color = 2;
        if (!ok) return false;
        const Type &a = st.types.at(sp.child1), &b = st.types.at(sp.child2);  // visit found both
        x.tree_splits = 1 + a.tree_splits + b.tree_splits;
        x.tree_depth = 1 + std::max(a.tree_depth, b.tree_depth);
        x.quality = std::min(a.quality, b.quality);
        if (x.tree_splits != x.tree_size)
            st.fail("type " + k + ": stored tree size " + std::to_string(x.tree_size) + " but the tree has " +
                    std::to_string(x.tree_splits) + " splits");
        if (x.tree_splits != sp.tree_size)
            st.fail("split of " + k + ": stored tree size " + std::to_string(sp.tree_size) + " but the tree has " +
                    std::to_string(x.tree_splits) + " splits");
        if (x.tree_depth != x.depth)
            st.fail("type " + k + ": stored depth " + std::to_string(x.depth) + " but the tree has depth " +
                    std::to_string(x.tree_depth));
        if (x.tree_depth != sp.depth)
            st.fail("split of " + k + ": stored depth " + std::to_string(sp.depth) + " but the tree has depth " +
                    std::to_string(x.tree_depth));
        return true;
    };
    for (auto& [k, t] : st.types)
        if (t.status == "certified" && t.color == 0 && !visit(k)) st.fail("type " + k + ": its decomposition does not reach only leaves");
}

/// The search's annotations (a table of claims hexnode-verify does not
/// re-derive, SCHEMA.md): each names a stored type, its quality bound is the
/// stored tree's (checked), and 0 <= optimum <= tree_size (checked); that
/// no tree at that bound has fewer splits is the search's claim, counted
/// and reported as not checked.
void check_annotations(State& st) {
    long tables = 0;
    query(st.db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'annotations'",
          [&](sqlite3_stmt* s) { col_int(s, 0, tables); });
    if (tables == 0) return;
    std::string e = query(st.db, "SELECT key, quality_bound, optimum FROM annotations", [&](sqlite3_stmt* s) {
        std::string key;
        long optimum = 0;
        const bool ok = col_text(s, 0, key) && sqlite3_column_type(s, 1) == SQLITE_FLOAT && col_int(s, 2, optimum);
        if (!ok) return st.fail("annotation of " + key + ": row cannot be parsed");
        const double q = sqlite3_column_double(s, 1);
        ++st.annotations;
        auto t = st.types.find(key);
        if (t == st.types.end()) return st.fail("annotation of " + key + ": no such type");
        const bool leaf = t->second.status == "leaf";
        if (!leaf && t->second.quality < 0) return st.fail("annotation of " + key + ": the type has no stored tree");
        const double real = leaf ? leaf_quality(rotation_of(t->second)) : t->second.quality;
        if (std::abs(real - q) > 1e-9)
            st.fail("annotation of " + key + ": quality bound " + std::to_string(q) + " but the stored tree's leaves give " +
                    std::to_string(real));
        if (optimum < 0 || optimum > t->second.tree_size)
            st.fail("annotation of " + key + ": optimum " + std::to_string(optimum) + " outside 0..tree_size (" +
                    std::to_string(t->second.tree_size) + ")");
    });
    if (!e.empty()) st.fail("reading annotations: " + e);
}

/// Each completeness claim (n, count, max valence): that many types with n
/// vertices (within the bound) are stored, they are pairwise non-isomorphic,
/// and, unbounded, the count is OEIS A000109's.
bool check_claims(State& st) {
    std::string e = query(st.db, "SELECT n, count, max_valence FROM complete", [&](sqlite3_stmt* s) {
        Claim c;
        if (!col_int(s, 0, c.n) || !col_int(s, 1, c.count) || !col_int(s, 2, c.max_valence)) return st.fail("complete: row cannot be parsed");
        st.claims.push_back(c);
    });
    if (!e.empty()) {
        st.fail("reading complete: " + e);
        return false;
    }
    std::unordered_map<long, std::vector<std::pair<const std::string*, const Type*>>> by_n;
    for (auto& [k, t] : st.types) by_n[t.n].push_back({&k, &t});
    for (const Claim& c : st.claims) {
        // The schema's domain: a row outside it is a fault, never a claim
        // that silently shrinks (n = 3 once made "n <= 0 complete").
        const std::string row = "complete: the row (n = " + std::to_string(c.n) + ", count = " + std::to_string(c.count) +
                                ", max_valence = " + std::to_string(c.max_valence) + ")";
        if (c.n < 4 || c.n > 1000 || c.count < 0 || (c.max_valence != 0 && c.max_valence < 3)) {
            st.fail(row + " is outside the schema's domain (n >= 4, count >= 0, max_valence 0 or >= 3)");
            continue;
        }
        std::set<uint64_t> codes;  // hashes of the canonical codes (equal hashes fail: at worst a false alarm)
        long have = 0;
        for (auto [k, t] : by_n[c.n]) {
            if (c.max_valence && t->max_valence > c.max_valence) continue;
            ++have;
            const uint64_t code = t->canon_hash;
            if (!codes.insert(code).second) st.fail("n = " + std::to_string(c.n) + ": type " + *k + " is isomorphic to another stored type");
        }
        const std::string claim = "claim n = " + std::to_string(c.n) + (c.max_valence ? ", valence <= " + std::to_string(c.max_valence) : "") + ": ";
        if (have != c.count) st.fail(claim + std::to_string(c.count) + " types claimed, " + std::to_string(have) + " stored");
        // A bound D >= n - 1 bounds nothing (no degree exceeds n - 1).
        const bool unbounded = c.max_valence == 0 || c.max_valence >= c.n - 1;
        if (unbounded && a000109(c.n) >= 0 && c.count != a000109(c.n))
            st.fail(claim + std::to_string(c.count) + " types claimed, but there are " + std::to_string(a000109(c.n)) + " (OEIS A000109)");
        if (unbounded) continue;
        // A real bound: against plantri's counts by maximum degree (n <= 16).
        const long known = verify::count_with_max_degree(c.n, c.max_valence);
        if (known < 0) ++st.bounded_claims;
        else if (c.count != known)
            st.fail(claim + std::to_string(c.count) + " types claimed, but there are " + std::to_string(known) +
                    " (plantri's triangulations counted by maximum degree)");
        else ++st.bounded_checked;
    }
    return true;
}

/// Every check, in order; a check whose input could not be read stops the rest.
void verify_database(State& st, const std::string& path) {
    if (!check_file(st, path) || !read_types(st) || !read_and_check_splits(st)) return;
    check_certified_split(st);
    check_trees(st);
    check_annotations(st);
    check_claims(st);
    if (st.types.empty()) st.fail("the database holds no types");
}

/// The largest N such that claims cover every n = 4..N.
long complete_up_to(std::vector<Claim> claims) {
    std::sort(claims.begin(), claims.end(), [](const Claim& a, const Claim& b) { return a.n < b.n; });
    long max_complete = 0;
    for (size_t i = 0; i < claims.size() && claims[i].n == static_cast<long>(4 + i); ++i) max_complete = claims[i].n;
    return max_complete;
}

}  // namespace

/// The SHA-256 of a file's bytes ("" when it cannot be read).
std::string file_sha256(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return "";
    verify::Sha256 h;
    std::vector<char> buf(1 << 16);
    for (size_t k; (k = std::fread(buf.data(), 1, buf.size(), f)) > 0;) h.update(buf.data(), k);
    std::fclose(f);
    return h.hex();
}

/// This process's CPU seconds (user and system) and peak resident memory in bytes.
std::pair<double, long> resources() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const double cpu = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    return {cpu, u.ru_maxrss * 1024L};
}

/// --theorem: the database first (the stream's base types and exceptions
/// point into it), then the stream. Prints the verdict; returns the exit code.
int verify_theorem_run(const std::vector<std::string>& streams, const std::string& db, bool json, const verify::TheoremOptions& opt) {
    const size_t max_failures = opt.max_failures;
    State st;
    st.threads = opt.threads;
    verify_database(st, db);
    std::set<std::string> certified;
    for (auto& [k, t] : st.types)
        if (t.status == "leaf" || t.status == "certified") {
            std::vector<uint8_t> c;
            verify::canonical_code(rotation_of(t), c);
            certified.insert(std::string(c.begin(), c.end()));
        }
    verify::TheoremReport rep;
    if (st.failures.empty()) rep = verify::check_theorem(streams, certified, opt);
    std::vector<std::string> failures;
    for (auto& f : st.failures) failures.push_back("database " + db + ": " + f);
    failures.insert(failures.end(), rep.failures.begin(), rep.failures.end());
    const bool ok = failures.empty();
    const bool bucket = opt.bucket >= 0;
    const double rate = rep.seconds > 0 ? rep.records / rep.seconds : 0;
    const auto [cpu, peak] = resources();
    if (json) {
        std::cout << "{\"verified\": " << (ok ? "true" : "false") << ", \"theorem_up_to\": " << (ok && !bucket ? rep.max_n : 0) << ", \"types\": " << rep.records
                  << ", \"leaves\": " << rep.leaves << ", \"splits\": " << rep.splits << ", \"database\": " << rep.database
                  << ", \"chunks\": " << rep.chunks << ", \"per_n\": [";
        for (size_t n = 4; n < rep.per_n.size(); ++n) std::cout << (n > 4 ? ", " : "") << "{\"n\": " << n << ", \"types\": " << rep.per_n[n] << "}";
        std::cout << "], \"compressed_bytes\": " << rep.compressed_bytes << ", \"bytes_per_type\": "
                  << (rep.records ? static_cast<double>(rep.compressed_bytes) / rep.records : 0) << ", \"seconds\": " << rep.seconds
                  << ", \"types_per_second\": " << rate << ", \"max_vertices\": " << rep.max_n << ", \"format\": \""
                  << (rep.format ? std::string(1, rep.format) : std::string()) << "\"";
        if (rep.format == 'B') std::cout << ", \"run_id\": \"" << verify::run_id_text(rep.run_id) << "\", \"buckets\": " << rep.buckets;
        if (bucket) std::cout << ", \"bucket\": " << opt.bucket << ", \"database_records\": " << rep.database;
        std::cout << ", \"collisions_resolved\": " << rep.collisions << ", \"files\": [";
        for (size_t i = 0; i < rep.files.size(); ++i)
            std::cout << (i ? ", " : "") << "{\"path\": \"" << escape(rep.files[i].path) << "\", \"bytes\": " << rep.files[i].bytes
                      << ", \"sha256\": \"" << rep.files[i].sha256 << "\"}";
        std::cout << "], \"database\": {\"path\": \"" << escape(db) << "\", \"sha256\": \"" << file_sha256(db) << "\"}, \"cpu_seconds\": " << cpu
                  << ", \"peak_memory_bytes\": " << peak << ", \"memory_bound_bytes\": " << opt.memory << ", ";
        print_failures_json(failures, max_failures);
    } else if (ok && bucket) {
        std::cout << "VERIFIED: bucket " << opt.bucket << " of " << rep.buckets << " (run " << verify::run_id_text(rep.run_id) << ", n <= " << rep.max_n
                  << "): " << rep.records << " distinct types, each decomposable; join the buckets' --json reports with hexnode-verify --join\n";
    } else if (ok) {
        std::cout << "VERIFIED: theorem for n <= " << rep.max_n << ": " << rep.records << " distinct types, each decomposable ("
                  << rep.leaves << " leaves, " << rep.splits << " split into smaller types, " << rep.database
                  << " certified in the database; " << static_cast<long>(rate) << " types/s)\n";
    } else {
        print_not_verified(failures, max_failures);
    }
    return ok ? 0 : 1;
}

/// --join: the buckets' reports add up to the theorem. Exit 0 only when they do.
int join_run(const std::vector<std::string>& reports, bool json, size_t max_failures) {
    const verify::JoinReport r = verify::join_bucket_reports(reports);
    const bool ok = r.failures.empty();
    if (json) {
        std::cout << "{\"verified\": " << (ok ? "true" : "false") << ", \"theorem_up_to\": " << (ok ? r.max_n : 0) << ", \"types\": " << r.types
                  << ", \"leaves\": " << r.leaves << ", \"splits\": " << r.splits << ", \"database\": " << r.database << ", \"chunks\": " << r.chunks
                  << ", \"per_n\": [";
        for (size_t n = 4; n < r.per_n.size(); ++n) std::cout << (n > 4 ? ", " : "") << "{\"n\": " << n << ", \"types\": " << r.per_n[n] << "}";
        std::cout << "], \"run_id\": \"" << escape(r.run_id) << "\", \"buckets\": " << r.buckets << ", \"reports\": " << reports.size()
                  << ", \"collisions_resolved\": " << r.collisions << ", \"database_sha256\": \"" << escape(r.database_sha256)
                  << "\", \"compressed_bytes\": " << r.compressed_bytes << ", \"cpu_seconds\": " << r.cpu_seconds
                  << ", \"peak_memory_bytes\": " << r.peak_memory_bytes << ", ";
        print_failures_json(r.failures, max_failures);
    } else if (ok) {
        std::cout << "VERIFIED: theorem for n <= " << r.max_n << ": " << r.types << " distinct types, each decomposable (" << r.buckets
                  << " buckets of run " << r.run_id << ", " << r.collisions << " hash collisions resolved; " << r.cpu_seconds << " CPU-s)\n";
    } else {
        print_not_verified(r.failures, max_failures);
    }
    return ok ? 0 : 1;
}

int main(int argc, char** argv) {
    std::string path, db;
    std::vector<std::string> streams, reports;
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool json = false, stats = false, reference = false;
    size_t max_failures = 20;
    verify::TheoremOptions topt;
    const char* usage =
        "usage: hexnode-verify DB [--threads T] [--json] [--stats] [--max-failures N] [--reference]\n"
        "       hexnode-verify --theorem STREAM [--theorem STREAM ...] --db DB [--bucket b/m] [--memory MB] [--threads T] [--json]\n"
        "                      [--max-failures N] [--reference]   (STREAM - : standard input)\n"
        "       hexnode-verify --join REPORT [REPORT ...] [--json]   (the --json reports of every bucket b/m)\n";
    // A whole number in lo..hi, or exit 2 naming the option.
    auto number = [](const std::string& option, const char* text, long lo, long hi, long& out) {
        char* end = nullptr;
        errno = 0;
        out = std::strtol(text, &end, 10);
        if (errno != 0 || end == text || *end != '\0' || out < lo || out > hi) {
            std::cerr << "hexnode-verify: " << option << " " << text << ": expected a whole number in " << lo << ".." << hi << "\n";
            return false;
        }
        return true;
    };
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--json") json = true;
        else if (a == "--theorem" && i + 1 < argc) streams.push_back(argv[++i]);
        else if (a == "--join") {
            while (i + 1 < argc && argv[i + 1][0] != '-') reports.push_back(argv[++i]);
            if (reports.empty()) {
                std::cerr << "hexnode-verify: --join needs the buckets' reports\n" << usage;
                return 2;
            }
        } else if (a == "--bucket" && i + 1 < argc) {
            const std::string v = argv[++i];
            const auto slash = v.find('/');
            long b = -1, m = 0;
            if (slash == std::string::npos || !number("--bucket's m", v.substr(slash + 1).c_str(), 1, 4096, m) ||
                !number("--bucket's b", v.substr(0, slash).c_str(), 0, m - 1, b))
                return 2;
            topt.bucket = static_cast<int>(b), topt.buckets = static_cast<int>(m);
        } else if (a == "--memory" && i + 1 < argc) {
            long mb = 0;
            if (!number("--memory", argv[++i], 1, 1L << 30, mb)) return 2;
            topt.memory = static_cast<size_t>(mb) << 20;
        } else if (a == "--hash-bits" && i + 1 < argc) {
            long bits = 0;
            if (!number("--hash-bits", argv[++i], 1, 64, bits)) return 2;
            topt.hash_bits = static_cast<int>(bits);
        }
        else if (a == "--db" && i + 1 < argc) db = argv[++i];
        else if (a == "--threads" && i + 1 < argc) {
            threads = std::atoi(argv[++i]);
            if (threads < 1 || threads > 256) {
                std::cerr << "hexnode-verify: --threads " << argv[i] << " outside 1..256\n";
                return 2;
            }
        }
        else if (a == "--stats") stats = true;
        else if (a == "--reference") reference = true;
        else if (a == "--max-failures" && i + 1 < argc) max_failures = std::strtoul(argv[++i], nullptr, 10);
        else if (a == "-h" || a == "--help") {
            std::cout << usage << "Checks a hexnode certificate database without search; exit 0 only when everything holds.\n"
                      << "--reference: the plain checks (reference.h) on one thread, without the fast paths; the same verdict, slower.\n"
                      << "--hash-bits B: compare only the top B bits of each hash (1..64), to test the second pass that resolves collisions.\n";
            return 0;
        } else if (a == "--theorem" || a == "--db" || a == "--threads" || a == "--max-failures" || a == "--bucket" || a == "--memory" ||
                   a == "--hash-bits") {
            std::cerr << "hexnode-verify: " << a << " needs a value\n" << usage;
            return 2;
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "hexnode-verify: unknown option " << a << "\n";
            return 2;
        } else if (path.empty()) path = a;
        else {
            std::cerr << "hexnode-verify: more than one database given\n";
            return 2;
        }
    }
    if (reference) verify::use_reference(true), threads = 1;
    if (!reports.empty()) {
        if (!streams.empty() || !db.empty() || !path.empty()) {
            std::cerr << "hexnode-verify: --join reads the buckets' reports alone (no stream, no database)\n" << usage;
            return 2;
        }
        try {
            return join_run(reports, json, max_failures);
        } catch (const std::exception& e) {
            std::cerr << "hexnode-verify: " << e.what() << "\n";
            return 2;
        }
    }
    if ((topt.bucket >= 0 || topt.memory > 0 || topt.hash_bits != 64) && streams.empty()) {
        std::cerr << "hexnode-verify: --bucket, --memory and --hash-bits apply to --theorem\n" << usage;
        return 2;
    }
    if (std::count(streams.begin(), streams.end(), "-") > 1) {
        std::cerr << "hexnode-verify: standard input (--theorem -) can be read once\n";
        return 2;
    }
    if (!streams.empty() || !db.empty()) {
        if (streams.empty() || db.empty() || !path.empty()) {
            std::cerr << "hexnode-verify: --theorem needs its streams and --db DB, and no other database\n" << usage;
            return 2;
        }
        topt.threads = threads, topt.max_failures = max_failures, topt.digests = json;
        return verify_theorem_run(streams, db, json, topt);
    }
    if (path.empty()) {
        std::cerr << usage;
        return 2;
    }
    const auto t0 = std::chrono::steady_clock::now();
    State st;
    st.threads = threads;
    verify_database(st, path);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long max_complete = complete_up_to(st.claims);
    const bool ok = st.failures.empty();
    const double rate = st.split_seconds > 0 ? st.splits.size() / st.split_seconds : 0;
    if (json) {
        std::cout << "{\"verified\": " << (ok ? "true" : "false") << ", \"types\": " << st.types.size() << ", \"splits\": " << st.splits.size()
                  << ", \"complete_up_to\": " << max_complete << ", \"annotations_optimality_unchecked\": " << st.annotations
                  << ", \"prop1_outcomes_unchecked\": " << st.prop1_unchecked << ", \"bounded_claims_not_independent\": " << st.bounded_claims << ", \"bounded_claims_checked\": " << st.bounded_checked
                  << ", \"seconds\": " << secs << ", \"types_per_second\": " << (secs > 0 ? st.types.size() / secs : 0) << ", \"splits_per_second\": " << rate
                  << ", ";
        print_failures_json(st.failures, max_failures);
    } else if (ok) {
        std::cout << "VERIFIED: " << st.types.size() << " types, " << st.splits.size() << " splits, n <= " << max_complete << " complete";
        if (st.bounded_checked > 0)
            std::cout << " (" << st.bounded_checked << " of the counts under a valence bound, checked against plantri's counts by maximum degree)";
        if (st.bounded_claims > 0)
            std::cout << " (" << st.bounded_claims << " of the counts under a valence bound, for n > 16: stored, not independently known)";
        if (st.annotations > 0)
            std::cout << "; " << st.annotations << " annotations: quality bounds checked, optimality claims not checked";
        if (st.prop1_unchecked > 0)
            std::cout << "; " << st.prop1_unchecked << " Proposition 1 outcomes of types split otherwise not checked";
        std::cout << "\n";
    } else {
        print_not_verified(st.failures, max_failures);
    }
    if (stats)
        std::cerr << "hexnode-verify: " << st.types.size() << " types, " << st.splits.size() << " splits in " << secs
                  << " s (" << static_cast<long>(secs > 0 ? st.types.size() / secs : 0) << " types/s end to end); splits checked at "
                  << static_cast<long>(rate) << " /s\n";
    return ok ? 0 : 1;
}
