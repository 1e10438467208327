# options.sh: the command line shared by prove-slurm.sh and prove-parallel.sh
# (sourced, not run). Sets N, P (parts), B (buckets, default 8), memory (the
# verifier's bound per bucket in MB, default none), out (absolute, created),
# cpus, jobs, db, chunks (K = max(64, P), and at least 1024 for N >= 18 so
# that a chunk's share of the stream stays a few MB), the run id (kept in
# OUT/run-id, so that a rerun in the same folder resumes the same run),
# hexnode and verify, and leaves the options after -- in the array `engine`
# for sbatch or parallel, and exports them as HEXNODE_* for the commands the
# engine runs. The caller sets `usage_line`, `cpus` and `jobs` (their
# defaults) before sourcing.
here=$(cd "$(dirname "$0")/../.." && pwd)
N= P= B=8 memory= out= db="$here/results/certificates-n12.sqlite"
hexnode="$here/build/hexnode" verify="$here/build/hexnode-verify"
usage() { echo "usage: $0 $usage_line${1:+ ($1)}" >&2; exit 2; }
while [ $# -gt 0 ]; do
    case "$1" in
        -N | -p | -b | -m | -o | -c | -j | --db) [ $# -ge 2 ] && [ -n "$2" ] || usage "$1 needs a value" ;;
    esac
    case "$1" in
        -N) N=$2; shift 2 ;;
        -p) P=$2; shift 2 ;;
        -b) B=$2; shift 2 ;;
        -m) memory=$2; shift 2 ;;
        -o) out=$2; shift 2 ;;
        -c) cpus=$2; shift 2 ;;
        -j) [ -n "$jobs" ] || usage "-j is not an option here"; jobs=$2; shift 2 ;;
        --db) db=$2; shift 2 ;;
        --) shift; break ;;
        *) usage "unknown argument $1" ;;
    esac
done
engine=("$@")
[ -n "$N" ] && [ -n "$P" ] && [ -n "$out" ] || usage "-N, -p and -o are required"
[[ "$N" =~ ^[0-9]+$ && "$P" =~ ^[0-9]+$ && "$B" =~ ^[0-9]+$ && "${memory:-1}" =~ ^[0-9]+$ && "$cpus" =~ ^[0-9]+$ && "${jobs:-1}" =~ ^[0-9]+$ ]] ||
    usage "-N, -p, -b, -m, -c and -j take whole numbers"
[ "$P" -ge 1 ] && [ "$P" -le 10000 ] || usage "-p $P is outside 1..10000"
[ "$B" -ge 1 ] && [ "$B" -le 4096 ] || usage "-b $B is outside 1..4096"
[ "$cpus" -ge 1 ] || usage "-c $cpus: a part needs at least one thread"
[ "${jobs:-1}" -ge 1 ] || usage "-j $jobs: at least one job at a time"
chunks=$(( P > 64 ? P : 64 ))
[ "$N" -ge 18 ] && [ "$chunks" -lt 1024 ] && chunks=1024
mkdir -p -- "$out"
out=$(cd -- "$out" && pwd)
# One run id per folder: a rerun resumes the same run (the parts'
# checkpoints hold it too, and refuse another).
[ -s "$out/run-id" ] || od -An -N8 -tx8 /dev/urandom | tr -d ' \n' > "$out/run-id"
run_id=$(cat "$out/run-id")
# A verdict from an earlier run in this folder must not outlive a failure of
# this one: the reports are removed before anything runs.
rm -f -- "$out/verify.json" "$out/prove.json" "$out/prove.txt"
# The paths travel as environment variables, never inside a command string
# (a quote, $(...) or {} in a path must not become shell code or a GNU
# parallel replacement string).
export HEXNODE_BIN="$hexnode" HEXNODE_VERIFY="$verify" HEXNODE_DB="$db" HEXNODE_OUT="$out" HEXNODE_N="$N" HEXNODE_P="$P" \
    HEXNODE_B="$B" HEXNODE_MEMORY="$memory" HEXNODE_RUN="$run_id" HEXNODE_CHUNKS="$chunks" HEXNODE_CPUS="$cpus"
