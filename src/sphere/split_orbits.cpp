#include "split_orbits.h"

#include <set>

#include "canonical.h"
#include "cycles.h"
#include "signature.h"
#include "split.h"

namespace hexnode {

std::vector<SplitInfo> all_splits(const Triangulation& t, int max_length) {
    auto aut = automorphisms(t);
    std::vector<SplitInfo> out;
    std::set<std::vector<int>> seen;
    for_each_simple_cycle(t, 3, max_length > 0 ? max_length : t.n(), [&](const std::vector<int>& c) {
        auto nc = normal_cycle(c);
        if (seen.count(nc)) return true;
        long orbit = 0;
        for (auto& p : aut) {
            std::vector<int> img(c.size());
            for (size_t i = 0; i < c.size(); ++i) img[i] = p[c[i]];
            auto ni = normal_cycle(img);
            if (seen.insert(ni).second) ++orbit;
        }
        if (is_vertex_link(t, c)) return true;
        auto r = split(t, c);
        SplitInfo s;
        s.cycle = nc;
        s.k = r.k;
        s.n1 = r.t1.n();
        s.n2 = r.t2.n();
        s.sig1 = signature_of(r.t1).str();
        s.sig2 = signature_of(r.t2).str();
        s.key1 = canonical_key(r.t1);
        s.key2 = canonical_key(r.t2);
        s.shrinking = s.n1 < t.n() && s.n2 < t.n();
        s.orbit = orbit;
        out.push_back(std::move(s));
        return true;
    });
    return out;
}

}  // namespace hexnode
