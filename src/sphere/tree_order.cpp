#include "tree_order.h"

#include <cmath>
#include <stdexcept>

#include "error.h"
#include "signature.h"

namespace hexnode {

std::string name(TreeOrder o) {
    switch (o) {
        case TreeOrder::best: return "best";
        case TreeOrder::splits: return "splits";
        case TreeOrder::first: return "first";
    }
    return "?";
}

TreeOrder parse_tree_order(const std::string& s) {
    if (s == "best") return TreeOrder::best;
    if (s == "splits") return TreeOrder::splits;
    if (s == "first") return TreeOrder::first;
    throw InputError("order '" + s + "' is not one of best, splits, first");
}

double leaf_quality(int valence) {
    if (valence < 3) throw std::invalid_argument("leaf_quality: valence " + std::to_string(valence) + " < 3");
    if (valence == 4) return 1;
    constexpr double kPi = 3.14159265358979323846;
    // sin(2 pi/3) = sin(pi/3): compute both from the same angle so they tie exactly.
    return std::sin(2 * kPi / (valence == 3 ? 6 : valence));
}

double leaf_quality(const Triangulation& t) {
    const auto c = classify(t);
    if (c.kind == TypeClass::regular) return 1;
    if (c.kind != TypeClass::curve) throw std::invalid_argument("leaf_quality: " + signature_of(t).str() + " is a node");
    return leaf_quality(c.valences.at(0));
}

bool better(const TreeCost& a, const TreeCost& b, TreeOrder o) {
    if (o == TreeOrder::best && std::abs(a.quality - b.quality) > 1e-9) return a.quality > b.quality;
    if (a.splits != b.splits) return a.splits < b.splits;
    return o == TreeOrder::best && a.max_valence < b.max_valence;
}

std::string describe(TreeOrder o) {
    switch (o) {
        case TreeOrder::best: return "quality bound (higher first), then fewest splits, then smallest largest valence";
        case TreeOrder::splits: return "fewest splits";
        case TreeOrder::first: return "none: the first shrinking split found";
    }
    return "?";
}

}  // namespace hexnode
