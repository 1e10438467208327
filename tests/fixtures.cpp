#include "fixtures.h"

#include "mesh_format.h"

#include <catch2/catch.hpp>
#include <map>
#include <regex>

#include <filesystem>
#include <fstream>
#include <iostream>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <sys/wait.h>

#include "face_list.h"
#include "mesh_quality.h"

namespace fixtures {

using hexnode::Triangulation;

Triangulation from(const Faces& f) {
    Triangulation t = hexnode::from_faces(f);
    t.validate();
    return t;
}

Faces tetrahedron() { return {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}; }

Faces bipyramid(int k) {
    Faces f;
    for (int i = 0; i < k; ++i) {
        int a = 2 + i, b = 2 + (i + 1) % k;
        f.push_back({0, a, b});
        f.push_back({1, b, a});
    }
    return f;
}

Faces gyroelongated_bipyramid(int k) {
    // 0 north, 1 south, top ring t_i = 2 + i, bottom ring b_i = 2 + k + i
    // (b_i sits between t_i and t_{i+1}).
    Faces f;
    auto t = [&](int i) { return 2 + (i % k); };
    auto b = [&](int i) { return 2 + k + (i % k); };
    for (int i = 0; i < k; ++i) {
        f.push_back({0, t(i), t(i + 1)});
        f.push_back({1, b(i + 1), b(i)});
        f.push_back({t(i + 1), t(i), b(i)});
        f.push_back({t(i + 1), b(i), b(i + 1)});
    }
    return f;
}

Faces triaugmented_prism() {
    // Top triangle 0,1,2; bottom 3,4,5 (b_i under a_i); caps 6,7,8.
    Faces f{{0, 1, 2}, {3, 5, 4}};
    for (int i = 0; i < 3; ++i) {
        int a0 = i, a1 = (i + 1) % 3, b0 = 3 + i, b1 = 3 + (i + 1) % 3, s = 6 + i;
        f.push_back({s, a1, a0});
        f.push_back({s, a0, b0});
        f.push_back({s, b0, b1});
        f.push_back({s, b1, a1});
    }
    return f;
}

Faces snub_disphenoid() {
    return {{0, 3, 4}, {0, 4, 5}, {0, 5, 6}, {7, 0, 6}, {7, 6, 2}, {7, 2, 3}, {7, 3, 0},
            {1, 3, 2}, {1, 4, 3}, {1, 5, 4}, {1, 6, 5}, {1, 2, 6}};
}

Faces insert_in_face(Faces f, size_t face) {
    int x = 0;
    for (auto& t : f)
        for (int v : t) x = std::max(x, v + 1);
    auto [a, b, c] = f.at(face);
    f[face] = {a, b, x};
    f.push_back({b, c, x});
    f.push_back({c, a, x});
    return f;
}

std::vector<Named> degree5_family() {
    // Two opposite faces of the octahedron bipyramid(4): (0,2,3) and (1,5,4)
    // share no vertex.
    Faces oct = bipyramid(4);
    size_t top = 0, opposite = 0;
    for (size_t i = 0; i < oct.size(); ++i)
        if (oct[i] == std::array<int, 3>{1, 5, 4}) opposite = i;
    Faces oct2 = insert_in_face(insert_in_face(oct, top), opposite);
    return {
        {"(4,0,0)", "node", from(tetrahedron())},
        {"(2,3,0)", "curve", from(bipyramid(3))},
        {"(0,6,0)", "regular", from(bipyramid(4))},
        {"(2,2,2)", "node", from(insert_in_face(bipyramid(3), 0))},
        {"(0,5,2)", "curve", from(bipyramid(5))},
        {"(1,3,3)", "node", from(insert_in_face(bipyramid(4), 0))},
        {"(0,4,4)", "node", from(snub_disphenoid())},
        {"(2,0,6)", "node", from(oct2)},
        {"(0,3,6)", "node", from(triaugmented_prism())},
        {"(0,2,8)", "node", from(gyroelongated_bipyramid(4))},
        {"(0,0,12)", "node", from(gyroelongated_bipyramid(5))},
    };
}

Triangulation random_triangulation(int n, int flips, std::mt19937& rng) {
    Faces f = tetrahedron();
    while (static_cast<int>(f.size()) < 2 * n - 4)
        f = insert_in_face(f, std::uniform_int_distribution<size_t>(0, f.size() - 1)(rng));
    auto rot = hexnode::from_faces(f).rotation();
    auto pos = [&](int v, int w) {
        return static_cast<int>(std::find(rot[v].begin(), rot[v].end(), w) - rot[v].begin());
    };
    for (int i = 0; i < flips; ++i) {
        int a = std::uniform_int_distribution<int>(0, n - 1)(rng);
        int j = std::uniform_int_distribution<int>(0, static_cast<int>(rot[a].size()) - 1)(rng);
        int da = static_cast<int>(rot[a].size());
        int b = rot[a][j];
        int c = rot[a][(j + 1) % da];       // face (a, b, c)
        int d = rot[a][(j + da - 1) % da];  // face (a, d, b) = (b, a, d)
        if (rot[a].size() <= 3 || rot[b].size() <= 3) continue;
        if (std::find(rot[c].begin(), rot[c].end(), d) != rot[c].end()) continue;
        rot[a].erase(rot[a].begin() + j);
        rot[b].erase(rot[b].begin() + pos(b, a));
        rot[c].insert(rot[c].begin() + pos(c, a) + 1, d);  // at c: a, d, b
        rot[d].insert(rot[d].begin() + pos(d, b) + 1, c);  // at d: b, c, a
    }
    Triangulation t = Triangulation::from_rotation(rot);
    t.validate();
    return t;
}

std::vector<int> random_cycle(const Triangulation& t, std::mt19937& rng) {
    for (;;) {
        int v0 = std::uniform_int_distribution<int>(0, t.n() - 1)(rng);
        std::vector<int> path{v0};
        std::vector<char> used(t.n(), 0);
        used[v0] = 1;
        for (int step = 0; step < 4 * t.n(); ++step) {
            int v = path.back();
            if (path.size() >= 3 && t.adjacent(v, v0) && std::uniform_int_distribution<int>(0, 2)(rng) == 0)
                return path;
            std::vector<int> options;
            for (int w : t.neighbours(v))
                if (!used[w]) options.push_back(w);
            if (options.empty()) break;
            int w = options[std::uniform_int_distribution<size_t>(0, options.size() - 1)(rng)];
            used[w] = 1;
            path.push_back(w);
        }
        if (path.size() >= 3 && t.adjacent(path.back(), v0)) return path;
    }
}

int run(const std::string& cmd, std::string& out) {
    out.clear();
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) throw std::runtime_error("popen failed: " + cmd);
    char buf[4096];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int run_verifier(const std::string& verifier, const std::string& args, std::string& out) {
    const int fast = run(verifier + " " + args, out);
    std::string plain;
    const int reference = run(verifier + " --reference " + args, plain);
    // What the machine decides: speed, CPU time, memory.
    static const std::regex speed(R"re([0-9.e+]+ (types/s|CPU-s)|"(seconds|types_per_second|splits_per_second|cpu_seconds|peak_memory_bytes)": [0-9.e+-]+)re");
    INFO("hexnode-verify [--reference] " << args);
    CHECK(reference == fast);
    CHECK(std::regex_replace(plain, speed, "*") == std::regex_replace(out, speed, "*"));
    return fast;
}

std::string temp_dir() {
    char tmpl[] = "/tmp/hexnode-test-XXXXXX";
    char* d = mkdtemp(tmpl);
    if (!d) throw std::runtime_error("mkdtemp failed");
    return d;
}

void skip(const std::string& reason) {
    std::cout << "[skipped] " << reason << std::endl;
}

std::string shared_meshes_or_skip() {
    const std::string dir = std::string(HEXNODE_SOURCE_DIR) + "/../shared/meshes";
    if (std::filesystem::is_directory(dir)) return dir;
    skip(dir + " is absent: the tests on the shared meshes did not run");
    return "";
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> shared_mesh_files_or_skip() {
    std::vector<std::string> files;
    const std::string dir = shared_meshes_or_skip();
    if (dir.empty()) return files;
    for (const auto& f : std::filesystem::directory_iterator(dir))
        if (hexnode::mesh_format_of(f.path().string())) files.push_back(f.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

hexnode::HexMesh pad(const hexnode::HexMesh& m) {
    const auto& F = hexnode::kHexFace;
    std::map<std::array<int, 4>, std::pair<int, std::array<int, 4>>> faces;
    for (auto& h : m.hexes)
        for (auto& f : F) {
            std::array<int, 4> q{h[f[0]], h[f[1]], h[f[2]], h[f[3]]}, s = q;
            std::sort(s.begin(), s.end());
            ++faces[s].first;
            faces[s].second = q;
        }
    hexnode::HexMesh out = m;
    std::map<int, int> lifted;
    auto lift = [&](int v) {
        auto it = lifted.find(v);
        if (it != lifted.end()) return it->second;
        auto p = m.points[v];
        out.points.push_back({2 * p[0], 2 * p[1], 2 * p[2]});
        return lifted[v] = static_cast<int>(out.points.size()) - 1;
    };
    for (auto& [s, f] : faces)
        if (f.first == 1) {
            auto& q = f.second;
            out.hexes.push_back({q[0], q[1], q[2], q[3], lift(q[0]), lift(q[1]), lift(q[2]), lift(q[3])});
        }
    return out;
}

hexnode::HexMesh grid(int nx, int ny, int nz) {
    hexnode::HexMesh m;
    auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) m.points.push_back({double(i), double(j), double(k)});
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1),
                                   id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
    return m;
}

bool same_hexes_up_to_turn(const std::vector<std::array<int, 8>>& a, const std::vector<std::array<int, 8>>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        bool turned = false;
        for (int r = 0; r < 4 && !turned; ++r) {
            bool all = true;
            for (int c = 0; c < 4; ++c) all = all && b[i][c] == a[i][(c + r) % 4] && b[i][c + 4] == a[i][(c + r) % 4 + 4];
            turned = all;
        }
        if (!turned) return false;
    }
    return true;
}

}  // namespace fixtures
