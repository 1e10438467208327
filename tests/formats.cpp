#include <catch2/catch.hpp>
#include <sstream>

#include "error.h"
#include "face_list.h"
#include "fixtures.h"
#include "graph6.h"
#include "planar_code.h"
#include "reader.h"

using namespace hexnode;

namespace {
std::vector<Triangulation> read_all(const std::string& data, Format f = Format::automatic) {
    std::istringstream in(data);
    TriangulationReader r(in, f);
    std::vector<Triangulation> out;
    while (auto t = r.next()) {
        t->validate();
        out.push_back(*t);
    }
    return out;
}
}  // namespace

TEST_CASE("planar_code: binary round trip, with and without header", "[formats]") {
    auto fam = fixtures::degree5_family();
    std::string body;
    for (auto& f : fam) append_planar_code(f.t, body);
    for (const std::string& data : {body, std::string(planar_code_header()) + body}) {
        auto back = read_all(data);
        REQUIRE(back.size() == fam.size());
        for (size_t i = 0; i < fam.size(); ++i) CHECK(back[i] == fam[i].t);
    }
}

TEST_CASE("planar_code: plantri's clockwise convention", "[formats]") {
    // plantri -a writes the tetrahedron (n = 4) as "4 bcd,adc,abd,acb".
    auto t = from_planar_ascii("4 bcd,adc,abd,acb");
    t.validate();
    CHECK(to_planar_ascii(t) == "4 bcd,adc,abd,acb");
    // Clockwise b,c,d around a is counter-clockwise d,c,b.
    CHECK(std::vector<int>(t.neighbours(0).begin(), t.neighbours(0).end()) == std::vector<int>{3, 2, 1});
    std::string bin;
    append_planar_code(t, bin);
    CHECK(bin == std::string("\x04\x02\x03\x04\x00\x01\x04\x03\x00\x01\x02\x04\x00\x01\x03\x02\x00", 17));
}

TEST_CASE("planar_code: ascii round trip", "[formats]") {
    std::string text;
    auto fam = fixtures::degree5_family();
    for (auto& f : fam) text += to_planar_ascii(f.t) + "\n";
    auto back = read_all(text);
    REQUIRE(back.size() == fam.size());
    for (size_t i = 0; i < fam.size(); ++i) CHECK(back[i] == fam[i].t);
}

TEST_CASE("planar_code: two-byte entries", "[formats]") {
    auto t = fixtures::from(fixtures::bipyramid(300));
    std::string bin;
    append_planar_code(t, bin);
    CHECK(bin[0] == '\0');
    auto back = read_all(std::string(planar_code_header()) + bin);
    REQUIRE(back.size() == 1);
    CHECK(back[0] == t);
}

TEST_CASE("planar_code: malformed input", "[formats][errors]") {
    std::string good;
    append_planar_code(fixtures::from(fixtures::tetrahedron()), good);
    CHECK_THROWS_WITH(read_all(good.substr(0, 9)), Catch::Contains("graph 1 (byte 0): truncated in the neighbour list of vertex 3"));
    std::string bad = good;
    bad[1] = 9;
    CHECK_THROWS_WITH(read_all(bad), Catch::Contains("vertex 1 lists neighbour 9 but n = 4"));
    CHECK_THROWS_WITH(read_all(">>planar_code xx<<" + good), Catch::Contains("unknown header"));
    // Second graph broken: the ordinal is named.
    std::string two = good + good.substr(0, 5);
    CHECK_THROWS_WITH(read_all(two), Catch::Contains("planar_code graph 2 (byte 17)"));
    // A valid rotation system of a non-triangulation: the 4-cycle pillow.
    std::string pillow("\x04\x02\x04\x00\x03\x01\x00\x04\x02\x00\x01\x03\x00", 13);
    CHECK_THROWS_WITH(read_all(pillow, Format::planar_code), Catch::Contains("degree 2"));
    // Ascii.
    CHECK_THROWS_WITH(from_planar_ascii("4 bcd,adc,abd"), Catch::Contains("expected 4 neighbour lists, found 3"));
    CHECK_THROWS_WITH(from_planar_ascii("4 bcd,adc,abd,acz"), Catch::Contains("unexpected character 'z' at column 17"));
    CHECK_THROWS_WITH(from_planar_ascii("x bcd"), Catch::Contains("expected the vertex count"));
    CHECK_THROWS_WITH(from_planar_ascii("4 bcd,adc,abd,abc"), Catch::Contains("sides, not 3"));
}

TEST_CASE("graph6: round trip and embedding", "[formats]") {
    auto fam = fixtures::degree5_family();
    for (auto& f : fam) {
        auto g6 = to_graph6(f.t);
        auto back = from_graph6(g6);
        back.validate();
        CHECK(to_graph6(back) == g6);
        // Same map up to reflection: same faces as t or as its mirror.
        auto faces = back.faces();
        CHECK((faces == f.t.faces() || faces == f.t.mirrored().faces()));
    }
    CHECK(to_graph6(fixtures::from(fixtures::tetrahedron())) == "C~");
}

TEST_CASE("graph6: malformed and non-triangulation input", "[formats][errors]") {
    CHECK_THROWS_WITH(from_graph6("C~x"), Catch::Contains("length 3, expected 2 for n = 4"));
    CHECK_THROWS_WITH(from_graph6("C\x01"), Catch::Contains("outside 63..126"));
    // K5 has 10 edges = 3*5-6+1: not planar ... it has the wrong edge count first.
    CHECK_THROWS_WITH(from_graph6("D~{"), Catch::Contains("has 10 edges; a sphere triangulation with n = 5 has 3n - 6 = 9"));
    // K_{3,3} plus three edges inside one side: 12 edges for n = 6, non-planar.
    // Build it: parts {0,1,2} and {3,4,5}.
    std::vector<std::vector<int>> adj(6);
    auto add = [&](int a, int b) { adj[a].push_back(b); adj[b].push_back(a); };
    for (int a = 0; a < 3; ++a)
        for (int b = 3; b < 6; ++b) add(a, b);
    add(0, 1); add(1, 2); add(0, 2);
    CHECK_THROWS_WITH(from_graph6(graph6_of_adjacency(adj)), Catch::Contains("not planar"));
    // A 4-cycle: degree 2.
    std::vector<std::vector<int>> c4{{1, 3}, {0, 2}, {1, 3}, {0, 2}};
    CHECK_THROWS_WITH(from_graph6(graph6_of_adjacency(c4)), Catch::Contains("vertex 0 has degree 2"));
}

TEST_CASE("face list: round trip and errors", "[formats][errors]") {
    auto ico = fixtures::from(fixtures::gyroelongated_bipyramid(5));
    auto text = to_face_list(ico);
    auto back = parse_face_list(text);
    back.validate();
    CHECK(back == ico.normalised());
    CHECK(read_all(text).size() == 1);
    CHECK_THROWS_WITH(parse_face_list("0 1 2\n0 2 3\n0 3 1\n1 2 3\n"),
                      "line 4: the oriented edge 1->2 is also used by line 1 (faces must be oriented consistently, each edge shared by exactly two faces)");
    CHECK_THROWS_WITH(parse_face_list("0 1 2\n0 2 3\n0 3 1\n"), Catch::Contains("has a face on one side only"));
    CHECK_THROWS_WITH(parse_face_list("0 1 1\n"), "line 1: the triangle (0,1,1) repeats a vertex");
    CHECK_THROWS_WITH(parse_face_list("0 1\n"), Catch::Contains("line 1: expected three vertex indices"));
    CHECK_THROWS_WITH(parse_face_list("0 1 2 3\n"), Catch::Contains("line 1: unexpected text \"3\""));
    CHECK_THROWS_WITH(parse_face_list("0 -1 2\n"), Catch::Contains("line 1: vertex index -1 out of range"));
    CHECK_THROWS_WITH(parse_face_list("# nothing\n"), "face list: no faces");
    CHECK_THROWS_WITH(parse_face_list("0 1 2\n0 2 4\n0 4 1\n1 4 2\n"), "vertex 3 appears in no face");
    // Two tetrahedra sharing vertex 0: a non-manifold vertex.
    CHECK_THROWS_WITH(parse_face_list("0 1 2\n0 2 3\n0 3 1\n1 3 2\n0 4 5\n0 5 6\n0 6 4\n4 6 5\n"),
                      Catch::Contains("vertex 0: its 6 faces form more than one fan"));
}
