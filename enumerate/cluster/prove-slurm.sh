#!/usr/bin/env bash
# prove-slurm.sh: the theorem run on a Slurm cluster, in three stages, each
# starting only when the one before succeeded (--dependency=afterok): a job
# array of P prove parts (prove-part.sh: `hexnode prove --part i/P` with its
# checkpoint, its records in B bucket files), a job array of B bucket
# verifications (verify-bucket.sh: `hexnode-verify --bucket b/B` over every
# part's file of bucket b), and the join (merge-verify.sh: `prove --merge`
# of the part reports, `hexnode-verify --join` of the bucket reports).
#
#   enumerate/cluster/prove-slurm.sh -N 17 -p 16 -o /shared/run17 [-b 8] [-m MB] [-c 2] [--db DB] [-- sbatch options...]
#
# -o must be a folder every node sees (the parts write there). A part that
# is preempted or requeued resumes from its checkpoint, a bucket from its
# report. Prints the three job ids; the verdict ends up in OUT/verify.json
# (hexnode-verify --join --json; the join job fails unless verified), the
# merged report in OUT/prove.json, each bucket's in OUT/bucket-<b>.json.
set -euo pipefail
usage_line="-N max_vertices -p parts -o shared_folder [-b buckets] [-m MB] [-c cpus_per_part] [--db DB] [-- sbatch options]"
cpus=2 jobs=
. "$(dirname "$0")/options.sh"
mkdir -p "$out/logs"
export HEXNODE_CLUSTER="$here/enumerate/cluster"
# The jobs' commands are fixed strings (run by /bin/sh) that read the paths
# from the environment (sbatch passes the submitting environment,
# --export=ALL); nothing from a path is parsed as shell code.
# sbatch reads % in --output and --error as a replacement symbol (%a the
# array index, %j the job id ...): a % of the folder's own is written %%.
pct=%
logs=${out//"$pct"/%%}/logs
parts=$(sbatch --parsable --job-name="prove$N" --array="1-$P" --cpus-per-task="$cpus" \
    --output="$logs/part-%a.out" --error="$logs/part-%a.err" "${engine[@]}" \
    --wrap='exec bash "$HEXNODE_CLUSTER/prove-part.sh" "$SLURM_ARRAY_TASK_ID"')
parts=${parts%%;*}
buckets=$(sbatch --parsable --job-name="verify$N" --dependency="afterok:$parts" --array="0-$((B - 1))" --cpus-per-task="$cpus" \
    --output="$logs/bucket-%a.out" --error="$logs/bucket-%a.err" "${engine[@]}" \
    --wrap='exec bash "$HEXNODE_CLUSTER/verify-bucket.sh" "$SLURM_ARRAY_TASK_ID"')
buckets=${buckets%%;*}
join=$(sbatch --parsable --job-name="join$N" --dependency="afterok:$buckets" --cpus-per-task=1 \
    --output="$logs/merge.out" --error="$logs/merge.err" "${engine[@]}" \
    --wrap='exec bash "$HEXNODE_CLUSTER/merge-verify.sh"')
join=${join%%;*}
echo "parts: job array $parts ($P parts, $cpus CPUs each); buckets: job array $buckets ($B buckets, after every part succeeded); join: job $join (after every bucket was verified)"
echo "results: $out/prove.json, $out/verify.json"
