// cost_estimate: the pipeline's cost at N, fitted from two measured runs
// whose costs per layer are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cost_estimate.h"
#include "error.h"
#include "fixtures.h"

using namespace hexnode;

namespace {

/// A measured run's folder: prove.json and verify.json with these figures.
std::string measured(const std::string& dir, int N, long types, double prove_cpu, double verify_cpu, double bytes, double verify_peak) {
    const std::string f = dir + "/n" + std::to_string(N);
    std::filesystem::create_directories(f);
    std::ofstream(f + "/prove.json") << nlohmann::json{{"max_vertices", N}, {"chunks", 64}, {"threads", 1}, {"cpu_seconds", prove_cpu},
                                                       {"peak_memory_bytes", 30e6}}.dump();
    std::ofstream(f + "/verify.json") << nlohmann::json{{"verified", true}, {"theorem_up_to", N}, {"buckets", 4}, {"types", types},
                                                        {"cpu_seconds", verify_cpu}, {"peak_memory_bytes", verify_peak},
                                                        {"compressed_bytes", bytes}}.dump();
    return f;
}

}  // namespace

TEST_CASE("cost_estimate: layers whose cost per type doubles with n give growth 2 and the exact sums", "[cost_estimate]") {
    const std::string dir = fixtures::temp_dir();
    // n = 4, 5, 6 (1 + 1 + 2 types) cost 1 s a type; n = 7 (5 types) 2 s a
    // type; then 4 s at n = 8 (14 types): 4 + 10 + 56 = 70 s up to 8.
    // The verifier: 3 times that; the bytes: 100 a type, growing by 1.5.
    // Its peak at N = 7: 1 MB besides the hashes it reserves per bucket.
    double reserved7 = 0;
    for (long a : {1L, 1L, 2L, 5L}) reserved7 += std::min(static_cast<double>(a), a / 4.0 + 8 * std::sqrt(a / 4.0) + 64);
    const auto a = read_measured_run(measured(dir, 6, 4, 4, 12, 400, 5e6));
    const auto b = read_measured_run(measured(dir, 7, 9, 14, 42, 400 + 5 * 150, 1e6 + 8 * reserved7));
    EstimateOptions o;
    o.max_n = 8, o.buckets = 4, o.cores = 2;
    const auto j = estimate_theorem_cost(b, a, o);  // either order
    CHECK(j["types"] == 23);
    CHECK(j["growth"]["prove"].get<double>() == Approx(2));
    CHECK(j["growth"]["verify"].get<double>() == Approx(2));
    CHECK(j["growth"]["bytes"].get<double>() == Approx(1.5));
    CHECK(j["stages"][0]["cpu_hours"].get<double>() == Approx(70.0 / 3600));
    CHECK(j["stages"][0]["wall_hours"].get<double>() == Approx(35.0 / 3600));
    CHECK(j["stages"][1]["cpu_hours"].get<double>() == Approx(210.0 / 3600));
    CHECK(j["stream"]["bytes"].get<double>() == Approx(400 + 750 + 14 * 225));
    double reserved8 = reserved7 + std::min(14.0, 14 / 4.0 + 8 * std::sqrt(14 / 4.0) + 64);
    CHECK(j["stages"][1]["peak_memory_bytes"].get<double>() == Approx(1e6 + 8 * reserved8));
    CHECK(j["stages"][0]["peak_memory_bytes"].get<double>() == Approx(30e6));  // the same frames: the measured peak
    CHECK(j["chunks"] == 64);  // as the scripts choose: max(64, parts), and 1024 from N = 18
    o.max_n = 18;
    CHECK(estimate_theorem_cost(a, b, o)["chunks"] == 1024);

    CHECK_THROWS_WITH(estimate_theorem_cost(a, a, o), Catch::Contains("two measured runs of different N"));
    o.max_n = 6;
    CHECK_THROWS_AS(estimate_theorem_cost(a, b, o), InputError);
    std::filesystem::remove(dir + "/n7/verify.json");
    CHECK_THROWS_WITH(read_measured_run(dir + "/n7"), Catch::Contains("n7/verify.json"));
    std::filesystem::remove_all(dir);
}
