// The theorem run's certificate stream: prove --certificates writes it,
// hexnode-verify --theorem accepts it whole and rejects every damage, gap,
// duplicate and forged record with a message naming it.
#include <catch2/catch.hpp>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <set>

#include "../verify/reference.h"
#include "../verify/sphere.h"
#include "canonical.h"
#include "generator.h"
#include "planar_code.h"

#include "certificate_db.h"
#include "certificate_stream.h"
#include "certification.h"
#include "error.h"
#include "fixtures.h"
#include "prover.h"
#include "triangulation.h"

using namespace hexnode;

namespace {

const std::string verifier = HEXNODE_VERIFY;

struct Dir {
    std::string path = fixtures::temp_dir();
    ~Dir() { std::filesystem::remove_all(path); }
};

/// A database certifying every type with n <= max_n.
std::string make_db(const std::string& dir, int max_n) {
    const std::string p = dir + "/db" + std::to_string(max_n) + ".sqlite";
    CertificateDb db(p, DbAccess::create);
    CertifyOptions o;
    o.max_n = max_n;
    certify_database(db, o, false, "test");
    return p;
}

nlohmann::json prove_with(const std::string& certs, int max_n, int part, int parts, const std::string& checkpoint = "") {
    ProveOptions o;
    o.max_n = max_n;
    o.chunks = 4;
    o.part = part;
    o.parts = parts;
    o.threads = 2;
    o.certificates = certs;
    o.checkpoint = checkpoint;
    return prove(o);
}

int verify_streams(const std::vector<std::string>& streams, const std::string& db, std::string& out) {
    std::string args;
    for (auto& s : streams) args += " --theorem '" + s + "'";
    return fixtures::run_verifier(verifier, args + " --db '" + db + "' 2>&1", out);
}

std::string read_all(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_all(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

/// The decompressed bytes of a stream (all its frames), and back as one frame.
std::string unzstd(const std::string& z) {
    std::string raw;
    ZSTD_DCtx* d = ZSTD_createDCtx();
    ZSTD_inBuffer in{z.data(), z.size(), 0};
    std::vector<char> buf(ZSTD_DStreamOutSize());
    while (in.pos < in.size) {
        ZSTD_outBuffer o{buf.data(), buf.size(), 0};
        REQUIRE(!ZSTD_isError(ZSTD_decompressStream(d, &o, &in)));
        raw.append(buf.data(), o.pos);
    }
    ZSTD_freeDCtx(d);
    return raw;
}
std::string zstd(const std::string& raw) {
    std::string z(ZSTD_compressBound(raw.size()), '\0');
    const size_t k = ZSTD_compress(z.data(), z.size(), raw.data(), raw.size(), 3);
    REQUIRE(!ZSTD_isError(k));
    z.resize(k);
    return z;
}

// n = 4..6: the tetrahedron (a base type), the bipyramid (a curve), the
// octahedron (regular) and (2,2,2) (a base type).
Triangulation tetrahedron() { return fixtures::from(fixtures::tetrahedron()); }
Triangulation bipyramid() { return fixtures::from(fixtures::bipyramid(3)); }
Triangulation octahedron() { return fixtures::from(fixtures::bipyramid(4)); }
Triangulation t222() { return fixtures::from(fixtures::insert_in_face(fixtures::bipyramid(3), 0)); }

/// The record's code (certificate_stream.h) of a breadth-first code (lists
/// of 1-based numbers, each ended by 0): what a prover labelling the map
/// by that code would write. Written here on its own, from the format's
/// description, not by the prover's function.
std::string record_of_code(int n, const std::vector<uint16_t>& code) {
    std::string b(1, static_cast<char>(n));
    int seen = 1;
    for (size_t i = 0, q = 0; i < code.size(); ++q, ++i) {
        if (q > 0) ++i;  // the entry of the vertex it was reached from
        for (; code[i] != 0; ++i) {
            const int w = code[i] - 1;
            b += static_cast<char>(w == seen ? 0 : seen - w);
            if (w == seen) ++seen;
        }
        b += static_cast<char>(255);
    }
    return b;
}

std::string canonical_record(const Triangulation& t, std::vector<uint8_t>* label = nullptr) {
    GeneratedMap m;
    m.assign(t);
    std::string b(record_code_size(t.n()), '\0');
    uint8_t l[kGeneratorMaxN];
    canonical_record_code(m, b.data(), l);
    if (label) label->assign(l, l + t.n());
    return b;
}

}  // namespace

TEST_CASE("certificate stream: prove writes it, the verifier accepts it (n <= 8, whole and in parts)", "[certificate_stream]") {
    Dir d;
    const std::string db = make_db(d.path, 8);
    auto j = prove_with(d.path + "/all.zst", 8, 0, 1);
    CHECK(j["certificates"]["records"] == 23);  // 1 + 1 + 2 + 5 + 14 (OEIS A000109, n = 4..8)
    CHECK(j["certificates"]["bytes"].get<long>() == static_cast<long>(std::filesystem::file_size(d.path + "/all.zst")));
    for (int k = 0; k < 4; ++k) CHECK_FALSE(std::filesystem::exists(certificate_chunk_path(d.path + "/all.zst", k)));
    std::string out;
    CHECK(verify_streams({d.path + "/all.zst"}, db, out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 8: 23 distinct types, each decomposable", 0) == 0);

    prove_with(d.path + "/p1.zst", 8, 0, 2);  // chunks 0 and 2
    prove_with(d.path + "/p2.zst", 8, 1, 2);  // chunks 1 and 3
    CHECK(verify_streams({d.path + "/p2.zst", d.path + "/p1.zst"}, db, out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 8: 23 distinct types", 0) == 0);

    CHECK(verify_streams({d.path + "/p1.zst"}, db, out) == 1);
    CHECK(out.find("chunk 1 of 4 is missing") != std::string::npos);
    CHECK(out.find("chunk 3 of 4 is missing") != std::string::npos);
    CHECK(out.find("(OEIS A000109)") != std::string::npos);

    CHECK(verify_streams({d.path + "/p1.zst", d.path + "/p2.zst", d.path + "/p1.zst"}, db, out) == 1);
    CHECK(out.find("chunk 0: occurs twice") != std::string::npos);
    CHECK(out.find("two records are the same type") != std::string::npos);

    // The database must verify too: a stream's base types point into it.
    const std::string small = make_db(d.path, 5);  // the tetrahedron and the bipyramid
    CHECK(verify_streams({d.path + "/all.zst"}, small, out) == 1);
    CHECK(out.find("(2,2,2) is not a leaf or certified type of the database") != std::string::npos);
}

TEST_CASE("certificate stream: damaged files are rejected", "[certificate_stream][errors]") {
    Dir d;
    const std::string db = make_db(d.path, 8);
    prove_with(d.path + "/all.zst", 8, 0, 1);
    const std::string good = read_all(d.path + "/all.zst");
    std::string out;
    std::string flipped = good;
    flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
    write_all(d.path + "/flipped.zst", flipped);
    CHECK(verify_streams({d.path + "/flipped.zst"}, db, out) == 1);
    CHECK(out.find("zstd: ") != std::string::npos);
    write_all(d.path + "/short.zst", good.substr(0, good.size() - 7));
    CHECK(verify_streams({d.path + "/short.zst"}, db, out) == 1);
    CHECK(out.find("NOT VERIFIED") == 0);
    write_all(d.path + "/empty.zst", "");
    CHECK(verify_streams({d.path + "/empty.zst"}, db, out) == 1);
    CHECK(out.find("the stream holds no chunk") != std::string::npos);
    CHECK(verify_streams({d.path + "/absent.zst"}, db, out) == 1);
    CHECK(out.find("absent.zst: cannot be opened") != std::string::npos);
    CHECK(fixtures::run(verifier + " --theorem '" + d.path + "/all.zst' 2>&1", out) == 2);  // no --db
    // Issue 40: a header claiming 2^31 - 1 chunks made one message per
    // missing chunk (bad_alloc, exit 134). The counts are bounded first, and
    // missing chunks are named up to 10, then counted.
    ProveOptions one;  // one chunk: its header's K is the stream's
    one.max_n = 8;
    one.chunks = 1;
    one.threads = 1;
    one.certificates = d.path + "/one.zst";
    prove(one);
    const std::string raw = unzstd(read_all(d.path + "/one.zst"));
    REQUIRE(raw.size() > 11);
    REQUIRE(raw[0] == 'H');
    auto with_chunks = [&](uint32_t k) {
        std::string r = raw;
        for (int i = 0; i < 4; ++i) r[5 + i] = static_cast<char>((k >> (8 * i)) & 0xff);
        return zstd(r);
    };
    write_all(d.path + "/huge.zst", with_chunks(0x7fffffffu));
    CHECK(verify_streams({d.path + "/huge.zst"}, db, out) == 1);
    CHECK(out.find("K = 2147483647 (the theorem needs M = 4, 4 <= N <= 20, 1 <= K <= 100000)") != std::string::npos);
    write_all(d.path + "/many.zst", with_chunks(100000));
    CHECK(verify_streams({d.path + "/many.zst"}, db, out) == 1);
    CHECK(out.find("chunk 10 of 100000 is missing") != std::string::npos);
    CHECK(out.find("chunk 11 of 100000 is missing") == std::string::npos);
    CHECK(out.find("99989 more of the 100000 chunks are missing") != std::string::npos);
}

TEST_CASE("certificate stream: forged records are rejected, each by its own check", "[certificate_stream][errors]") {
    Dir d;
    const std::string db = make_db(d.path, 6);
    struct Rec {
        Triangulation t;
        int kind;
        std::vector<int> cycle;
    };
    auto write = [&](const std::string& name, const std::vector<Rec>& recs) {
        const std::string p = d.path + "/" + name + ".zst";
        {
            CertificateStream s(p, 0, 1, 6, 4);
            for (auto& r : recs) {
                if (r.kind == 0) s.leaf(r.t);
                else if (r.kind == 1) s.split(r.t, r.cycle);
                else s.database(r.t);
            }
            s.commit();
        }
        assemble_certificate_stream({p}, {0});
        return p;
    };
    // The degree-3 vertex of (2,2,2) and its link: cutting it off leaves a
    // child with all 6 vertices, not fewer.
    const Triangulation t = t222();
    int v3 = -1;
    for (int v = 0; v < t.n(); ++v)
        if (t.degree(v) == 3) v3 = v;
    REQUIRE(v3 >= 0);
    const std::vector<int> link(t.neighbours(v3).begin(), t.neighbours(v3).end());
    std::string out;
    CHECK(verify_streams({write("good", {{tetrahedron(), 2, {}}, {bipyramid(), 0, {}}, {octahedron(), 0, {}}, {t, 2, {}}})}, db, out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 6: 4 distinct types", 0) == 0);

    CHECK(verify_streams({write("leaf", {{tetrahedron(), 0, {}}, {bipyramid(), 0, {}}, {octahedron(), 0, {}}, {t, 2, {}}})}, db, out) == 1);
    CHECK(out.find("record 1: a leaf record of class node (4,0,0)") != std::string::npos);

    CHECK(verify_streams({write("grow", {{tetrahedron(), 2, {}}, {bipyramid(), 0, {}}, {octahedron(), 0, {}}, {t, 1, link}})}, db, out) == 1);
    CHECK(out.find("record 4: the split's children have") != std::string::npos);
    CHECK(out.find("not both fewer than 6") != std::string::npos);

    CHECK(verify_streams({write("twice", {{tetrahedron(), 2, {}}, {bipyramid(), 0, {}}, {octahedron(), 0, {}}, {octahedron(), 0, {}}})}, db, out) == 1);
    CHECK(out.find("n = 6: two records are the same type") != std::string::npos);

    CHECK(verify_streams({write("lost", {{tetrahedron(), 2, {}}, {bipyramid(), 0, {}}, {t, 2, {}}})}, db, out) == 1);
    CHECK(out.find("n = 6: 1 types, but there are 2 (OEIS A000109)") != std::string::npos);

    const std::string tiny = make_db(d.path, 5);
    CHECK(verify_streams({write("nodb", {{tetrahedron(), 2, {}}, {bipyramid(), 0, {}}, {octahedron(), 0, {}}, {t, 2, {}}})}, tiny, out) == 1);
    CHECK(out.find("record 4: (2,2,2) is not a leaf or certified type of the database") != std::string::npos);
}

TEST_CASE("certificate stream: a resumed run rewrites chunks whose frames are gone", "[certificate_stream]") {
    Dir d;
    const std::string db = make_db(d.path, 8), cp = d.path + "/cp.json", certs = d.path + "/c.zst";
    prove_with(certs, 8, 0, 1, cp);
    std::vector<std::string> warnings;
    set_warning_handler([&](const std::string& w) { warnings.push_back(w); });
    prove_with(certs, 8, 0, 1, cp);  // the checkpoint knows the stream is assembled: nothing runs again
    CHECK(warnings.empty());
    std::filesystem::remove(certs);  // the stream gone, no frame left: every chunk runs again
    prove_with(certs, 8, 0, 1, cp);
    set_warning_handler({});
    CHECK(warnings.size() == 4);
    std::string out;
    CHECK(verify_streams({certs}, db, out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 8: 23 distinct types", 0) == 0);
}

TEST_CASE("certificate stream: a record cut short or mislabelled is rejected, naming it", "[certificate_stream][errors]") {
    // The stream's bytes, decompressed: a chunk header ('H', chunk, chunks,
    // N, M: 11 bytes), records ('T', code length, code, kind[, cycle
    // length, cycle]) and the end record ('E', the count: 9 bytes).
    Dir d;
    const std::string db = make_db(d.path, 6);
    const std::string good = d.path + "/good.zst";
    {
        CertificateStream s(good, 0, 1, 6, 4);
        s.database(tetrahedron()), s.leaf(bipyramid()), s.leaf(octahedron()), s.database(t222());
        s.commit();
    }
    assemble_certificate_stream({good}, {0});
    const std::string raw = unzstd(read_all(good));
    REQUIRE(raw[0] == 'H');
    REQUIRE(raw[11] == 'T');
    const size_t second = 11 + 3 + static_cast<unsigned char>(raw[12]);  // the second record's tag
    REQUIRE(raw[second] == 'T');
    const size_t end = raw.size() - 9, last_kind = end - 1;
    REQUIRE(raw[end] == 'E');
    auto check = [&](const std::string& name, const std::string& bytes, const std::string& message) {
        write_all(d.path + "/" + name + ".zst", zstd(bytes));
        std::string out;
        CHECK(verify_streams({d.path + "/" + name + ".zst"}, db, out) == 1);
        CHECK(out.rfind("NOT VERIFIED", 0) == 0);
        INFO(out);
        CHECK(out.find(message) != std::string::npos);
    };
    {
        std::string out;
        write_all(d.path + "/again.zst", zstd(raw));
        CHECK(verify_streams({d.path + "/again.zst"}, db, out) == 0);  // recompressed as one frame, still the same stream
    }
    std::string tag = raw;
    tag[second] = 'X';
    check("tag", tag, "chunk 0: record 2 has tag 88 (expected 'T' or 'E')");
    std::string count = raw;
    count[end + 1] = 5;
    check("count", count, "chunk 0: the end record counts 5 records, the chunk has 4");
    check("cut", raw.substr(0, second + 5), "chunk 0, record 2: truncated");
    std::string split = raw.substr(0, end);
    split[last_kind] = 1;  // a split record whose cycle is missing
    check("cycle", split, "chunk 0, record 4: truncated cycle");
    check("open", raw.substr(0, end), "chunk 0: the chunk ends without its end record");
    check("header", raw.substr(0, 7), "expected a chunk header");
    std::string old_format = raw;
    old_format[0] = 'C';
    check("format1", old_format, "a chunk header of the first stream format ('C'), whose records are not in canonical labelling");
    // Record 4, (2,2,2), relabelled breadth-first from a degree-4 root: a
    // valid record of the same type, but not its canonical labelling.
    const size_t fourth = last_kind - record_code_size(6) - 2;  // its 'T', L, the code, then its kind
    REQUIRE(raw[fourth] == 'T');
    REQUIRE(static_cast<unsigned char>(raw[fourth + 1]) == record_code_size(6));
    const Triangulation t = t222();
    int root = -1;
    for (int dart = 0; dart < t.num_darts() && root < 0; ++dart)
        if (t.degree(t.tail(dart)) == 4) root = dart;
    const std::string code = record_of_code(6, map_code(t, root, false));
    REQUIRE(code.size() == record_code_size(6));
    std::string relabelled = raw;
    relabelled.replace(fourth + 2, code.size(), code);
    check("noncanonical", relabelled, "chunk 0, record 4: vertex ");
    check("noncanonical2", relabelled, "has a smaller degree than the root, vertex 0");
}


TEST_CASE("certificate stream: a record is its type's canonical labelling, whatever the labelling given, and the verifier accepts only that", "[certificate_stream][property]") {
    // The tetrahedron by hand (certificate_stream.h): root 1 -> 2, lists
    // from the dart each vertex was reached by, counter-clockwise: 2 3 4 |
    // 1 4 3 | 1 2 4 | 1 3 2, written 0 0 0 | 1 2 | 3 1 | 2 3.
    CHECK(canonical_record(tetrahedron()) == std::string("\x04\x00\x00\x00\xff\x01\x02\xff\x03\x01\xff\x02\x03\xff", 14));
    std::mt19937 rng(5);
    std::vector<Triangulation> types;
    GeneratorOptions g;
    g.min_n = 4, g.max_n = 9;
    generate(g, [&](const GeneratedMap& m) { types.push_back(m.to_triangulation()); });
    REQUIRE(types.size() == 73);  // 1 + 1 + 2 + 5 + 14 + 50 (OEIS A000109)
    for (int n : {20, 40, 64}) types.push_back(fixtures::random_triangulation(n, 3 * n, rng));
    std::set<std::string> distinct;
    long accepted = 0, automorphisms = 0, roots = 0;
    long refused = 0;
    for (const Triangulation& t : types) {
        const int n = t.n();
        INFO("n = " << n);
        std::vector<uint8_t> label;
        const std::string b = canonical_record(t, &label);
        distinct.insert(b);
        verify::Rotation r, given, relabelled;
        std::string code;
        append_planar_code(t, code);
        REQUIRE(verify::decode_planar_code(code, given) == "");
        std::vector<uint8_t> canon;
        verify::canonical_code(given, canon);  // the verifier's own canonical code of t
        CHECK(b == record_of_code(n, std::vector<uint16_t>(canon.begin(), canon.end())));
        REQUIRE(verify::decode_breadth_first(b, r) == "");
        REQUIRE(verify::check_sphere(r) == "");
        CHECK(verify::check_canonical_labelling(r) == "");
        CHECK(verify::check_least_root(r) == "");
        // Its canonical code is its own lists (1-based, 0-ended).
        std::vector<uint8_t> own, own_canon;
        for (size_t v = 0; v < r.size(); ++v) {
            for (int w : r[v]) own.push_back(static_cast<uint8_t>(w + 1));
            own.push_back(0);
        }
        verify::canonical_code(r, own_canon);
        CHECK(own_canon == own);
        CHECK(own == canon);
        // The labels map t onto the record (or onto its mirror image).
        REQUIRE(verify::relabel(given, std::vector<int>(label.begin(), label.end()), relabelled) == "");
        CHECK(verify::same_map_up_to_reversal(relabelled, r));
        // Any labelling of t, and its mirror image, give the same record.
        std::vector<int> perm(n);
        std::iota(perm.begin(), perm.end(), 0);
        std::shuffle(perm.begin(), perm.end(), rng);
        verify::Rotation shuffled, mirror;
        REQUIRE(verify::relabel(given, perm, shuffled) == "");
        for (size_t v = 0; v < given.size(); ++v) {
            mirror.add_vertex();
            for (size_t i = given[v].size(); i-- > 0;) mirror.push_back(given[v][i]);
        }
        for (const verify::Rotation* x : {&shuffled, &mirror}) {
            std::vector<std::vector<int>> ccw(n);
            for (int v = 0; v < n; ++v) ccw[v].assign((*x)[v].begin(), (*x)[v].end());
            CHECK(canonical_record(Triangulation::from_rotation(ccw)) == b);
        }
        if (n > 9) continue;
        // Every root's breadth-first labelling of t is a valid record of
        // t; the verifier takes exactly those that are its bytes: as many
        // as t has automorphisms (reflections included).
        long aut = 0;
        bool chiral = false;
        verify::symmetry(r, aut, chiral);
        automorphisms += aut;
        for (int root = 0; root < t.num_darts(); ++root)
            for (bool m : {false, true}) {
                ++roots;
                const std::string rb = record_of_code(n, map_code(t, root, m));
                verify::Rotation x;
                REQUIRE(verify::decode_breadth_first(rb, x) == "");
                REQUIRE(verify::check_sphere(x, true) == "");
                const std::string e = verify::check_least_root(x);
                CHECK(verify::check_canonical_labelling(x) == e);
                CHECK(e.empty() == (rb == b));
                if (e.empty()) ++accepted;
                else {
                    ++refused;
                    CHECK((e.find("(not the canonical labelling)") != std::string::npos || e.find("has a smaller degree than the root") != std::string::npos));
                }
            }
    }
    CHECK(distinct.size() == types.size());
    CHECK(accepted == automorphisms);
    CHECK(roots == 2 * 6 * (1 * 4 + 1 * 5 + 2 * 6 + 5 * 7 + 14 * 8 + 50 * 9 - 2 * 73));  // 2 x darts (6n - 12) per type
    CHECK(accepted + refused == roots);
    // A labelling that is not breadth-first: labels 1 and 2 swapped.
    verify::Rotation r, swapped;
    REQUIRE(verify::decode_breadth_first(canonical_record(t222()), r) == "");
    std::vector<int> swap(r.size());
    std::iota(swap.begin(), swap.end(), 0);
    std::swap(swap[1], swap[2]);
    REQUIRE(verify::relabel(r, swap, swapped) == "");
    CHECK(verify::check_canonical_labelling(swapped).find("(not labelled breadth-first)") != std::string::npos);
}

TEST_CASE("certificate stream: a mutated record's code is refused with a message, or is the canonical code of a sphere", "[certificate_stream][property]") {
    // Every record of n <= 9, each mutated many times (a byte changed, a
    // small entry or a list end put in, bytes cut or inserted): the
    // verifier's decoder and checks either name a problem, or the record is
    // a sphere triangulation (connectivity looked for again) labelled by its
    // canonical code; and a split along any vertex sequence is answered.
    std::vector<std::string> records;
    GeneratorOptions g;
    g.min_n = 4, g.max_n = 9;
    generate(g, [&](const GeneratedMap& m) { records.push_back(canonical_record(m.to_triangulation())); });
    std::mt19937 rng(29);
    long accepted = 0, refused = 0, wrong = 0, disagree = 0;
    verify::Rotation r, pr, scratch;
    std::vector<uint8_t> canon, own;
    for (int it = 0; it < 40000; ++it) {
        std::string m = records[rng() % records.size()];
        switch (rng() % 4) {
            case 0: m[rng() % m.size()] = static_cast<char>(rng() % 256); break;
            case 1: m[rng() % m.size()] = static_cast<char>(rng() % 12); break;
            case 2: m.erase(rng() % m.size(), 1 + rng() % 3); break;
            default: m.insert(rng() % (m.size() + 1), 1, static_cast<char>(rng() % 12)); break;
        }
        if (rng() % 2 && !m.empty()) m[rng() % m.size()] = static_cast<char>(255);
        std::string e = verify::decode_breadth_first(m, r);
        if (e.empty()) e = verify::check_sphere(r, true);
        if (e.empty()) e = verify::check_least_root(r);
        // The plain checks (hexnode-verify --reference) give the same verdict,
        // the decoders the same message.
        std::string pe = verify::plain::decode_breadth_first(m, pr);
        disagree += pe != verify::decode_breadth_first(m, scratch);
        if (pe.empty()) pe = verify::plain::check_sphere(pr);
        if (pe.empty()) pe = verify::plain::check_least_root(pr);
        disagree += pe.empty() != e.empty();
        if (!e.empty()) {
            ++refused;
            continue;
        }
        ++accepted;
        wrong += !verify::check_sphere(r, false).empty();
        verify::canonical_code(r, canon);
        own.clear();
        for (size_t v = 0; v < r.size(); ++v) {
            for (int w : r[v]) own.push_back(static_cast<uint8_t>(w + 1));
            own.push_back(0);
        }
        wrong += canon != own;
        std::vector<int> cycle;
        for (int i = 0, k = 3 + static_cast<int>(rng() % 4); i < k; ++i) cycle.push_back(static_cast<int>(rng() % (r.size() + 2)) - 1);
        int left = 0, right = 0;
        const std::string s = verify::split_sides(r, cycle, left, right);
        if (s.empty()) wrong += left + right + static_cast<int>(cycle.size()) != static_cast<int>(r.size());
        int pl = 0, prt = 0;
        disagree += verify::plain::split_sides(r, cycle, pl, prt) != s || (s.empty() && (pl != left || prt != right));
        std::vector<uint8_t> plain_canon;
        verify::plain::canonical_code(r, plain_canon);
        disagree += plain_canon != canon;
    }
    CHECK(wrong == 0);
    CHECK(disagree == 0);
    CHECK(accepted > 0);
    CHECK(refused > 30000);
    CHECK(accepted + refused == 40000);
}

TEST_CASE("certificate stream: the verifier built with the sanitizers checks the committed n <= 12 database and an n <= 12 stream",
          "[certificate_stream][verify]") {
    // Issue 40: under AddressSanitizer the verifier could check no stream at
    // all (memmove from an empty buffer's null pointer). The trusted base is
    // run here under ASan and UBSan (build/hexnode-verify-sanitized, every
    // build type) on real inputs; any report makes it exit non-zero.
    Dir d;
    const std::string sanitized = HEXNODE_VERIFY_SANITIZED, n12 = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
    const std::string env = "UBSAN_OPTIONS=print_stacktrace=1 ";
    std::string out;
    CHECK(fixtures::run(env + sanitized + " " + n12 + " 2>&1", out) == 0);
    CHECK(out ==
          "VERIFIED: 9150 types, 9142 splits, n <= 12 complete; 9150 annotations: quality bounds checked, optimality claims "
          "not checked; 9134 Proposition 1 outcomes of types split otherwise not checked\n");
    prove_with(d.path + "/n12.zst", 12, 0, 1);
    CHECK(fixtures::run(env + sanitized + " --theorem " + d.path + "/n12.zst --db " + n12 + " 2>&1", out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 12: 9150 distinct types, each decomposable", 0) == 0);
    // The plain checks too (--reference), on both.
    CHECK(fixtures::run(env + sanitized + " --reference " + n12 + " 2>&1", out) == 0);
    CHECK(out.rfind("VERIFIED: 9150 types, 9142 splits, n <= 12 complete", 0) == 0);
    CHECK(fixtures::run(env + sanitized + " --reference --theorem " + d.path + "/n12.zst --db " + n12 + " 2>&1", out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 12: 9150 distinct types, each decomposable", 0) == 0);
    // Buckets, their collision pass and the join, under the sanitizers too.
    ProveOptions b;
    b.max_n = 12, b.threads = 2, b.buckets = 2, b.run_id = 0x77, b.certificates = d.path + "/b.zst";
    prove(b);
    std::string reports;
    for (int k = 0; k < 2; ++k) {
        const std::string r = d.path + "/r" + std::to_string(k) + ".json";
        CHECK(fixtures::run(env + sanitized + " --theorem " + certificate_bucket_path(b.certificates, k) + " --bucket " + std::to_string(k) +
                                "/2 --hash-bits 12 --json --db " + n12 + " > " + r + " 2>&1",
                            out) == 0);
        CHECK(nlohmann::json::parse(read_all(r))["collisions_resolved"].get<long>() > 0);
        reports += " " + r;
    }
    CHECK(fixtures::run(env + sanitized + " --join" + reports + " 2>&1", out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 12: 9150 distinct types, each decomposable (2 buckets of run 0000000000000077", 0) == 0);
    // And a damaged one is refused by name, not by a sanitizer.
    std::string z = read_all(d.path + "/n12.zst");
    z[z.size() / 2] = static_cast<char>(z[z.size() / 2] ^ 0x10);
    write_all(d.path + "/bad.zst", z);
    CHECK(fixtures::run(env + sanitized + " --theorem " + d.path + "/bad.zst --db " + n12 + " 2>&1", out) == 1);
    CHECK(out.rfind("NOT VERIFIED", 0) == 0);
    CHECK(out.find("Sanitizer") == std::string::npos);
}

// ---------------------------------------------------------------------------
// Bucketed streams (issue 43): each bucket verified alone, the reports joined.

namespace {

/// A bucketed run of n <= max_n in K = 4 chunks, `parts` parts, m buckets,
/// run id `run`; returns the stream's path (its buckets: path.bucket-<b>).
std::string prove_buckets(const std::string& dir, const std::string& name, int max_n, int parts, int m, uint64_t run) {
    const std::string p = dir + "/" + name;
    for (int part = 0; part < parts; ++part) {
        ProveOptions o;
        o.max_n = max_n, o.chunks = 4, o.part = part, o.parts = parts, o.threads = 2, o.buckets = m, o.run_id = run;
        o.certificates = parts == 1 ? p : p + "-" + std::to_string(part);
        prove(o);
    }
    return p;
}

/// The --theorem arguments of bucket b of a run written by prove_buckets.
std::string bucket_args(const std::string& p, int parts, int b) {
    std::string a;
    for (int part = 0; part < parts; ++part)
        a += " --theorem '" + certificate_bucket_path(parts == 1 ? p : p + "-" + std::to_string(part), b) + "'";
    return a;
}

/// One decompressed chunk of the third format: its 27-byte header and its
/// records, each whole ('T' to its last cycle byte).
struct RawChunk {
    std::string header;
    std::vector<std::string> records;
    std::string bytes() const {
        std::string s = header;
        for (auto& r : records) s += r;
        s += 'E';
        for (int i = 0; i < 8; ++i) s += static_cast<char>((records.size() >> (8 * i)) & 0xff);
        return s;
    }
};
std::vector<RawChunk> parse_bucketed(const std::string& raw) {
    std::vector<RawChunk> chunks;
    size_t at = 0;
    while (at < raw.size()) {
        REQUIRE(raw[at] == 'B');
        RawChunk c;
        c.header = raw.substr(at, 27);
        at += 27;
        while (raw[at] == 'T') {
            const size_t start = at, len = static_cast<unsigned char>(raw[at + 1]);
            at += 2 + len;
            const int kind = raw[at++];
            if (kind == 1) at += 1 + static_cast<unsigned char>(raw[at]);
            c.records.push_back(raw.substr(start, at - start));
        }
        REQUIRE(raw[at] == 'E');
        at += 9;
        chunks.push_back(c);
    }
    return chunks;
}
std::string join_all(const std::vector<RawChunk>& chunks) {
    std::string s;
    for (auto& c : chunks) s += c.bytes();
    return s;
}

/// The committed database of every type with n <= 10 (the base types of an
/// n <= 10 stream reach n = 10).
std::string n10_db() { return std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n10.sqlite"; }

/// A one-line JSON report.
nlohmann::json parse_report(const std::string& out) { return nlohmann::json::parse(out); }

}  // namespace

TEST_CASE("bucketed stream: the library's bucket of a record is the verifier's code_hash modulo m", "[certificate_stream]") {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 2000; ++trial) {
        std::string code(static_cast<size_t>(rng() % 120), '\0');
        for (auto& c : code) c = static_cast<char>(rng());
        const uint64_t h = verify::code_hash(reinterpret_cast<const uint8_t*>(code.data()), code.size());
        for (int m : {1, 2, 7, 16, 4096}) REQUIRE(record_bucket(code.data(), code.size(), m) == static_cast<int>(h % static_cast<uint64_t>(m)));
    }
}

TEST_CASE("bucketed stream: 2 parts in 4 buckets, each bucket verified alone, joined into the theorem for n <= 10", "[certificate_stream]") {
    Dir d;
    const std::string db = n10_db();
    const std::string p = prove_buckets(d.path, "run", 10, 2, 4, 0x1234);
    std::vector<std::string> reports;
    long types = 0;
    for (int b = 0; b < 4; ++b) {
        std::string out;
        REQUIRE(fixtures::run_verifier(verifier, bucket_args(p, 2, b) + " --bucket " + std::to_string(b) + "/4 --db '" + db + "' --json", out) == 0);
        const auto j = parse_report(out);
        CHECK(j["verified"] == true);
        CHECK(j["theorem_up_to"] == 0);  // a bucket alone proves nothing
        CHECK(j["bucket"] == b);
        CHECK(j["run_id"] == "0000000000001234");
        CHECK(j["files"].size() == 2);
        CHECK(j["files"][0]["sha256"].get<std::string>().size() == 64);
        CHECK(j["peak_memory_bytes"].get<long>() > 0);
        types += j["types"].get<long>();
        reports.push_back(d.path + "/r" + std::to_string(b) + ".json");
        write_all(reports.back(), out);
    }
    CHECK(types == 306);  // A000109, n = 4..10
    std::string all, out;
    for (auto& r : reports) all += " '" + r + "'";
    CHECK(fixtures::run_verifier(verifier, " --join" + all, out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 10: 306 distinct types, each decomposable (4 buckets of run 0000000000001234", 0) == 0);
    // The file's digest is that of sha256sum.
    const auto j0 = parse_report(read_all(reports[0]));
    std::string sum;
    REQUIRE(fixtures::run("sha256sum '" + j0["files"][0]["path"].get<std::string>() + "'", sum) == 0);
    CHECK(sum.substr(0, 64) == j0["files"][0]["sha256"].get<std::string>());
    // All buckets at once, without --bucket: the whole theorem.
    std::string every;
    for (int b = 0; b < 4; ++b) every += bucket_args(p, 2, b);
    CHECK(fixtures::run_verifier(verifier, every + " --db '" + db + "'", out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 10: 306 distinct types", 0) == 0);

    SECTION("the join refuses a missing bucket, a bucket of another run, a count that does not add up, an unverified bucket") {
        CHECK(fixtures::run_verifier(verifier, " --join '" + reports[0] + "' '" + reports[1] + "' '" + reports[3] + "'", out) == 1);
        CHECK(out.find("bucket 2 of 4 is missing") != std::string::npos);
        CHECK(out.find("(OEIS A000109)") != std::string::npos);
        CHECK(fixtures::run_verifier(verifier, " --join '" + reports[0] + "' '" + reports[1] + "' '" + reports[1] + "' '" + reports[3] + "'", out) == 1);
        CHECK(out.find("bucket 1 occurs twice") != std::string::npos);

        const std::string other = prove_buckets(d.path, "other", 10, 1, 4, 0x9999);
        REQUIRE(fixtures::run_verifier(verifier, bucket_args(other, 1, 2) + " --bucket 2/4 --db '" + db + "' --json", out) == 0);
        write_all(d.path + "/other2.json", out);
        CHECK(fixtures::run_verifier(verifier, " --join '" + reports[0] + "' '" + reports[1] + "' '" + d.path + "/other2.json' '" + reports[3] + "'", out) == 1);
        CHECK(out.find("other2.json: bucket 2 was verified against prove run 0000000000009999, the first report's is run 0000000000001234") !=
              std::string::npos);

        auto forged = parse_report(read_all(reports[2]));
        forged["per_n"][6]["types"] = forged["per_n"][6]["types"].get<long>() + 1;  // n = 10
        write_all(d.path + "/forged.json", forged.dump());
        CHECK(fixtures::run_verifier(verifier, " --join '" + reports[0] + "' '" + reports[1] + "' '" + d.path + "/forged.json' '" + reports[3] + "'", out) == 1);
        CHECK(out.find("n = 10: the buckets hold 234 types, but there are 233 (OEIS A000109)") != std::string::npos);

        auto failed = parse_report(read_all(reports[2]));
        failed["verified"] = false, failed["failure_count"] = 1;
        write_all(d.path + "/failed.json", failed.dump());
        CHECK(fixtures::run_verifier(verifier, " --join" + all + " '" + d.path + "/failed.json'", out) == 1);
        CHECK(out.find("failed.json: bucket 2 was not verified (1 failures)") != std::string::npos);

        write_all(d.path + "/junk.json", "{\"verified\": true}");
        CHECK(fixtures::run_verifier(verifier, " --join '" + d.path + "/junk.json' 2>&1", out) == 2);
        CHECK(out.find("junk.json: not the report of one bucket") != std::string::npos);
    }
    SECTION("a bucket check refuses records in the wrong bucket, duplicates, another bucket's file and another run's") {
        // Part 1 (chunks 0 and 2) of buckets 0 and 1, decompressed.
        auto b0 = parse_bucketed(unzstd(read_all(certificate_bucket_path(p + "-0", 0))));
        auto b1 = parse_bucketed(unzstd(read_all(certificate_bucket_path(p + "-0", 1))));
        REQUIRE(!b0[0].records.empty());
        const std::string part2 = " --theorem '" + certificate_bucket_path(p + "-1", 1) + "'";
        auto check_bucket1 = [&](const std::vector<RawChunk>& chunks, std::string& o) {
            write_all(d.path + "/tampered", zstd(join_all(chunks)));
            return fixtures::run_verifier(verifier, " --theorem '" + d.path + "/tampered'" + part2 + " --bucket 1/4 --db '" + db + "'", o);
        };
        REQUIRE(check_bucket1(b1, out) == 0);  // rewritten untouched: still verified
        auto moved = b1;
        moved[0].records.push_back(b0[0].records[0]);
        CHECK(check_bucket1(moved, out) == 1);
        CHECK(out.find("tampered, chunk 0, record " + std::to_string(moved[0].records.size()) + ": belongs in bucket 0 of 4 (its code's hash), not in bucket 1") !=
              std::string::npos);
        auto doubled = b1;
        doubled[1].records.push_back(b1[0].records[0]);
        CHECK(check_bucket1(doubled, out) == 1);
        CHECK(out.find("two records are the same type (" + d.path + "/tampered, chunk 0, record 1 and " + d.path + "/tampered, chunk 2, record " +
                       std::to_string(doubled[1].records.size()) + ")") != std::string::npos);
        CHECK(fixtures::run_verifier(verifier, bucket_args(p, 2, 0) + " --bucket 1/4 --db '" + db + "'", out) == 1);
        CHECK(out.find("bucket 0 of 4, not the bucket checked (--bucket 1/4)") != std::string::npos);
        const std::string other = prove_buckets(d.path, "other", 10, 1, 4, 0x9999);
        CHECK(fixtures::run_verifier(verifier, " --theorem '" + certificate_bucket_path(p + "-0", 1) + "' --theorem '" +
                                                   certificate_bucket_path(other, 1) + "' --bucket 1/4 --db '" + db + "'", out) == 1);
        CHECK(out.find("of prove run 0000000000009999 in 4 buckets, but the first chunk is of run 0000000000001234 in 4: buckets of different runs") !=
              std::string::npos);
        CHECK(fixtures::run_verifier(verifier, " --theorem '" + certificate_bucket_path(p + "-0", 1) + "' --bucket 1/4 --db '" + db + "'", out) == 1);
        CHECK(out.find("bucket 1, chunk 1 of 4 is missing") != std::string::npos);
        CHECK(out.find("bucket 1, chunk 3 of 4 is missing") != std::string::npos);
        prove_with(d.path + "/plain.zst", 8, 0, 1);
        CHECK(fixtures::run_verifier(verifier, " --theorem '" + d.path + "/plain.zst' --bucket 0/4 --db '" + db + "'", out) == 1);
        CHECK(out.find("a stream without buckets (its headers are 'H')") != std::string::npos);
    }
    SECTION("equal hashes of distinct records are resolved by comparing the records; equal records are a duplicate") {
        // --hash-bits 4 keeps 4 bits of each hash: a bucket of ~80 records
        // then has many equal hashes, all of distinct types. Expected: the
        // records less the distinct 4-bit hashes among them (per n).
        std::set<std::pair<int, uint64_t>> keys;
        long records = 0;
        for (int part = 0; part < 2; ++part)
            for (const auto& c : parse_bucketed(unzstd(read_all(certificate_bucket_path(p + "-" + std::to_string(part), 3)))))
                for (const auto& r : c.records) {
                    const size_t len = static_cast<unsigned char>(r[1]);
                    keys.insert({r[2], verify::code_hash(reinterpret_cast<const uint8_t*>(r.data() + 2), len) >> 60});
                    ++records;
                }
        const long expected = records - static_cast<long>(keys.size());
        REQUIRE(expected > 10);
        CHECK(fixtures::run_verifier(verifier, bucket_args(p, 2, 3) + " --bucket 3/4 --hash-bits 4 --db '" + db + "' --json", out) == 0);
        CHECK(parse_report(out)["collisions_resolved"] == expected);
        CHECK(parse_report(out)["types"] == records);
        // A record twice: the same hash, the same code.
        auto b3 = parse_bucketed(unzstd(read_all(certificate_bucket_path(p + "-0", 3))));
        b3[0].records.push_back(b3[0].records[0]);
        write_all(d.path + "/twice", zstd(join_all(b3)));
        CHECK(fixtures::run_verifier(verifier, " --theorem '" + d.path + "/twice' --theorem '" + certificate_bucket_path(p + "-1", 3) +
                                                   "' --bucket 3/4 --hash-bits 4 --db '" + db + "' --json", out) == 1);
        CHECK(parse_report(out)["collisions_resolved"] == expected);
        CHECK(out.find("two records are the same type (" + d.path + "/twice, chunk 0, record 1 and " + d.path + "/twice, chunk 0, record " +
                       std::to_string(b3[0].records.size()) + ")") != std::string::npos);
        // From a pipe the records cannot be read again: equal hashes fail, saying so.
        CHECK(fixtures::run("cat '" + certificate_bucket_path(p + "-0", 3) + "' '" + certificate_bucket_path(p + "-1", 3) + "' | " + verifier +
                                " --theorem - --bucket 3/4 --hash-bits 4 --db '" + db + "'", out) == 1);
        CHECK(out.find("hashes occur more than once; the stream read from standard input cannot be read again") != std::string::npos);
    }
    SECTION("--memory: refused before reading when the bucket needs more, else the peak stays below it") {
        // (Not run_verifier: --reference takes one thread, so 4 MB less.)
        CHECK(fixtures::run(verifier + bucket_args(p, 2, 0) + " --bucket 0/4 --memory 40 --threads 2 --db '" + db + "'", out) == 1);
        CHECK(out.find("bucket 0 of 4 (n <= 10) needs about 57 MB (1 MB of hashes)") != std::string::npos);
        CHECK(out.find("more than --memory 40 MB allows: take more buckets") != std::string::npos);
        REQUIRE(fixtures::run_verifier(verifier, bucket_args(p, 2, 0) + " --bucket 0/4 --memory 64 --threads 2 --db '" + db + "' --json", out) == 0);
        const auto j = parse_report(out);
        CHECK(j["memory_bound_bytes"] == 64L << 20);
        CHECK(j["peak_memory_bytes"].get<long>() <= 64L << 20);
    }
}

TEST_CASE("bucketed stream: prove --certificates - piped into hexnode-verify --theorem -, whole and bucket by bucket", "[certificate_stream]") {
    Dir d;
    // The command line wants all 11 base types (the icosahedron has n = 12).
    const std::string db = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite", bin = HEXNODE_BINARY;
    std::string out;
    REQUIRE(fixtures::run(bin + " prove -N 10 --chunks 4 --threads 2 --quiet --db '" + db + "' --certificates - 2>/dev/null | " + verifier +
                              " --theorem - --db '" + db + "'", out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 10: 306 distinct types", 0) == 0);
    std::string all;
    for (int b = 0; b < 3; ++b) {
        const std::string r = d.path + "/r" + std::to_string(b) + ".json";
        REQUIRE(fixtures::run(bin + " prove -N 10 --chunks 4 --threads 2 --quiet --run-id 00000000000000aa --bucket " + std::to_string(b) +
                                  "/3 --db '" + db + "' --certificates - 2>/dev/null | " + verifier + " --theorem - --bucket " + std::to_string(b) +
                                  "/3 --json --db '" + db + "' > '" + r + "'", out) == 0);
        all += " '" + r + "'";
    }
    CHECK(fixtures::run_verifier(verifier, " --join" + all, out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 10: 306 distinct types, each decomposable (3 buckets of run 00000000000000aa", 0) == 0);
    // A pipe cannot resume, and holds one bucket.
    CHECK(fixtures::run(bin + " prove -N 8 --db '" + db + "' --certificates - --checkpoint '" + d.path + "/ck' 2>&1 >/dev/null", out) == 2);
    CHECK(out.find("the records of completed chunks are gone with the pipe") != std::string::npos);
    CHECK(fixtures::run(bin + " prove -N 8 --db '" + db + "' --certificates - --buckets 4 2>&1 >/dev/null", out) == 2);
    CHECK(out.find("standard output takes one bucket (--bucket b/m)") != std::string::npos);
    CHECK(fixtures::run(bin + " prove -N 8 --db '" + db + "' --certificates x --bucket 4/4 2>&1", out) == 2);
    CHECK(out.find("--bucket 4/4: expected b/m with 0 <= b < m <= 4096") != std::string::npos);
    CHECK(fixtures::run(bin + " prove -N 8 --db '" + db + "' --certificates x --buckets 2 --run-id 12 2>&1", out) == 2);
    CHECK(out.find("--run-id: run id \"12\" is not 16 hex digits") != std::string::npos);
}

TEST_CASE("bucketed stream: a resumed part keeps its run id and rewrites a chunk whose bucket file is gone", "[certificate_stream]") {
    Dir d;
    const std::string db = n10_db(), p = d.path + "/s", ck = d.path + "/ck";
    ProveOptions o;
    o.max_n = 9, o.chunks = 4, o.threads = 1, o.buckets = 2, o.certificates = p, o.checkpoint = ck;
    o.progress = [](const std::string&) { throw std::runtime_error("interrupted"); };  // after the first chunk
    CHECK_THROWS_WITH(prove(o), "interrupted");
    const std::string id = nlohmann::json::parse(read_all(ck))["run_id"];  // drawn at random, kept in the checkpoint
    const int k = nlohmann::json::parse(read_all(ck))["completed"][0]["chunk"];
    REQUIRE(std::filesystem::remove(certificate_chunk_path(certificate_bucket_path(p, 1), k)));
    o.progress = nullptr;
    o.run_id = parse_run_id(id, "test") ^ 1;
    CHECK_THROWS_WITH(prove(o), Catch::Contains("is of run " + id + ", not of the run id given"));
    o.buckets = 4;
    CHECK_THROWS_WITH(prove(o), Catch::Contains("belongs to another run (different N, M, chunks, slack, split budget or buckets)"));
    o.buckets = 2, o.run_id = 0;
    const auto j = prove(o);
    CHECK(j["run_id"] == id);
    std::string out, all;
    for (int b = 0; b < 2; ++b) {
        REQUIRE(fixtures::run_verifier(verifier, " --theorem '" + certificate_bucket_path(p, b) + "' --bucket " + std::to_string(b) + "/2 --json --db '" +
                                                     db + "' > '" + d.path + "/r" + std::to_string(b) + "'", out) == 0);
        all += " '" + d.path + "/r" + std::to_string(b) + "'";
    }
    CHECK(fixtures::run_verifier(verifier, " --join" + all, out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 9: 73 distinct types, each decomposable (2 buckets of run " + id, 0) == 0);
}
