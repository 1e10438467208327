#include <catch2/catch.hpp>

#include <random>
#include <stdexcept>
#include <type_traits>

#include "error.h"
#include "face_list.h"
#include "fixtures.h"
#include "triangulation.h"

using namespace hexnode;

TEST_CASE("triangulation: dart conventions on the tetrahedron", "[triangulation]") {
    auto t = fixtures::from(fixtures::tetrahedron());
    REQUIRE(t.n() == 4);
    CHECK(t.num_edges() == 6);
    CHECK(t.num_faces() == 4);
    for (int d = 0; d < t.num_darts(); ++d) {
        CHECK(t.twin(t.twin(d)) == d);
        CHECK(t.tail(t.twin(d)) == t.head(d));
        CHECK(t.face_next(t.face_next(t.face_next(d))) == d);
        CHECK(t.prev_ccw(t.next_ccw(d)) == d);
        // The face left of d is (tail, head, head(next_ccw)).
        CHECK(t.head(t.face_next(d)) == t.head(t.next_ccw(d)));
    }
    auto faces = t.faces();
    std::vector<std::array<int, 3>> expect{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
    CHECK(faces == expect);
}

TEST_CASE("triangulation: mirror, relabel, normalise", "[triangulation]") {
    std::mt19937 rng(7);
    for (int i = 0; i < 20; ++i) {
        auto t = fixtures::random_triangulation(6 + i % 10, 50, rng);
        auto m = t.mirrored();
        m.validate();
        CHECK(m.mirrored() == t.normalised());
        std::vector<int> p(t.n());
        for (int v = 0; v < t.n(); ++v) p[v] = (v + 3) % t.n();
        auto r = t.relabelled(p);
        r.validate();
        std::vector<int> q(t.n());
        for (int v = 0; v < t.n(); ++v) q[p[v]] = v;
        CHECK(r.relabelled(q) == t.normalised());
        CHECK(from_faces(t.faces()).normalised() == t.normalised());
    }
    auto t = fixtures::from(fixtures::tetrahedron());
    CHECK_THROWS_WITH(t.relabelled({0, 1, 1, 2}), Catch::Contains("not a permutation"));
}

TEST_CASE("triangulation: assign_rotation rebuilds in place, with the reverse darts as twins", "[triangulation]") {
    std::mt19937 rng(7);
    Triangulation reused;
    for (int i = 0; i < 30; ++i) {
        auto t = fixtures::random_triangulation(5 + i % 12, 40, rng);
        std::vector<int> first{0}, heads;
        for (int v = 0; v < t.n(); ++v) {
            for (int w : t.neighbours(v)) heads.push_back(w);
            first.push_back(static_cast<int>(heads.size()));
        }
        reused.assign_rotation(first, heads);  // a smaller or larger map than the last one
        reused.validate();
        REQUIRE(reused.n() == t.n());
        CHECK(reused.rotation() == t.rotation());
        for (int d = 0; d < reused.num_darts(); ++d) {  // the twin is the reverse dart, by definition
            const int e = reused.twin(d);
            REQUIRE(e >= 0);
            CHECK((reused.tail(e) == reused.head(d) && reused.head(e) == reused.tail(d) && reused.twin(e) == d));
        }
    }
    CHECK_THROWS_WITH(reused.assign_rotation({0, 2}, {1}), Catch::Contains("offsets do not run from 0 to the number of darts"));
    CHECK_THROWS_WITH(reused.assign_rotation({1, 1}, {1}), Catch::Contains("offsets do not run from 0"));
    CHECK_THROWS_WITH(reused.assign_rotation({0, 2, 1, 3}, {1, 2, 0}), Catch::Contains("offsets do not run from 0"));
}

TEST_CASE("triangulation: validate names each violation", "[triangulation][errors]") {
    using R = std::vector<std::vector<int>>;
    // Too small.
    CHECK_THROWS_WITH(Triangulation::from_rotation(R{{1, 2}, {2, 0}, {0, 1}}).validate(),
                      Catch::Contains("at least 4 vertices"));
    // Asymmetric adjacency.
    CHECK_THROWS_WITH(Triangulation::from_rotation(R{{1}, {}}), Catch::Contains("not symmetric"));
    // Out of range.
    CHECK_THROWS_WITH(Triangulation::from_rotation(R{{5}}), Catch::Contains("outside"));
    // Loop.
    CHECK_THROWS_WITH(Triangulation::from_rotation(R{{0, 0, 1, 2, 3}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}}).validate(),
                      Catch::Contains("loop"));
    // Double edge: 0-1 twice.
    CHECK_THROWS_WITH(Triangulation::from_rotation(R{{1, 2, 1, 3}, {0, 3, 0, 2}, {0, 1, 3}, {0, 2, 1}}).validate(),
                      Catch::Contains("more than one edge"));
    // Degree 2: the triangle's... a 4-cycle embedded as a "pillow" has degree 2 vertices.
    CHECK_THROWS_WITH(Triangulation::from_rotation(R{{1, 3}, {2, 0}, {3, 1}, {0, 2}}).validate(),
                      Catch::Contains("vertex 0 has degree 2: degree <= 2 is not a hex node"));
    // Disconnected: two tetrahedra.
    {
        R two{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}, {5, 6, 7}, {4, 7, 6}, {4, 5, 7}, {4, 6, 5}};
        CHECK_THROWS_WITH(Triangulation::from_rotation(two).validate(), Catch::Contains("not connected: vertex 4"));
    }
    // A quadrilateral face: the octahedron with one equator edge removed
    // would leave degree... use K4 with a wrong rotation at vertex 3.
    CHECK_THROWS_WITH(Triangulation::from_rotation(R{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 1, 2}}).validate(),
                      Catch::Contains("sides, not 3"));
}

TEST_CASE("triangulation: a failed validate() is a logic error, a reader's failure an input error", "[triangulation][errors]") {
    // Inside the library a triangulation that fails validate() is a bug
    // (main: exit 4); the readers turn it into InputError (exit 2).
    static_assert(!std::is_base_of_v<InputError, ValidationError>);
    static_assert(std::is_base_of_v<std::logic_error, ValidationError>);
    using R = std::vector<std::vector<int>>;
    CHECK_THROWS_AS(Triangulation::from_rotation(R{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 1, 2}}).validate(), ValidationError);
    fixtures::Faces two_tetrahedra{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}, {4, 5, 6}, {4, 6, 7}, {4, 7, 5}, {5, 7, 6}};
    CHECK_THROWS_AS(from_faces(two_tetrahedra), InputError);
    CHECK_THROWS_WITH(from_faces(two_tetrahedra), Catch::Contains("not connected"));
}

TEST_CASE("triangulation: the 7-vertex torus is rejected for its Euler characteristic", "[triangulation][errors]") {
    // Moebius' 7-vertex torus: faces (i, i+1, i+3) and (i, i+3, i+2) mod 7.
    fixtures::Faces torus;
    for (int i = 0; i < 7; ++i) {
        torus.push_back({i, (i + 1) % 7, (i + 3) % 7});
        torus.push_back({i, (i + 3) % 7, (i + 2) % 7});
    }
    CHECK_THROWS_WITH(from_faces(torus),
                      "Euler characteristic V - E + F = 7 - 21 + 14 = 0, not 2 (not a sphere)");
}
