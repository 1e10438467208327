#include "prover.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "atomic_file.h"
#include "canonical.h"
#include "certificate_db.h"
#include "cycles.h"
#include "proposition1.h"
#include "error.h"
#include "generator.h"
#include "minimal_tree.h"
#include "signature.h"
#include "split.h"

namespace hexnode {

namespace {

/// The re-check: a simple cycle, valid children, both smaller.
bool recheck(const Triangulation& t, const std::vector<int>& cycle) {
    SplitResult r = split(t, cycle);  // throws on a bad cycle
    r.t1.validate();
    r.t2.validate();
    return r.t1.n() < t.n() && r.t2.n() < t.n();
}

}  // namespace

ProveVerdict prove_one(const Triangulation& t) {
    ProveVerdict v;
    if (is_leaf(t)) {
        v.rule = Rule::leaf;
        v.prop1 = Prop1Status::not_applicable;
        return v;
    }
    auto p = proposition1(t);
    v.prop1 = p.status;
    if (t.max_degree() <= 5) {
        v.rule = Rule::base;
        return v;
    }
    if (p.status == Prop1Status::found) {
        if (!recheck(t, p.cycle)) throw std::logic_error("Proposition 1 split failed its re-check");
        v.rule = Rule::prop1;
        v.cycle = p.cycle;
        return v;
    }
    for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
        auto [l, r] = cycle_sides(t, c);
        if (l < 2 || r < 2) return true;
        if (!recheck(t, c)) throw std::logic_error("shrinking split failed its re-check");
        v.rule = Rule::shrinking;
        v.cycle = c;
        return false;
    });
    if (v.rule != Rule::shrinking) v.rule = Rule::exception;
    return v;
}

namespace {

struct Row {
    long total = 0, leaf = 0, base = 0, prop1 = 0, shrinking = 0, exceptions = 0, no_path = 0, not_shrinking = 0;
    double seconds = 0;
    void add(const Row& o) {
        total += o.total, leaf += o.leaf, base += o.base, prop1 += o.prop1, shrinking += o.shrinking;
        exceptions += o.exceptions, no_path += o.no_path, not_shrinking += o.not_shrinking, seconds += o.seconds;
    }
};

nlohmann::json row_json(int n, const Row& r) {
    return {{"n", n}, {"total", r.total}, {"leaf", r.leaf}, {"base", r.base}, {"prop1", r.prop1}, {"shrinking", r.shrinking},
            {"exceptions", r.exceptions}, {"unresolved", 0}, {"prop1_no_path", r.no_path},
            {"prop1_not_shrinking", r.not_shrinking}, {"seconds", r.seconds}};
}

Row row_of(const nlohmann::json& j) {
    Row r;
    r.total = j.at("total"), r.leaf = j.at("leaf"), r.base = j.at("base"), r.prop1 = j.at("prop1");
    r.shrinking = j.at("shrinking"), r.exceptions = j.at("exceptions"), r.no_path = j.at("prop1_no_path");
    r.not_shrinking = j.at("prop1_not_shrinking"), r.seconds = j.at("seconds");
    return r;
}

/// The exception list entry of a type, with its resolution.
nlohmann::json resolve(const Triangulation& t, int slack, int max_splits) {
    auto cf = canonical_form(t);
    auto m = minimal_tree(t, t.n() + slack, max_splits);
    return {{"key", cf.key}, {"signature", signature_of(t).str()}, {"n", t.n()}, {"resolved", m.found},
            {"splits", m.cost}, {"recipe", m.recipe_lines()}};
}

/// Aggregate chunk reports into rows and the exception list.
nlohmann::json summarise(const ProveOptions& o, const std::map<int, nlohmann::json>& done) {
    std::map<int, Row> rows;
    nlohmann::json exc = nlohmann::json::array();
    std::vector<int> ks;
    for (auto& [k, c] : done) {
        ks.push_back(k);
        for (auto& r : c.at("rows")) {
            Row x = row_of(r);
            rows[r.at("n").get<int>()].add(x);
        }
        for (auto& e : c.at("exceptions")) exc.push_back(e);
    }
    std::sort(exc.begin(), exc.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
        return std::make_pair(a.at("n").get<int>(), a.at("key").get<std::string>()) <
               std::make_pair(b.at("n").get<int>(), b.at("key").get<std::string>());
    });
    nlohmann::json j;
    j["max_vertices"] = o.max_n;
    j["min_vertices"] = o.min_n;
    j["chunks"] = o.chunks;
    j["part"] = std::to_string(o.part + 1) + "/" + std::to_string(o.parts);
    j["chunks_done"] = ks;
    j["rows"] = nlohmann::json::array();
    for (int n = o.min_n; n <= o.max_n; ++n) {
        auto r = row_json(n, rows[n]);
        long unresolved = 0;
        for (auto& e : exc)
            if (e.at("n") == n && !e.at("resolved").get<bool>()) ++unresolved;
        r["unresolved"] = unresolved;
        j["rows"].push_back(r);
    }
    j["exceptions"] = exc;
    if (o.parts > 1) {
        j["chunk_reports"] = nlohmann::json::array();
        for (auto& [k, c] : done) j["chunk_reports"].push_back(c);
    }
    return j;
}

}  // namespace

nlohmann::json prove(const ProveOptions& o) {
    if (o.max_n < 4 || o.max_n > 20) throw InputError("--max-vertices " + std::to_string(o.max_n) + " outside 4..20");
    if (o.min_n < 4 || o.min_n > o.max_n) throw InputError("--min-vertices " + std::to_string(o.min_n) + " outside 4..N");
    if (o.chunks < 1 || o.chunks > 100000) throw InputError("--chunks " + std::to_string(o.chunks) + " outside 1..100000");
    if (o.parts < 1 || o.part < 0 || o.part >= o.parts) throw InputError("--part: expected 1 <= i <= m");
    std::map<int, nlohmann::json> done;
    if (!o.checkpoint.empty()) {
        std::ifstream in(o.checkpoint);
        if (in) {
            nlohmann::json cp;
            try {
                in >> cp;
            } catch (const std::exception& e) {
                throw InputError("checkpoint " + o.checkpoint + " is not valid JSON: " + e.what());
            }
            if (cp.value("max_vertices", -1) != o.max_n || cp.value("min_vertices", -1) != o.min_n ||
                cp.value("chunks", -1) != o.chunks)
                throw InputError("checkpoint " + o.checkpoint + " belongs to another run (different N, M or chunks)");
            for (auto& c : cp.at("completed")) done[c.at("chunk").get<int>()] = c;
        }
    }
    std::vector<int> todo;
    for (int k = o.part; k < o.chunks; k += o.parts)
        if (!done.count(k)) todo.push_back(k);
    std::mutex mu;
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    auto save = [&] {
        if (o.checkpoint.empty()) return;
        nlohmann::json cp{{"max_vertices", o.max_n}, {"min_vertices", o.min_n}, {"chunks", o.chunks}, {"completed", nlohmann::json::array()}};
        for (auto& [k, c] : done) cp["completed"].push_back(c);
        AtomicFile f(o.checkpoint);
        f.stream() << cp.dump() << "\n";
        f.commit();
    };
    auto worker = [&] {
        try {
            for (;;) {
                size_t i = next++;
                if (i >= todo.size()) return;
                const int k = todo[i];
                GeneratorOptions g;
                g.min_n = o.min_n;
                g.max_n = o.max_n;
                g.part = k;
                g.parts = o.chunks;
                g.threads = 1;
                std::vector<Row> rows(o.max_n + 1);
                nlohmann::json exc = nlohmann::json::array();
                generate(g, [&](const GeneratedMap& m) {
                    const auto t0 = std::chrono::steady_clock::now();
                    Triangulation t = m.to_triangulation();
                    ProveVerdict v = prove_one(t);
                    Row& r = rows[t.n()];
                    ++r.total;
                    if (v.prop1 == Prop1Status::no_path) ++r.no_path;
                    if (v.prop1 == Prop1Status::found_not_shrinking) ++r.not_shrinking;
                    switch (v.rule) {
                        case Rule::leaf: ++r.leaf; break;
                        case Rule::base: ++r.base; break;
                        case Rule::prop1: ++r.prop1; break;
                        case Rule::shrinking: ++r.shrinking; break;
                        case Rule::none: case Rule::fixpoint: throw std::logic_error("prove_one gave a rule of certify");
                        case Rule::exception:
                            ++r.exceptions;
                            exc.push_back(resolve(t, o.slack, o.max_splits));
                            break;
                    }
                    r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                });
                nlohmann::json c{{"chunk", k}, {"rows", nlohmann::json::array()}, {"exceptions", exc}};
                for (int n = o.min_n; n <= o.max_n; ++n) c["rows"].push_back(row_json(n, rows[n]));
                std::lock_guard<std::mutex> lock(mu);
                done[k] = c;
                save();
                if (o.progress)
                    o.progress("prove: chunk " + std::to_string(k) + " done (" + std::to_string(done.size()) + " of this part's " +
                               std::to_string((o.chunks - o.part + o.parts - 1) / o.parts) + ")");
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mu);
            if (!failure) failure = std::current_exception();
        }
    };
    std::vector<std::thread> th;
    for (int t = 0; t < std::max(1, o.threads); ++t) th.emplace_back(worker);
    for (auto& x : th) x.join();
    if (failure) std::rethrow_exception(failure);
    return summarise(o, done);
}

nlohmann::json merge_prove_reports(const std::vector<nlohmann::json>& parts) {
    if (parts.empty()) throw InputError("--merge: no part files");
    ProveOptions o;
    try {
        o.max_n = parts[0].at("max_vertices");
        o.min_n = parts[0].at("min_vertices");
        o.chunks = parts[0].at("chunks");
    } catch (const std::exception& e) {
        throw InputError(std::string("--merge: part 1 is not a prove report: ") + e.what());
    }
    std::map<int, nlohmann::json> done;
    for (size_t i = 0; i < parts.size(); ++i) {
        const auto& p = parts[i];
        if (p.value("max_vertices", -1) != o.max_n || p.value("min_vertices", -1) != o.min_n || p.value("chunks", -1) != o.chunks)
            throw InputError("--merge: part " + std::to_string(i + 1) + " has other bounds (N, M or chunks) than part 1");
        if (!p.contains("chunk_reports"))
            throw InputError("--merge: part " + std::to_string(i + 1) + " has no chunk_reports (write parts with --part)");
        for (auto& c : p.at("chunk_reports")) {
            int k = c.at("chunk");
            if (done.count(k)) throw InputError("--merge: chunk " + std::to_string(k) + " appears in more than one part");
            done[k] = c;
        }
    }
    for (int k = 0; k < o.chunks; ++k)
        if (!done.count(k)) throw InputError("--merge: chunk " + std::to_string(k) + " of " + std::to_string(o.chunks) + " is missing");
    o.parts = 1;
    return summarise(o, done);
}

void check_base_types(const std::string& db_path) {
    if (!std::filesystem::exists(db_path))
        throw InputError("database " + db_path + " does not exist: the base types (all degrees <= 5) must be certified in it");
    CertificateDb db(db_path, false);
    long base = 0;
    for (auto& r : db.all_types())
        if (r.max_valence <= 5) {
            if (r.status == TypeStatus::open)
                throw InputError("database " + db_path + ": base type " + r.signature + " is " + name(r.status));
            ++base;
        }
    if (base != 11)
        throw InputError("database " + db_path + " holds " + std::to_string(base) + " of the 11 base types (all degrees <= 5)");
}

}  // namespace hexnode
