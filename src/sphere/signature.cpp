#include "signature.h"

#include <cctype>

#include "error.h"

namespace hexnode {

int Signature::n() const {
    int s = 0;
    for (int c : counts) s += c;
    return s;
}

int Signature::max_degree() const {
    for (int i = static_cast<int>(counts.size()) - 1; i >= 0; --i)
        if (counts[i] > 0) return i + 3;
    return 3;
}

bool Signature::euler_consistent() const {
    long s = 0;
    for (size_t i = 0; i < counts.size(); ++i) s += static_cast<long>(3 - static_cast<long>(i)) * counts[i];
    return s == 12;
}

std::string Signature::str() const {
    std::string s = "(";
    for (size_t i = 0; i < counts.size(); ++i) {
        if (i) s += ',';
        s += std::to_string(counts[i]);
    }
    return s + ")";
}

Signature signature_of(const Triangulation& t) {
    Signature s;
    s.counts.assign(std::max(3, t.max_degree() - 2), 0);
    for (int v = 0; v < t.n(); ++v)
        if (t.degree(v) >= 3) ++s.counts[t.degree(v) - 3];
    return s;
}

Signature parse_signature(const std::string& text) {
    Signature s;
    s.counts.clear();
    size_t i = 0;
    auto fail = [&](const std::string& what) {
        throw InputError("signature \"" + text + "\": " + what + " at character " + std::to_string(i + 1));
    };
    auto skip = [&] {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    };
    skip();
    if (i >= text.size() || text[i] != '(') fail("expected '('");
    ++i;
    for (;;) {
        skip();
        if (i >= text.size() || !std::isdigit(static_cast<unsigned char>(text[i])))
            fail("expected a non-negative count");
        long v = 0;
        while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
            v = v * 10 + (text[i] - '0');
            if (v > 1000000) fail("count too large");
            ++i;
        }
        s.counts.push_back(static_cast<int>(v));
        skip();
        if (i < text.size() && text[i] == ',') {
            ++i;
            continue;
        }
        if (i < text.size() && text[i] == ')') {
            ++i;
            break;
        }
        fail("expected ',' or ')'");
    }
    skip();
    if (i != text.size()) fail("unexpected text after ')'");
    if (s.counts.size() < 3) {
        i = 0;
        fail("a signature has at least three entries (degrees 3, 4, 5)");
    }
    while (s.counts.size() > 3 && s.counts.back() == 0) s.counts.pop_back();
    return s;
}

std::string Classification::name() const { return hexnode::name(kind); }

std::string Classification::str() const {
    std::string s = name();
    if (!valences.empty()) {
        s += '(';
        if (kind == TypeClass::curve) {
            s += std::to_string(valences[0]);
        } else {
            for (size_t i = 0; i < valences.size(); ++i) {
                if (i) s += ',';
                s += std::to_string(valences[i]);
            }
        }
        s += ')';
    }
    return s;
}

Classification classify(const Triangulation& t) {
    Classification c;
    std::vector<int> odd;
    for (int v = 0; v < t.n(); ++v)
        if (t.degree(v) != 4) odd.push_back(t.degree(v));
    if (odd.empty()) {
        c.kind = TypeClass::regular;
    } else if (odd.size() >= 3) {
        c.kind = TypeClass::node;
    } else if (odd.size() == 2 && odd[0] == odd[1]) {
        c.kind = TypeClass::curve;
        c.valences = odd;
    } else {
        c.kind = TypeClass::anomaly;
        c.valences = odd;
    }
    return c;
}

bool is_leaf(const Triangulation& t) {
    auto c = classify(t).kind;
    return c == TypeClass::regular || c == TypeClass::curve;
}

}  // namespace hexnode
