#include "recipe.h"

#include <cctype>

#include "canonical.h"
#include "cycles.h"
#include "error.h"
#include "generator.h"
#include "split.h"

namespace hexnode {

std::string Recipe::str() const {
    return parent.str() + " = " + left.str() + " +" + (k ? std::to_string(k) : std::string("n")) + " " + right.str();
}

Recipe parse_recipe(const std::string& text) {
    std::string s;
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c))) s += c;
    auto fail = [&](const std::string& what) { throw InputError("recipe \"" + text + "\": " + what); };
    auto eq = s.find('=');
    if (eq == std::string::npos) fail("expected PARENT=LEFT+kRIGHT, e.g. (0,3,6)=(0,4,4)+5(0,4,4)");
    auto close = s.find(')', eq);
    if (close == std::string::npos || close + 1 >= s.size() || s[close + 1] != '+')
        fail("expected '+k' after the left child's signature");
    size_t p = close + 2, q = p;
    while (q < s.size() && s[q] != '(') ++q;
    std::string kk = s.substr(p, q - p);
    Recipe r;
    r.parent = parse_signature(s.substr(0, eq));
    r.left = parse_signature(s.substr(eq + 1, close - eq));
    if (q >= s.size()) fail("missing the right child's signature");
    r.right = parse_signature(s.substr(q));
    if (kk == "n" || kk == "k" || kk == "?" || kk.empty()) {
        r.k = 0;
    } else {
        for (char c : kk)
            if (!std::isdigit(static_cast<unsigned char>(c))) fail("join valence \"" + kk + "\" is not a number (or n for any)");
        // Digits only, so only the length can make it unreadable.
        if (kk.size() > 4 || std::stoi(kk) < 3 || std::stoi(kk) > 1000) fail("join valence " + kk + " outside 3..1000");
        r.k = std::stoi(kk);
    }
    return r;
}

RecipeCheck check_recipe(const Recipe& r, int threads) {
    for (const Signature* s : {&r.parent, &r.left, &r.right})
        if (!s->euler_consistent())
            throw InputError("signature " + s->str() + " has no triangulation: sum of (6 - d) * count must be 12");
    RecipeCheck c;
    c.k = r.left.n() + r.right.n() - r.parent.n() - 2;
    if (r.k && r.k != c.k) {
        c.k_mismatch = true;
        return c;
    }
    if (c.k < 3) return c;
    auto parents = types_with_signature(r.parent, threads);
    c.types = static_cast<long>(parents.size());
    for (auto& t : parents) {
        c.cycles += for_each_simple_cycle(t, c.k, c.k, [&](const std::vector<int>& cyc) {
            auto sp = split(t, cyc);
            auto s1 = signature_of(sp.t1), s2 = signature_of(sp.t2);
            if ((s1 == r.left && s2 == r.right) || (s1 == r.right && s2 == r.left)) {
                c.exists = true;
                c.cycle = cyc;
                return false;
            }
            return true;
        });
        if (c.exists) {
            c.parent_key = canonical_key(t);
            break;
        }
    }
    return c;
}

}  // namespace hexnode
