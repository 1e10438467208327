#include "face_list.h"

#include <algorithm>
#include <istream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "error.h"

namespace hexnode {

Triangulation from_faces(const std::vector<std::array<int, 3>>& faces, const std::vector<int>& lines) {
    auto where = [&](size_t f) {
        return lines.empty() ? "face " + std::to_string(f + 1) : "line " + std::to_string(lines[f]);
    };
    int n = 0;
    for (size_t f = 0; f < faces.size(); ++f)
        for (int v : faces[f]) {
            if (v < 0) throw InputError(where(f) + ": negative vertex index " + std::to_string(v));
            if (v > 1000000) throw InputError(where(f) + ": vertex index " + std::to_string(v) + " is absurdly large");
            n = std::max(n, v + 1);
        }
    // succ[(a,b)] = c for the ccw face (a, b, c): around a, b is followed by c.
    std::map<std::pair<int, int>, std::pair<int, size_t>> succ;
    for (size_t f = 0; f < faces.size(); ++f) {
        const auto& t = faces[f];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            throw InputError(where(f) + ": the triangle (" + std::to_string(t[0]) + "," + std::to_string(t[1]) +
                             "," + std::to_string(t[2]) + ") repeats a vertex");
        for (int i = 0; i < 3; ++i) {
            int a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
            auto [it, fresh] = succ.emplace(std::make_pair(a, b), std::make_pair(c, f));
            if (!fresh)
                throw InputError(where(f) + ": the oriented edge " + std::to_string(a) + "->" + std::to_string(b) +
                                 " is also used by " + where(it->second.second) +
                                 " (faces must be oriented consistently, each edge shared by exactly two faces)");
        }
    }
    for (const auto& [ab, cf] : succ)
        if (!succ.count({ab.second, ab.first}))
            throw InputError(where(cf.second) + ": the edge " + std::to_string(ab.first) + "-" + std::to_string(ab.second) +
                             " has a face on one side only (the surface has a boundary or an inconsistent orientation)");
    // Rotation around a: start anywhere, follow succ.
    std::vector<std::vector<int>> out(n);
    std::vector<int> count(n, 0);
    for (const auto& [ab, cf] : succ) ++count[ab.first];
    for (int v = 0; v < n; ++v)
        if (count[v] == 0) throw InputError("vertex " + std::to_string(v) + " appears in no face");
    for (const auto& [ab, cf] : succ) {
        int a = ab.first;
        if (!out[a].empty()) continue;
        int b = ab.second;
        do {
            out[a].push_back(b);
            b = succ.at({a, b}).first;
        } while (b != ab.second && static_cast<int>(out[a].size()) <= count[a]);
        if (static_cast<int>(out[a].size()) != count[a])
            throw InputError("vertex " + std::to_string(a) + ": its " + std::to_string(count[a]) +
                             " faces form more than one fan (the link is not one cycle; a non-manifold vertex)");
    }
    Triangulation t = Triangulation::from_rotation(out);
    try {
        t.validate();
    } catch (const ValidationError& e) {
        throw InputError(e.what());  // the faces given are not a sphere triangulation
    }
    return t;
}

Triangulation read_face_list(std::istream& in) {
    std::vector<std::array<int, 3>> faces;
    std::vector<int> lines;
    std::string line;
    int ln = 0;
    while (std::getline(in, line)) {
        ++ln;
        size_t p = line.find_first_not_of(" \t\r");
        if (p == std::string::npos || line[p] == '#') continue;
        std::istringstream ss(line);
        std::vector<std::string> tok;
        for (std::string w; ss >> w && tok.size() < 4;) tok.push_back(w);
        const std::string at = "line " + std::to_string(ln) + ": ";
        if (tok.size() < 3)
            throw InputError(at + "expected three vertex indices, got " + std::to_string(tok.size()) + " in \"" + line.substr(0, 60) + "\"");
        if (tok.size() > 3) throw InputError(at + "unexpected text \"" + tok[3].substr(0, 40) + "\" after three vertex indices");
        // Each index digit by digit, so that no value is cut or wraps.
        std::array<int, 3> f{};
        for (int i = 0; i < 3; ++i) {
            const std::string& w = tok[i];
            const bool negative = w[0] == '-';
            if (w.size() == size_t(negative) || w.find_first_not_of("0123456789", negative) != std::string::npos)
                throw InputError(at + "\"" + w.substr(0, 40) + "\" is not a vertex index (a non-negative integer)");
            long v = 0;
            for (size_t k = negative; k < w.size() && v <= 1000000; ++k) v = v * 10 + (w[k] - '0');
            if (negative || v > 1000000) throw InputError(at + "vertex index " + w.substr(0, 40) + " out of range (0..1000000)");
            f[i] = static_cast<int>(v);
        }
        faces.push_back(f);
        lines.push_back(ln);
    }
    if (faces.empty()) throw InputError("face list: no faces");
    return from_faces(faces, lines);
}

Triangulation parse_face_list(const std::string& text) {
    std::istringstream ss(text);
    return read_face_list(ss);
}

std::string to_face_list(const Triangulation& t) {
    std::string s = "# n=" + std::to_string(t.n()) + " faces=" + std::to_string(t.num_faces()) + "\n";
    for (const auto& f : t.faces())
        s += std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
    return s;
}

void orient_faces(std::vector<std::array<int, 3>>& faces) {
    std::map<std::pair<int, int>, std::vector<int>> by_edge;  // undirected edge -> faces
    for (size_t i = 0; i < faces.size(); ++i)
        for (int k = 0; k < 3; ++k) by_edge[std::minmax(faces[i][k], faces[i][(k + 1) % 3])].push_back(static_cast<int>(i));
    for (auto& [e, fs] : by_edge)
        if (fs.size() > 2)
            throw InputError("edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " is in " + std::to_string(fs.size()) + " triangles");
    auto has_directed = [&](int f, int a, int b) {
        for (int k = 0; k < 3; ++k)
            if (faces[f][k] == a && faces[f][(k + 1) % 3] == b) return true;
        return false;
    };
    std::vector<char> done(faces.size(), 0);
    for (size_t s0 = 0; s0 < faces.size(); ++s0) {
        if (done[s0]) continue;
        done[s0] = 1;
        std::vector<int> stack{static_cast<int>(s0)};
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const int a = faces[f][k], b = faces[f][(k + 1) % 3];
                for (int g : by_edge[std::minmax(a, b)]) {
                    if (g == f) continue;
                    const bool agrees = has_directed(g, b, a);  // g must run b -> a
                    if (done[g]) {
                        if (!agrees)
                            throw InputError("the triangles around edge " + std::to_string(a) + "-" + std::to_string(b) + " cannot be oriented consistently");
                        continue;
                    }
                    if (!agrees) std::swap(faces[g][1], faces[g][2]);
                    done[g] = 1;
                    stack.push_back(g);
                }
            }
        }
    }
}

}  // namespace hexnode
