#include <catch2/catch.hpp>

#include <regex>

#include "certificate_db.h"
#include "fixtures.h"
#include "recipe_drawing.h"

using namespace hexnode;

namespace {
size_t count(const std::string& s, const std::string& what) {
    size_t c = 0;
    for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++c;
    return c;
}
struct Box {
    double x, y;
};
}  // namespace

TEST_CASE("recipe_drawing: one box per tree node, two arrows per split, boxes apart and inside", "[recipe_drawing]") {
    CertificateDb db(std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite", DbAccess::read_only);
    for (auto faces : {fixtures::triaugmented_prism(), fixtures::gyroelongated_bipyramid(5), fixtures::tetrahedron()}) {
        auto tree = recipe_tree(&db, fixtures::from(faces));
        tree.validate();
        RecipeDrawOptions o;
        o.box = 160;
        const auto svg = svg_recipe_tree(tree, o);
        CHECK(svg == svg_recipe_tree(tree, o));  // deterministic
        CHECK(count(svg, "marker-end=\"url(#arrow)\"") == 2 * static_cast<size_t>(tree.splits()));
        size_t thick = 0;
        for (auto& n : tree.nodes) thick += n.cycle.size();
        CHECK(count(svg, "stroke-width=\"5\"") == thick);
        std::smatch m;
        REQUIRE(std::regex_search(svg, m, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")));
        const double W = std::stod(m[1]), H = std::stod(m[2]);
        std::vector<Box> boxes;
        const std::regex tr("<g transform=\"translate\\(([-0-9.]+),([-0-9.]+)\\)\"><rect");
        for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tr); it != std::sregex_iterator(); ++it)
            boxes.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
        REQUIRE(boxes.size() == tree.nodes.size());
        const double bw = 160 + 8, bh = 160 + 46 + 8;  // box frame incl. its 4 px border
        for (size_t i = 0; i < boxes.size(); ++i) {
            CHECK(boxes[i].x - 4 >= -0.5);
            CHECK(boxes[i].y - 4 >= -0.5);
            CHECK(boxes[i].x - 4 + bw <= W + 0.5);
            CHECK(boxes[i].y - 4 + bh <= H + 0.5);
            for (size_t j = i + 1; j < boxes.size(); ++j) {
                const bool apart = boxes[i].x + bw <= boxes[j].x || boxes[j].x + bw <= boxes[i].x ||
                                   boxes[i].y + bh <= boxes[j].y || boxes[j].y + bh <= boxes[i].y;
                CHECK(apart);
            }
        }
        // every split lies above its children (arrows point down)
        for (size_t i = 0; i < tree.nodes.size(); ++i)
            if (!tree.nodes[i].is_leaf()) {
                CHECK(boxes[tree.nodes[i].left].y > boxes[i].y + bh);
                CHECK(boxes[tree.nodes[i].right].y > boxes[i].y + bh);
            }
    }
}

TEST_CASE("recipe_drawing: captions", "[recipe_drawing]") {
    CertificateDb db(std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite", DbAccess::read_only);
    auto tree = recipe_tree(&db, fixtures::from(fixtures::triaugmented_prism()));
    const auto svg = svg_recipe_tree(tree);
    CHECK(count(svg, ">= (0,4,4) +5 (0,4,4)</text>") == 1);
    CHECK(count(svg, ">= (0,5,2) +4 (0,5,2)</text>") == 2);
    CHECK(count(svg, ">curve, valence 5</text>") == 4);
    CHECK(svg.find("<title>decomposition of (0,3,6): 3 splits</title>") != std::string::npos);
    CHECK_THROWS(svg_recipe_tree(RecipeTree{}));
}
