#include "cost_estimate.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "certificate_stream.h"
#include "error.h"
#include "generator.h"
#include "option_range.h"

namespace hexnode {

namespace {

nlohmann::json read_report(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("measured run: cannot open " + path);
    try {
        return nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw InputError("measured run: " + path + " is not JSON: " + e.what());
    }
}

double number(const nlohmann::json& j, const char* field, const std::string& path) {
    if (!j.contains(field) || !j[field].is_number()) throw InputError("measured run: " + path + " has no number \"" + field + "\"");
    return j[field].get<double>();
}

/// The hashes a bucket's verifier reserves for n (verify/theorem.cpp,
/// bucket_capacity: the share and 8 standard deviations more).
double bucket_hashes(int n, int m) {
    const double share = static_cast<double>(a000109(n)) / m;
    return std::min(static_cast<double>(a000109(n)), share + 8 * std::sqrt(share) + 64);
}

double types_up_to(int N) {
    double t = 0;
    for (int n = 4; n <= N; ++n) t += static_cast<double>(a000109(n));
    return t;
}

/// The chunk count the cluster scripts choose (options.sh).
int default_chunks(int N, int parts) { return std::max({64, parts, N >= 18 ? 1024 : 0}); }

}  // namespace

MeasuredRun read_measured_run(const std::string& folder) {
    MeasuredRun r;
    r.folder = folder;
    const std::string pp = folder + "/prove.json", vp = folder + "/verify.json";
    const auto p = read_report(pp), v = read_report(vp);
    if (!v.value("verified", false)) throw InputError("measured run: " + vp + " is not a verified run");
    r.max_n = static_cast<int>(number(p, "max_vertices", pp));
    r.chunks = static_cast<int>(number(p, "chunks", pp));
    r.buckets = static_cast<int>(number(v, "buckets", vp));
    r.types = number(v, "types", vp);
    r.prove_cpu = number(p, "cpu_seconds", pp), r.prove_peak = number(p, "peak_memory_bytes", pp);
    r.verify_cpu = number(v, "cpu_seconds", vp), r.verify_peak = number(v, "peak_memory_bytes", vp);
    r.bytes = number(v, "compressed_bytes", vp);
    if (p.contains("threads") && p["threads"].is_number_integer()) r.threads = p["threads"].get<int>();
    if (number(v, "theorem_up_to", vp) != r.max_n) throw InputError("measured run: " + vp + " and " + pp + " are of different N");
    return r;
}

nlohmann::json estimate_theorem_cost(const MeasuredRun& a0, const MeasuredRun& b0, const EstimateOptions& o) {
    const MeasuredRun& a = a0.max_n < b0.max_n ? a0 : b0;
    const MeasuredRun& b = a0.max_n < b0.max_n ? b0 : a0;
    if (a.max_n == b.max_n) throw InputError("--estimate needs two measured runs of different N (both are N = " + std::to_string(a.max_n) + ")");
    OptionRange<int>{"--max-vertices", b.max_n, 20}.check(o.max_n, " (from the larger measured N up to 20)");
    OptionRange<int>{"--buckets", 1, kMaxBuckets}.check(o.buckets);
    OptionRange<int>{"--parts", 1, 100000}.check(o.parts);
    OptionRange<int>{"--cores", 1, 1 << 20}.check(o.cores);
    const int K = o.chunks > 0 ? o.chunks : default_chunks(o.max_n, o.parts);
    const double Ta = a.types, Tb = b.types;
    // Per stage: the top layer's cost per type and the growth per n.
    struct Fit {
        double top, growth;
    };
    auto fit = [&](double Xa, double Xb) {
        const double top = (Xb - Xa) / (Tb - Ta), low = Xa / Ta;
        return Fit{top, std::pow(top / low, 1.0 / (b.max_n - a.max_n))};
    };
    const Fit prove = fit(a.prove_cpu, b.prove_cpu), verify = fit(a.verify_cpu, b.verify_cpu), bytes = fit(a.bytes, b.bytes);
    auto predict = [&](double Xb, const Fit& f) {
        double x = Xb;
        for (int n = b.max_n + 1; n <= o.max_n; ++n) x += static_cast<double>(a000109(n)) * f.top * std::pow(f.growth, n - b.max_n);
        return x;
    };
    const double prove_cpu = predict(b.prove_cpu, prove), verify_cpu = predict(b.verify_cpu, verify), stream = predict(b.bytes, bytes);
    const double types = types_up_to(o.max_n);
    // Memory. A bucket verifier: the hashes it reserves plus what the
    // measured bucket held besides them.
    double hashes_b = 0, hashes = 0;
    for (int n = 4; n <= b.max_n; ++n) hashes_b += bucket_hashes(n, b.buckets);
    for (int n = 4; n <= o.max_n; ++n) hashes += bucket_hashes(n, o.buckets);
    const double verify_peak = std::max(0.0, b.verify_peak - 8 * hashes_b) + 8 * hashes;
    // A prove part: per thread, a frame being filled per bucket (the frames
    // go to the chunk files as they are made; the rest does not grow with N).
    auto buffers = [](int m, int threads) { return threads * static_cast<double>(m) * static_cast<double>(frame_bytes(m)); };
    const double prove_peak = std::max(0.0, b.prove_peak - buffers(b.buckets, b.threads)) + buffers(o.buckets, o.threads);
    auto stage = [&](const char* name, double cpu, int processes, double peak, double io) {
        return nlohmann::json{{"stage", name}, {"cpu_hours", cpu / 3600}, {"wall_hours", cpu / 3600 / o.cores}, {"processes", processes},
                              {"peak_memory_bytes", peak}, {"bytes", io}};
    };
    nlohmann::json j;
    j["max_vertices"] = o.max_n, j["types"] = types, j["buckets"] = o.buckets, j["parts"] = o.parts, j["chunks"] = K, j["cores"] = o.cores;
    j["growth"] = {{"prove", prove.growth}, {"verify", verify.growth}, {"bytes", bytes.growth}};
    j["stages"] = nlohmann::json::array({stage("prove", prove_cpu, o.parts, prove_peak, stream),
                                         stage("verify", verify_cpu, o.buckets, verify_peak, stream),
                                         stage("join", 0, 1, 0, 0)});
    j["stream"] = {{"bytes", stream}, {"bytes_per_type", stream / types}, {"bytes_per_part", stream / o.parts},
                   {"bytes_per_bucket_file", stream / o.parts / o.buckets}};
    j["measured"] = {a.folder, b.folder};
    return j;
}

}  // namespace hexnode
