// The theorem run on a cluster, for real: enumerate/cluster/prove-slurm.sh
// on a single-node Slurm started here (slurmctld, slurmd and munged in the
// foreground under this test's own configuration), and
// enumerate/cluster/prove-parallel.sh with GNU parallel. Each runs n <= 14
// in 4 prove parts and 8 buckets (map: the parts; reduce: each bucket
// verified alone; then the join); the merged report must equal a single
// run's, every bucket must be verified, and the join must give the theorem
// with a single run's counts. Where a tool or daemon is missing,
// the test says "[skipped] <reason>".
#include <catch2/catch.hpp>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "fixtures.h"
#include "prover.h"

using namespace hexnode;

namespace {

const std::string source = HEXNODE_SOURCE_DIR;

bool have(const std::string& tool) {
    std::string out;
    return fixtures::run("command -v " + tool + " > /dev/null 2>&1 || test -x /usr/sbin/" + tool, out) == 0;
}

nlohmann::json read_json(const std::string& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

/// The merged report and the verdict against a single run of n <= 14.
void check_run(const std::string& dir) {
    ProveOptions o;
    o.max_n = 14;
    o.threads = 2;
    const auto single = prove(o);
    const auto merged = read_json(dir + "/prove.json");
    REQUIRE(merged["rows"].size() == single["rows"].size());
    for (size_t i = 0; i < single["rows"].size(); ++i)
        for (const char* f : {"n", "total", "leaf", "base", "prop1", "shrinking", "exceptions", "unresolved", "prop1_no_path"})
            CHECK(merged["rows"][i][f] == single["rows"][i][f]);
    CHECK(merged["exceptions"].size() == 1);
    CHECK(merged["theorem_holds"] == true);
    const auto v = read_json(dir + "/verify.json");
    CHECK(v["verified"] == true);
    CHECK(v["theorem_up_to"] == 14);
    CHECK(v["types"] == 398438);  // OEIS A000109, n = 4..14
    CHECK(v["chunks"] == 64);
    CHECK(v["buckets"] == 8);
    CHECK(v["run_id"] == merged["run_id"]);
    for (size_t i = 0; i < single["rows"].size(); ++i) CHECK(v["per_n"][i]["types"] == single["rows"][i]["total"]);
    long types = 0;
    for (int b = 0; b < 8; ++b) {
        const auto r = read_json(dir + "/bucket-" + std::to_string(b) + ".json");
        CHECK(r["verified"] == true);
        CHECK(r["bucket"] == b);
        CHECK(r["files"].size() == 4);  // one per part
        types += r["types"].get<long>();
    }
    CHECK(types == 398438);
}

/// A single-node Slurm under dir: munged, slurmctld and slurmd, stopped by
/// the destructor. ok() says whether the node came up; why() says why not.
class LocalSlurm {
public:
    explicit LocalSlurm(const std::string& dir) : dir_(dir) {
        std::string out;
        fixtures::run("hostname -s", out);
        const std::string host = out.substr(0, out.find('\n'));
        fixtures::run("id -un", out);
        const std::string user = out.substr(0, out.find('\n'));
        const int port = 20000 + static_cast<int>(getpid() % 20000) * 2;
        std::filesystem::create_directories(dir + "/state");
        std::filesystem::create_directories(dir + "/spool");
        std::ofstream(dir + "/slurm.conf") << "ClusterName=hexnodetest\nSlurmctldHost=" << host << "\nSlurmUser=" << user
                                           << "\nSlurmdUser=" << user << "\nAuthType=auth/munge\nAuthInfo=socket=" << dir
                                           << "/munge.sock\nCredType=cred/munge\nStateSaveLocation=" << dir << "/state\nSlurmdSpoolDir=" << dir
                                           << "/spool\nSlurmctldPidFile=" << dir << "/slurmctld.pid\nSlurmdPidFile=" << dir
                                           << "/slurmd.pid\nSlurmctldPort=" << port << "\nSlurmdPort=" << port + 1
                                           << "\nProctrackType=proctrack/pgid\nTaskPlugin=task/none\nSchedulerType=sched/builtin\n"
                                              "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\nReturnToService=2\nMpiDefault=none\n"
                                              "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
                                              "SlurmctldLogFile="
                                           << dir << "/slurmctld.log\nSlurmdLogFile=" << dir << "/slurmd.log\nNodeName=" << host
                                           << " CPUs=2 State=UNKNOWN\nPartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
        env_ = "SLURM_CONF='" + dir + "/slurm.conf' ";
        if (fixtures::run("dd if=/dev/urandom of='" + dir + "/munge.key' bs=128 count=1 2>/dev/null && chmod 600 '" + dir +
                              "/munge.key' && PATH=$PATH:/usr/sbin munged --force --socket='" + dir + "/munge.sock' --key-file='" + dir +
                              "/munge.key' --pid-file='" + dir + "/munged.pid' --log-file='" + dir + "/munged.log' --seed-file='" + dir +
                              "/munged.seed' 2>&1",
                          out) != 0) {
            why_ = "munged did not start: " + out;
            return;
        }
        fixtures::run("(" + env_ + "/usr/sbin/slurmctld -D -i > '" + dir + "/slurmctld.out' 2>&1 &); (" + env_ + "/usr/sbin/slurmd -D -N " +
                          host + " > '" + dir + "/slurmd.out' 2>&1 &)",
                      out);
        started_ = true;
        for (int i = 0; i < 60; ++i) {
            if (fixtures::run(env_ + "sinfo -h -o %t 2>/dev/null", out) == 0 && out.find("idle") != std::string::npos) {
                ok_ = true;
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
        }
        fixtures::run("tail -3 '" + dir + "/slurmctld.log' '" + dir + "/slurmd.log' '" + dir + "/slurmd.out' 2>&1", out);
        why_ = "the Slurm node did not become idle within 30 s: " + out;
    }
    ~LocalSlurm() {
        std::string out;
        if (started_) fixtures::run(env_ + "scontrol shutdown > /dev/null 2>&1; sleep 1", out);
        fixtures::run("kill $(cat '" + dir_ + "/munged.pid' 2>/dev/null) 2>/dev/null; kill $(cat '" + dir_ + "/slurmd.pid' '" + dir_ +
                          "/slurmctld.pid' 2>/dev/null) 2>/dev/null; true",
                      out);
    }
    bool ok() const { return ok_; }
    const std::string& why() const { return why_; }
    const std::string& env() const { return env_; }

private:
    std::string dir_, env_, why_;
    bool ok_ = false, started_ = false;
};

}  // namespace

TEST_CASE("cluster: GNU parallel runs the theorem in 4 parts and 8 buckets, merged and joined as one run (n <= 14)", "[cluster]") {
    if (!have("parallel")) return fixtures::skip("GNU parallel is not installed (Debian package parallel)");
    const std::string dir = fixtures::temp_dir();
    std::string out;
    INFO(out);
    REQUIRE(fixtures::run("cd '" + source + "' && bash enumerate/cluster/prove-parallel.sh -N 14 -p 4 -b 8 -j 2 -o '" + dir + "/run' 2>&1", out) == 0);
    CHECK(out.find("\"verified\": true, \"theorem_up_to\": 14, \"types\": 398438") != std::string::npos);
    check_run(dir + "/run");
    std::filesystem::remove_all(dir);
}

TEST_CASE("cluster: Slurm job arrays run the theorem in 4 parts and 8 buckets, then a dependent join (n <= 14)", "[cluster]") {
    for (const char* tool : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo", "scontrol"})
        if (!have(tool)) return fixtures::skip(std::string(tool) + " is not installed (Debian packages slurm-wlm and munge)");
    const std::string dir = fixtures::temp_dir();
    {
        LocalSlurm slurm(dir + "/slurm");
        if (!slurm.ok()) return fixtures::skip(slurm.why());
        std::string out;
        // A % in the folder is the folder's (sbatch reads %a, %j ... in
        // --output as replacement symbols), and a space and $ are plain.
        REQUIRE(fixtures::run("cd '" + source + "' && " + slurm.env() + "bash enumerate/cluster/prove-slurm.sh -N 14 -p 4 -b 8 -c 1 -o '" + dir +
                                  "/run 100%j $x' 2>&1",
                              out) == 0);
        INFO(out);
        CHECK(out.find("parts: job array ") == 0);
        // Wait for the merge job (it ends the run) to leave the queue.
        bool done = false;
        for (int i = 0; i < 600 && !done; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            done = fixtures::run(slurm.env() + "squeue -h 2>/dev/null | grep -q .", out) != 0;
        }
        REQUIRE(done);
    }
    const std::string run = dir + "/run 100%j $x";
    check_run(run);
    for (const char* log : {"/logs/part-1.out", "/logs/part-4.err", "/logs/bucket-0.out", "/logs/bucket-7.err", "/logs/merge.out"})
        CHECK(std::filesystem::exists(run + log));
    std::filesystem::remove_all(dir);
}

TEST_CASE("cluster: hostile paths run no command and a failed rerun leaves no success verdict", "[cluster][errors]") {
    // Issue 40: -o "x'; touch PWNED; echo '" ran the touch, and {} in a path
    // became a GNU parallel replacement string; a rerun whose parts failed
    // left the earlier run's verify.json saying "verified": true.
    if (!have("parallel")) return fixtures::skip("GNU parallel is not installed (Debian package parallel)");
    const std::string dir = fixtures::temp_dir();
    std::string out;
    // Written to a file, so that the test's own shell quoting plays no part.
    const std::string hostile = dir + "/a b'; touch PWNED; echo '{} $(touch PWNED2) x";
    {
        std::ofstream f(dir + "/path.txt");
        f << hostile;
    }
    const std::string script = "cd '" + dir + "' && bash '" + source + "/enumerate/cluster/prove-parallel.sh' -N 11 -p 2 -j 2 -o \"$(cat path.txt)\"";
    REQUIRE(fixtures::run(script + " 2>&1", out) == 0);
    INFO(out);
    CHECK(out.find("\"verified\": true, \"theorem_up_to\": 11") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/PWNED"));
    CHECK_FALSE(std::filesystem::exists(dir + "/PWNED2"));
    CHECK(std::filesystem::exists(hostile + "/verify.json"));
    CHECK(std::filesystem::exists(hostile + "/part-2.json"));
    // The same folder again, every part failing (a database that does not
    // exist): exit non-zero, and no report of the earlier run is left.
    CHECK(fixtures::run(script + " --db '" + dir + "/none.sqlite' 2>&1", out) != 0);
    CHECK_FALSE(std::filesystem::exists(hostile + "/verify.json"));
    CHECK_FALSE(std::filesystem::exists(hostile + "/prove.json"));
    // Refused up front: no jobs, no threads, an option without its value.
    for (const std::string bad : {" -j 0", " -c 0", " -o"}) {
        CHECK(fixtures::run("bash '" + source + "/enumerate/cluster/prove-parallel.sh' -N 11 -p 2 -o '" + dir + "/r'" + bad + " 2>&1", out) == 2);
        CHECK(out.find("usage: ") != std::string::npos);
    }
    std::filesystem::remove_all(dir);
}
