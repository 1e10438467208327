#!/usr/bin/env bash
# prove-slurm.sh: the theorem run on a Slurm cluster. Submits a job array of
# M parts (each `hexnode prove --part i/M` with its checkpoint and its part
# of the certificate stream), then a merge-and-verify job that starts only
# when every part succeeded (--dependency=afterok): `prove --merge` of the
# part reports and `hexnode-verify --theorem` of all stream parts.
#
#   enumerate/cluster/prove-slurm.sh -N 17 -M 16 -o /shared/run17 [-c 2] [--db DB] [-- sbatch options...]
#
# -o must be a folder every node sees (the parts write there). A part that
# is preempted or requeued resumes from its checkpoint. Prints the two job
# ids; the verdict ends up in OUT/verify.json (hexnode-verify --theorem
# --json; the merge job fails unless verified), the merged report in
# OUT/prove.json.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
N= M= out= cpus=2 db="$here/results/certificates-n12.sqlite"
hexnode="$here/build/hexnode" verify="$here/build/hexnode-verify"
usage() { echo "usage: $0 -N max_vertices -M parts -o shared_folder [-c cpus_per_part] [--db DB] [-- sbatch options]" >&2; exit 2; }
while [ $# -gt 0 ]; do
    case "$1" in
        -N) N=$2; shift 2 ;;
        -M) M=$2; shift 2 ;;
        -o) out=$2; shift 2 ;;
        -c) cpus=$2; shift 2 ;;
        --db) db=$2; shift 2 ;;
        --) shift; break ;;
        *) usage ;;
    esac
done
[ -n "$N" ] && [ -n "$M" ] && [ -n "$out" ] || usage
[[ "$N" =~ ^[0-9]+$ && "$M" =~ ^[0-9]+$ && "$cpus" =~ ^[0-9]+$ && "$M" -ge 1 && "$M" -le 10000 ]] || usage
chunks=$(( M > 64 ? M : 64 ))
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)
array=$(sbatch --parsable --job-name="prove$N" --array="1-$M" --cpus-per-task="$cpus" \
    --output="$out/logs/part-%a.out" --error="$out/logs/part-%a.err" "$@" \
    --wrap="'$hexnode' prove -N $N --chunks $chunks --part \$SLURM_ARRAY_TASK_ID/$M --threads $cpus --db '$db' \
            --checkpoint '$out/part-'\$SLURM_ARRAY_TASK_ID'.ck' --certificates '$out/theorem-'\$SLURM_ARRAY_TASK_ID'.zst' \
            -o '$out/part-'\$SLURM_ARRAY_TASK_ID'.json'")
array=${array%%;*}
parts=$(for i in $(seq 1 "$M"); do printf " '%s/part-%d.json'" "$out" "$i"; done)
streams=$(for i in $(seq 1 "$M"); do printf " --theorem '%s/theorem-%d.zst'" "$out" "$i"; done)
merge=$(sbatch --parsable --job-name="verify$N" --dependency="afterok:$array" --cpus-per-task="$cpus" \
    --output="$out/logs/merge.out" --error="$out/logs/merge.err" "$@" \
    --wrap="'$hexnode' prove --merge $parts -o '$out/prove.json' > '$out/prove.txt' && \
            '$verify' $streams --db '$db' --threads $cpus --json > '$out/verify.json'")
merge=${merge%%;*}
echo "parts: job array $array ($M parts, $cpus CPUs each); merge and verify: job $merge (after every part succeeded)"
echo "results: $out/prove.json, $out/verify.json"
