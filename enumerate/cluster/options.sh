# options.sh: the command line shared by prove-slurm.sh and prove-parallel.sh
# (sourced, not run). Sets N, P (parts), out (absolute, created), cpus, jobs,
# db, chunks (K = max(64, P)), hexnode and verify, and leaves the options
# after -- in the array `engine` for sbatch or parallel. The caller sets
# `usage_line`, `cpus` and `jobs` (their defaults) before sourcing.
here=$(cd "$(dirname "$0")/../.." && pwd)
N= P= out= db="$here/results/certificates-n12.sqlite"
hexnode="$here/build/hexnode" verify="$here/build/hexnode-verify"
usage() { echo "usage: $0 $usage_line" >&2; exit 2; }
while [ $# -gt 0 ]; do
    case "$1" in
        -N) N=$2; shift 2 ;;
        -p) P=$2; shift 2 ;;
        -o) out=$2; shift 2 ;;
        -c) cpus=$2; shift 2 ;;
        -j) [ -n "$jobs" ] || usage; jobs=$2; shift 2 ;;
        --db) db=$2; shift 2 ;;
        --) shift; break ;;
        *) usage ;;
    esac
done
engine=("$@")
[ -n "$N" ] && [ -n "$P" ] && [ -n "$out" ] || usage
[[ "$N" =~ ^[0-9]+$ && "$P" =~ ^[0-9]+$ && "$cpus" =~ ^[0-9]+$ && "${jobs:-1}" =~ ^[0-9]+$ && "$P" -ge 1 && "$P" -le 10000 ]] || usage
chunks=$(( P > 64 ? P : 64 ))
mkdir -p "$out"
out=$(cd "$out" && pwd)
