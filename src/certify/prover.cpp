#include "prover.h"

#include <cstdint>
#include <cstdio>

#include <algorithm>
#include <cctype>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <random>
#include <thread>

#include "atomic_file.h"
#include "canonical.h"
#include "certificate_db.h"
#include "cycles.h"
#include "proposition1.h"
#include "error.h"
#include "certificate_stream.h"
#include "generator.h"
#include "minimal_tree.h"
#include "signature.h"

namespace hexnode {

namespace {

/// The re-check of a split before it counts: a simple cycle of t (k >= 3
/// distinct vertices, consecutive ones adjacent) whose sides each hold at
/// least two vertices, and together with the cycle all n. Both children are
/// then valid and smaller without building them: a child is one side's
/// closed disk coned off by a new apex, so a cycle vertex keeps its two
/// cycle neighbours and gains the apex (degree >= 3), the apex has degree
/// k >= 3, no edge is doubled (the apex is new; every other edge is t's and
/// lies on one side or on the cycle), and the child has |side| + k + 1
/// vertices, fewer than n exactly when the other side holds two or more.
/// (split() builds children and its tests check them; hexnode-verify
/// --theorem re-checks every record on its own.) Cost O(n + E).
bool recheck(const Triangulation& t, const std::vector<int>& cycle) {
    const int k = static_cast<int>(cycle.size());
    if (k < 3) return false;
    std::vector<char> on(t.n(), 0);
    for (int c : cycle) {
        if (c < 0 || c >= t.n() || on[c]) return false;
        on[c] = 1;
    }
    for (int i = 0; i < k; ++i)
        if (t.find_dart(cycle[i], cycle[(i + 1) % k]) < 0) return false;
    auto [l, r] = cycle_sides(t, cycle);
    return l >= 2 && r >= 2 && l + r + k == t.n();
}

/// recheck on a generated map, given the cycle's sides as cycle_sides
/// counted them (the same count twice is the same count): a simple cycle of
/// m's edges, two or more vertices on each side, and the sides and the
/// cycle together all n. Cost O(k).
bool recheck(const GeneratedMap& m, const std::vector<int>& cycle, std::pair<int, int> sides) {
    const int k = static_cast<int>(cycle.size());
    if (k < 3) return false;
    uint64_t on = 0;
    for (int c : cycle) {
        if (c < 0 || c >= m.n || (on >> c & 1)) return false;
        on |= uint64_t{1} << c;
    }
    for (int i = 0; i < k; ++i)
        if (!(m.nbr[cycle[i]] >> cycle[(i + 1) % k] & 1)) return false;
    auto [l, r] = sides;
    return l >= 2 && r >= 2 && l + r + k == m.n;
}

}  // namespace

/// The generator's split level for the chunks of this run: what a chunk
/// holds depends on it, so it salts the checksum (a checkpoint written by a
/// hexnode that cut chunks elsewhere is refused).
static int chunk_split_level(const ProveOptions& o) {
    GeneratorOptions g;
    g.min_n = o.min_n;
    g.max_n = o.max_n;
    g.parts = o.chunks;
    return split_level(g);
}

/// FNV-1a (64 bits) of the chunk's JSON without its checksum, salted with
/// the run's parameters and split level: a chunk copied from another run,
/// edited by hand or damaged on disk no longer matches. (Not a defence against a forger, who
/// could recompute it; the counts are also held against OEIS A000109.)
std::string prove_chunk_checksum(const nlohmann::json& c, const ProveOptions& o) {
    nlohmann::json x = c;
    x.erase("checksum");
    // A bucketed run's chunks write other files: its bucket count is salted
    // in (only then, so that earlier runs' checksums still hold).
    const std::string text = std::to_string(o.max_n) + " " + std::to_string(o.min_n) + " " + std::to_string(o.chunks) + " " +
                             std::to_string(o.slack) + " " + std::to_string(o.max_splits) + " L" + std::to_string(chunk_split_level(o)) +
                             (o.buckets > 0 ? " B" + std::to_string(o.buckets) : std::string()) + "|" + x.dump();
    uint64_t h = 1469598103934665603ull;
    for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string format_run_id(uint64_t id) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(id));
    return buf;
}

uint64_t parse_run_id(const std::string& text, const std::string& where) {
    const bool hex = text.size() == 16 && std::all_of(text.begin(), text.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
    const uint64_t id = hex ? std::stoull(text, nullptr, 16) : 0;
    if (id == 0) throw InputError(where + ": run id \"" + text + "\" is not 16 hex digits (and not all zero)");
    return id;
}

uint64_t random_run_id() {
    std::random_device rd;
    uint64_t id = 0;
    while (id == 0) id = uint64_t{rd()} << 32 ^ rd();
    return id;
}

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

bool prove_fast(const GeneratedMap& m, ProveVerdict& v) {
    int odd = 0, odd_degree[2] = {0, 0}, max_degree = 0;
    for (int x = 0; x < m.n; ++x) {
        const int d = m.deg[x];
        max_degree = std::max(max_degree, d);
        if (d == 4) continue;
        if (odd < 2) odd_degree[odd] = d;
        ++odd;
    }
    v.cycle.clear();
    v.prop1 = Prop1Status::not_applicable;
    if (odd == 0 || (odd == 2 && odd_degree[0] == odd_degree[1])) {  // classify: regular or a curve
        v.rule = Rule::leaf;
        return true;
    }
    if (max_degree <= 5) {  // no vertex for Proposition 1
        v.rule = Rule::base;
        return true;
    }
    std::pair<int, int> sides;
    if (!proposition1_shrinking(m, v.cycle, sides)) return false;
    if (!recheck(m, v.cycle, sides)) throw std::logic_error("Proposition 1 split failed its re-check");
    v.rule = Rule::prop1;
    v.prop1 = Prop1Status::found;
    return true;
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

/// A chunk record read from a checkpoint or a part file: every field there
/// with the right type and range, rows for exactly n = M..N whose rules add
/// up, one exception entry per counted exception, and a matching checksum.
/// Throws InputError naming `where`, the chunk and the field.
void validate_chunk(const nlohmann::json& c, const ProveOptions& o, const std::string& where) {
    auto bad = [&](const std::string& what) { throw InputError(where + ": " + what); };
    if (!c.is_object()) bad("a chunk record is not an object");
    if (!c.contains("chunk") || !c["chunk"].is_number_integer()) bad("a chunk record has no integer \"chunk\"");
    const long k = c["chunk"].get<long>();
    const std::string ck = "chunk " + std::to_string(k) + ": ";
    if (k < 0 || k >= o.chunks) bad(ck + "outside 0.." + std::to_string(o.chunks - 1) + " (--chunks " + std::to_string(o.chunks) + ")");
    if (!c.contains("checksum") || !c["checksum"].is_string()) bad(ck + "no checksum (written by an older hexnode, or edited)");
    if (c["checksum"].get<std::string>() != prove_chunk_checksum(c, o))
        bad(ck + "checksum mismatch: the record was changed after it was written, or belongs to another run");
    if (!c.contains("rows") || !c["rows"].is_array() || c["rows"].size() != static_cast<size_t>(o.max_n - o.min_n + 1))
        bad(ck + "\"rows\" must hold one row per n = " + std::to_string(o.min_n) + ".." + std::to_string(o.max_n));
    std::map<int, long> exceptions;
    for (size_t i = 0; i < c["rows"].size(); ++i) {
        const auto& r = c["rows"][i];
        const int n = o.min_n + static_cast<int>(i);
        const std::string rw = ck + "row " + std::to_string(i) + ": ";
        if (!r.is_object() || !r.contains("n") || r["n"] != n) bad(rw + "expected n = " + std::to_string(n));
        for (const char* f : {"total", "leaf", "base", "prop1", "shrinking", "exceptions", "prop1_no_path", "prop1_not_shrinking"})
            if (!r.contains(f) || !r[f].is_number_integer() || r[f].get<long>() < 0) bad(rw + "\"" + f + "\" is not a count");
        if (!r.contains("seconds") || !r["seconds"].is_number() || r["seconds"].get<double>() < 0) bad(rw + "\"seconds\" is not a time");
        const long sum = r["leaf"].get<long>() + r["base"].get<long>() + r["prop1"].get<long>() + r["shrinking"].get<long>() +
                         r["exceptions"].get<long>();
        if (sum != r["total"].get<long>()) bad(rw + "leaf + base + prop1 + shrinking + exceptions != total");
        exceptions[n] = r["exceptions"].get<long>();
    }
    if (!c.contains("exceptions") || !c["exceptions"].is_array()) bad(ck + "no \"exceptions\" list");
    for (const auto& e : c["exceptions"]) {
        if (!e.is_object() || !e.contains("n") || !e["n"].is_number_integer() || !e.contains("key") || !e["key"].is_string() ||
            !e.contains("signature") || !e["signature"].is_string() || !e.contains("resolved") || !e["resolved"].is_boolean() ||
            !e.contains("splits") || !e["splits"].is_number_integer() || !e.contains("recipe") || !e["recipe"].is_array())
            bad(ck + "an exception entry lacks n, key, signature, resolved, splits or recipe");
        --exceptions[e["n"].get<int>()];
    }
    for (auto& [n, left] : exceptions)
        if (left != 0) bad(ck + "n = " + std::to_string(n) + ": the exception list does not match the row's count");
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
    j["slack"] = o.slack;
    j["max_splits"] = o.max_splits;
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

/// A whole run's totals against OEIS A000109 (where known): a chunk lost,
/// doubled or altered shows here even with a forged checksum.
void check_counts(const nlohmann::json& j, const std::string& what) {
    for (auto& r : j["rows"]) {
        const int n = r["n"];
        const uint64_t want = a000109(n);
        if (want > 0 && r["total"].get<uint64_t>() != want)
            throw InputError(what + ": the chunks count " + std::to_string(r["total"].get<uint64_t>()) + " types with n = " +
                             std::to_string(n) + ", but there are " + std::to_string(want) + " (OEIS A000109)");
    }
}

}  // namespace

nlohmann::json prove(const ProveOptions& options) {
    ProveOptions o = options;  // the run id may be filled in
    kProveMaxN.check(o.max_n);
    OptionRange<int>{"ProveOptions::min_n", 4, o.max_n}.check(o.min_n, " (4..max_n)");
    kProveChunks.check(o.chunks);
    if (o.parts < 1 || o.part < 0 || o.part >= o.parts)
        throw InputError("ProveOptions::part = " + std::to_string(o.part) + " of parts = " + std::to_string(o.parts) + ": expected 0 <= part < parts");
    OptionRange<int>{"ProveOptions::buckets", 0, kMaxBuckets}.check(o.buckets);
    if (o.only_bucket < -1 || o.only_bucket >= std::max(1, o.buckets) || (o.buckets == 0 && o.only_bucket >= 0))
        throw InputError("ProveOptions::only_bucket = " + std::to_string(o.only_bucket) + ": expected -1 or a bucket 0.." +
                         std::to_string(std::max(1, o.buckets) - 1) + " of a bucketed stream");
    const bool piped = o.certificates == "-";
    if (piped && !o.checkpoint.empty())
        throw InputError("a checkpoint with the certificate stream \"-\": the records of completed chunks are gone with the pipe, so the run cannot resume");
    if (piped && o.buckets > 1 && o.only_bucket < 0)
        throw InputError("the certificate stream \"-\" with " + std::to_string(o.buckets) + " buckets: standard output takes one bucket (--bucket b/m)");
    if (!o.certificates.empty() && std::filesystem::is_directory(o.certificates))
        throw InputError("the certificate stream " + o.certificates + " is a directory: give a file name");  // before any chunk file is written beside it
    std::map<int, nlohmann::json> done;
    // The stream files already assembled from this part's chunk files
    // (their chunk files are gone): kept while the file is there.
    std::set<std::string> assembled;
    if (!o.checkpoint.empty()) {
        std::ifstream in(o.checkpoint);
        if (in) {
            nlohmann::json cp;
            try {
                in >> cp;
            } catch (const std::exception& e) {
                throw InputError("checkpoint " + o.checkpoint + " is not valid JSON: " + e.what());
            }
            if (!cp.is_object() || cp.value("max_vertices", -1) != o.max_n || cp.value("min_vertices", -1) != o.min_n ||
                cp.value("chunks", -1) != o.chunks || cp.value("slack", -1) != o.slack || cp.value("max_splits", -1) != o.max_splits ||
                cp.value("buckets", 0) != o.buckets)
                throw InputError("checkpoint " + o.checkpoint +
                                 " belongs to another run (different N, M, chunks, slack, split budget or buckets)");
            if (cp.contains("run_id")) {
                const uint64_t id = parse_run_id(cp["run_id"].is_string() ? cp["run_id"].get<std::string>() : "", "checkpoint " + o.checkpoint);
                if (o.run_id != 0 && o.run_id != id)
                    throw InputError("checkpoint " + o.checkpoint + " is of run " + format_run_id(id) + ", not of the run id given, " +
                                     format_run_id(o.run_id));
                o.run_id = id;
            }
            if (cp.contains("assembled") && cp["assembled"].is_array())
                for (auto& f : cp["assembled"])
                    if (f.is_string()) assembled.insert(f.get<std::string>());
            if (!cp.contains("completed") || !cp["completed"].is_array())
                throw InputError("checkpoint " + o.checkpoint + ": no \"completed\" list");
            for (auto& c : cp["completed"]) {
                validate_chunk(c, o, "checkpoint " + o.checkpoint);
                const int k = c["chunk"].get<int>();
                if (k % o.parts != o.part)
                    throw InputError("checkpoint " + o.checkpoint + ": chunk " + std::to_string(k) + " is not in part " +
                                     std::to_string(o.part + 1) + "/" + std::to_string(o.parts));
                if (!done.emplace(k, c).second)
                    throw InputError("checkpoint " + o.checkpoint + ": chunk " + std::to_string(k) + " appears twice");
            }
        }
    }
    if (o.buckets > 0 && o.run_id == 0) o.run_id = random_run_id();  // not the checkpoint's: a new run
    const StreamLayout layout{o.buckets, o.only_bucket, o.run_id};
    const std::vector<std::string> files = o.certificates.empty() || piped ? std::vector<std::string>{} : certificate_files(o.certificates, layout);
    for (auto it = assembled.begin(); it != assembled.end();)
        it = std::count(files.begin(), files.end(), *it) && std::filesystem::is_regular_file(*it) ? std::next(it) : assembled.erase(it);
    std::vector<int> todo, mine;
    for (int k = o.part; k < o.chunks; k += o.parts) {
        mine.push_back(k);
        for (const auto& f : files)
            if (done.count(k) && !assembled.count(f) && !std::filesystem::is_regular_file(certificate_chunk_path(f, k))) {
                warn("checkpoint " + o.checkpoint + ": chunk " + std::to_string(k) + " has no certificate file (" + certificate_chunk_path(f, k) +
                     "); it is run again");
                done.erase(k);
            }
        if (!done.count(k)) todo.push_back(k);
    }
    for (const auto& f : files) remove_stale_temporaries(f);
    std::mutex mu;
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    auto save = [&] {
        if (o.checkpoint.empty()) return;
        nlohmann::json cp{{"max_vertices", o.max_n}, {"min_vertices", o.min_n}, {"chunks", o.chunks}, {"slack", o.slack},
                          {"max_splits", o.max_splits}, {"completed", nlohmann::json::array()}};
        if (o.buckets > 0) cp["buckets"] = o.buckets, cp["run_id"] = format_run_id(o.run_id);
        for (auto& [k, c] : done) cp["completed"].push_back(c);
        if (!assembled.empty()) cp["assembled"] = assembled;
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
                std::unique_ptr<CertificateStream> certs;
                if (!o.certificates.empty()) certs = std::make_unique<CertificateStream>(o.certificates, k, o.chunks, o.max_n, o.min_n, layout);
                Triangulation t;  // reused by every type of the chunk that prove_fast leaves
                ProveVerdict v;
                v.cycle.reserve(kGeneratorMaxN);
                // Each type is charged the time from the previous type's end
                // to its own (its generation included): one clock read per type.
                auto last = std::chrono::steady_clock::now();
                generate(g, [&](const GeneratedMap& m) {
                    if (!prove_fast(m, v)) {
                        m.to_triangulation(t);
                        v = prove_one(t);
                    }
                    Row& r = rows[m.n];
                    ++r.total;
                    if (v.prop1 == Prop1Status::no_path) ++r.no_path;
                    if (v.prop1 == Prop1Status::found_not_shrinking) ++r.not_shrinking;
                    if (certs) {
                        // Base types and exceptions are certified in the database.
                        const int kind = v.rule == Rule::leaf                                   ? CertificateStream::kLeaf
                                         : v.rule == Rule::prop1 || v.rule == Rule::shrinking ? CertificateStream::kSplit
                                                                                                : CertificateStream::kDatabase;
                        certs->record(m, kind, v.cycle);
                    }
                    switch (v.rule) {
                        case Rule::leaf: ++r.leaf; break;
                        case Rule::base: ++r.base; break;
                        case Rule::prop1: ++r.prop1; break;
                        case Rule::shrinking: ++r.shrinking; break;
                        case Rule::none: case Rule::fixpoint: throw std::logic_error("prove_one gave a rule of certify");
                        case Rule::exception:
                            ++r.exceptions;
                            exc.push_back(resolve(t, o.slack, o.max_splits));  // built: prove_fast decides no exception
                            break;
                    }
                    const auto now = std::chrono::steady_clock::now();
                    r.seconds += std::chrono::duration<double>(now - last).count();
                    last = now;
                });
                nlohmann::json c{{"chunk", k}, {"rows", nlohmann::json::array()}, {"exceptions", exc}};
                for (int n = o.min_n; n <= o.max_n; ++n) c["rows"].push_back(row_json(n, rows[n]));
                c["checksum"] = prove_chunk_checksum(c, o);
                if (certs) certs->commit();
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
    auto j = summarise(o, done);
    if (o.parts == 1) check_counts(j, "the run (with its checkpoint)");
    if (o.buckets > 0) j["buckets"] = o.buckets, j["run_id"] = format_run_id(o.run_id);
    if (!o.certificates.empty()) {
        long types = 0;
        for (auto& r : j["rows"]) types += r["total"].get<long>();
        // Written records: every type's, unless one bucket alone is kept (the verifier counts those).
        nlohmann::json c{{"path", o.certificates}, {"types", types}, {"buckets", o.buckets}, {"files", nlohmann::json::array()}};
        if (o.only_bucket < 0) c["records"] = types;
        if (o.buckets > 0) c["run_id"] = format_run_id(o.run_id);
        if (o.only_bucket >= 0) c["only_bucket"] = o.only_bucket;
        long bytes = 0;
        bool sized = !piped;
        if (!piped) {
            // File by file, each recorded in the checkpoint once assembled,
            // so that an interruption here costs at most one file's chunks.
            for (const auto& f : files) {
                if (assembled.count(f)) {  // chunks run again for another file wrote this one's too
                    for (int k : mine) std::filesystem::remove(certificate_chunk_path(f, k));
                    continue;
                }
                assemble_certificate_stream({f}, mine);
                assembled.insert(f);
                save();
            }
            for (const auto& f : files) {
                std::error_code ec;  // a FIFO or a device has no size: the report says so
                const bool regular = std::filesystem::is_regular_file(f);
                const auto size = regular ? std::filesystem::file_size(f, ec) : 0;
                sized = sized && regular && !ec;
                c["files"].push_back({{"path", f}, {"bytes", regular && !ec ? nlohmann::json(static_cast<long>(size)) : nlohmann::json()}});
                bytes += static_cast<long>(size);
            }
        }
        c["bytes"] = sized ? nlohmann::json(bytes) : nlohmann::json();
        if (sized) c["bytes_per_type"] = types ? static_cast<double>(bytes) / types : 0.0;
        j["certificates"] = c;
    }
    return j;
}

nlohmann::json merge_prove_reports(const std::vector<nlohmann::json>& parts) {
    if (parts.empty()) throw InputError("merging part reports: no part files");
    ProveOptions o;
    const auto& p0 = parts[0];
    for (const char* f : {"max_vertices", "min_vertices", "chunks", "slack", "max_splits"})
        if (!p0.is_object() || !p0.contains(f) || !p0[f].is_number_integer())
            throw InputError(std::string("merging part reports: part 1 is not a prove report of this hexnode: no integer \"") + f + "\"");
    o.max_n = p0["max_vertices"];
    o.min_n = p0["min_vertices"];
    o.chunks = p0["chunks"];
    o.slack = p0["slack"];
    o.max_splits = p0["max_splits"];
    if (o.max_n < 4 || o.max_n > 20 || o.min_n < 4 || o.min_n > o.max_n || o.chunks < 1 || o.chunks > 100000)
        throw InputError("merging part reports: part 1 has bounds out of range");
    o.buckets = p0.value("buckets", 0);
    const std::string run = p0.value("run_id", "");
    // One part that is the whole run (--part 1/1, as a one-part cluster run
    // writes it, without chunk_reports): merging it is the identity.
    if (parts.size() == 1 && p0.value("part", "") == "1/1" && !p0.contains("chunk_reports")) {
        if (!p0.contains("rows") || !p0["rows"].is_array()) throw InputError("merging part reports: part 1 has no rows");
        nlohmann::json j = p0;
        check_counts(j, "the merged parts");
        return j;
    }
    std::map<int, nlohmann::json> done;
    for (size_t i = 0; i < parts.size(); ++i) {
        const auto& p = parts[i];
        if (p.is_object() && (p.value("buckets", 0) != o.buckets || p.value("run_id", "") != run))
            throw InputError("merging part reports: part " + std::to_string(i + 1) + " is of run " + p.value("run_id", "(unbucketed)") +
                             " with " + std::to_string(p.value("buckets", 0)) + " buckets, part 1 of run " + (run.empty() ? "(unbucketed)" : run) +
                             " with " + std::to_string(o.buckets));
        if (!p.is_object() || p.value("max_vertices", -1) != o.max_n || p.value("min_vertices", -1) != o.min_n ||
            p.value("chunks", -1) != o.chunks || p.value("slack", -1) != o.slack || p.value("max_splits", -1) != o.max_splits)
            throw InputError("merging part reports: part " + std::to_string(i + 1) +
                             " has other parameters (N, M, chunks, slack or split budget) than part 1");
        if (!p.contains("chunk_reports") || !p["chunk_reports"].is_array())
            throw InputError("merging part reports: part " + std::to_string(i + 1) + " has no chunk_reports (write parts with --part)");
        for (auto& c : p["chunk_reports"]) {
            validate_chunk(c, o, "merging part reports: part " + std::to_string(i + 1));
            int k = c["chunk"];
            if (done.count(k)) throw InputError("merging part reports: chunk " + std::to_string(k) + " appears in more than one part");
            done[k] = c;
        }
    }
    for (int k = 0; k < o.chunks; ++k)
        if (!done.count(k)) throw InputError("merging part reports: chunk " + std::to_string(k) + " of " + std::to_string(o.chunks) + " is missing");
    o.parts = 1;
    auto j = summarise(o, done);
    check_counts(j, "the merged parts");
    // What the parts cost, where they say: CPU seconds summed, the largest peak.
    double cpu = 0;
    long peak = 0;
    bool costed = true;
    for (const auto& p : parts) {
        costed = costed && p.contains("cpu_seconds") && p["cpu_seconds"].is_number() && p.contains("peak_memory_bytes") && p["peak_memory_bytes"].is_number();
        if (costed) cpu += p["cpu_seconds"].get<double>(), peak = std::max(peak, p["peak_memory_bytes"].get<long>());
    }
    if (costed) j["cpu_seconds"] = cpu, j["peak_memory_bytes"] = peak;
    if (o.buckets > 0) j["buckets"] = o.buckets, j["run_id"] = run;
    return j;
}

void check_base_types(const std::string& db_path) {
    if (!database_exists(db_path))
        throw InputError("database " + db_path + " does not exist: the base types (all degrees <= 5) must be certified in it");
    CertificateDb db(db_path, DbAccess::read_only);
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
