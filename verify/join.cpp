#include "join.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "counts.h"

namespace verify {

namespace {

std::string S(long x) { return std::to_string(x); }

/// The fields a bucket report must have, read with their types checked.
struct BucketReport {
    bool verified = false;
    int bucket = -1, buckets = 0, max_n = 0, chunks = 0;
    std::string run_id, database_sha256;
    long types = 0, leaves = 0, splits = 0, database = 0, collisions = 0, peak_memory = 0, failure_count = 0, bytes = 0;
    double cpu_seconds = 0;
    std::map<int, long> per_n;
};

BucketReport read_report(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("--join: cannot open " + path);
    nlohmann::json j;
    try {
        in >> j;
    } catch (const std::exception& e) {
        throw std::runtime_error("--join: " + path + " is not JSON: " + e.what());
    }
    BucketReport r;
    try {
        if (!j.contains("bucket") || j.at("bucket").get<int>() < 0)
            throw std::runtime_error("not the report of one bucket (hexnode-verify --theorem ... --bucket b/m --json)");
        r.verified = j.at("verified").get<bool>();
        r.bucket = j.at("bucket").get<int>(), r.buckets = j.at("buckets").get<int>();
        r.max_n = j.at("max_vertices").get<int>(), r.chunks = j.at("chunks").get<int>();
        r.run_id = j.at("run_id").get<std::string>(), r.database_sha256 = j.at("database").at("sha256").get<std::string>();
        r.types = j.at("types").get<long>(), r.leaves = j.at("leaves").get<long>(), r.splits = j.at("splits").get<long>();
        r.database = j.at("database_records").get<long>(), r.collisions = j.at("collisions_resolved").get<long>();
        r.cpu_seconds = j.at("cpu_seconds").get<double>(), r.peak_memory = j.at("peak_memory_bytes").get<long>();
        r.failure_count = j.at("failure_count").get<long>(), r.bytes = j.at("compressed_bytes").get<long>();
        for (const auto& e : j.at("per_n")) {
            const int n = e.at("n").get<int>();
            if (n < 4 || n > 20 || !r.per_n.emplace(n, e.at("types").get<long>()).second) throw std::runtime_error("per_n lists n = " + S(n) + " wrongly");
        }
    } catch (const std::exception& e) {
        throw std::runtime_error("--join: " + path + ": " + e.what());
    }
    if (r.buckets < 1 || r.bucket >= r.buckets || r.max_n < 4 || r.max_n > 20)
        throw std::runtime_error("--join: " + path + ": bucket " + S(r.bucket) + " of " + S(r.buckets) + ", N = " + S(r.max_n) + " out of range");
    return r;
}

}  // namespace

JoinReport join_bucket_reports(const std::vector<std::string>& paths) {
    JoinReport out;
    if (paths.empty()) throw std::runtime_error("--join: no reports given");
    auto fail = [&](const std::string& s) { out.failures.push_back(s); };
    std::map<int, std::string> seen;  // bucket -> report
    for (size_t i = 0; i < paths.size(); ++i) {
        const BucketReport r = read_report(paths[i]);
        const std::string& p = paths[i];
        if (i == 0) {
            out.max_n = r.max_n, out.buckets = r.buckets, out.chunks = r.chunks, out.run_id = r.run_id, out.database_sha256 = r.database_sha256;
            out.per_n.assign(r.max_n + 1, 0);
        } else if (r.run_id != out.run_id) {
            fail(p + ": bucket " + S(r.bucket) + " was verified against prove run " + r.run_id + ", the first report's is run " + out.run_id);
            continue;
        } else if (r.max_n != out.max_n || r.buckets != out.buckets || r.chunks != out.chunks) {
            fail(p + ": N, K, m = " + S(r.max_n) + ", " + S(r.chunks) + ", " + S(r.buckets) + " differ from the first report's " + S(out.max_n) +
                 ", " + S(out.chunks) + ", " + S(out.buckets));
            continue;
        } else if (r.database_sha256 != out.database_sha256) {
            fail(p + ": bucket " + S(r.bucket) + " was checked against another database (SHA-256 " + r.database_sha256 + ", the first report's " +
                 out.database_sha256 + ")");
        }
        if (!r.verified || r.failure_count != 0) fail(p + ": bucket " + S(r.bucket) + " was not verified (" + S(r.failure_count) + " failures)");
        if (!seen.emplace(r.bucket, p).second) {
            fail(p + ": bucket " + S(r.bucket) + " occurs twice (also " + seen[r.bucket] + ")");
            continue;
        }
        for (auto [n, c] : r.per_n) {
            if (n > out.max_n) fail(p + ": types with n = " + S(n) + " > N = " + S(out.max_n));
            else out.per_n[n] += c;
        }
        out.types += r.types, out.leaves += r.leaves, out.splits += r.splits, out.database += r.database, out.collisions += r.collisions;
        out.cpu_seconds += r.cpu_seconds, out.compressed_bytes += r.bytes;
        out.peak_memory_bytes = std::max(out.peak_memory_bytes, r.peak_memory);
    }
    long missing = 0;
    for (int b = 0; b < out.buckets; ++b)
        if (!seen.count(b) && ++missing <= 10) fail("bucket " + S(b) + " of " + S(out.buckets) + " is missing");
    if (missing > 10) fail(S(missing - 10) + " more of the " + S(out.buckets) + " buckets are missing");
    for (int n = 4; n <= out.max_n; ++n)
        if (out.per_n[n] != a000109(n))
            fail("n = " + S(n) + ": the buckets hold " + S(out.per_n[n]) + " types, but there are " + S(a000109(n)) + " (OEIS A000109)");
    return out;
}

}  // namespace verify
