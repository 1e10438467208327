#!/usr/bin/env bash
# prove-slurm.sh: the theorem run on a Slurm cluster. Submits a job array of
# P parts (each `hexnode prove --part i/P` with its checkpoint and its part
# of the certificate stream), then a merge-and-verify job that starts only
# when every part succeeded (--dependency=afterok): `prove --merge` of the
# part reports and `hexnode-verify --theorem` of all stream parts.
#
#   enumerate/cluster/prove-slurm.sh -N 17 -p 16 -o /shared/run17 [-c 2] [--db DB] [-- sbatch options...]
#
# -o must be a folder every node sees (the parts write there). A part that
# is preempted or requeued resumes from its checkpoint. Prints the two job
# ids; the verdict ends up in OUT/verify.json (hexnode-verify --theorem
# --json; the merge job fails unless verified), the merged report in
# OUT/prove.json.
set -euo pipefail
usage_line="-N max_vertices -p parts -o shared_folder [-c cpus_per_part] [--db DB] [-- sbatch options]"
cpus=2 jobs=
. "$(dirname "$0")/options.sh"
mkdir -p "$out/logs"
export HEXNODE_HERE="$here"
# The jobs' commands are fixed strings (run by /bin/sh) that read the paths
# from the environment (sbatch passes the submitting environment,
# --export=ALL); nothing from a path is parsed as shell code. The merge and
# verification is merge-verify.sh.
# sbatch reads % in --output and --error as a replacement symbol (%a the
# array index, %j the job id ...): a % of the folder's own is written %%.
pct=%
logs=${out//"$pct"/%%}/logs
array=$(sbatch --parsable --job-name="prove$N" --array="1-$P" --cpus-per-task="$cpus" \
    --output="$logs/part-%a.out" --error="$logs/part-%a.err" "${engine[@]}" \
    --wrap='"$HEXNODE_BIN" prove -N "$HEXNODE_N" --chunks "$HEXNODE_CHUNKS" --part "$SLURM_ARRAY_TASK_ID/$HEXNODE_P" --threads "$HEXNODE_CPUS" --db "$HEXNODE_DB" --checkpoint "$HEXNODE_OUT/part-$SLURM_ARRAY_TASK_ID.ck" --certificates "$HEXNODE_OUT/theorem-$SLURM_ARRAY_TASK_ID.zst" -o "$HEXNODE_OUT/part-$SLURM_ARRAY_TASK_ID.json"')
array=${array%%;*}
merge=$(sbatch --parsable --job-name="verify$N" --dependency="afterok:$array" --cpus-per-task="$cpus" \
    --output="$logs/merge.out" --error="$logs/merge.err" "${engine[@]}" \
    --wrap='exec bash "$HEXNODE_HERE/enumerate/cluster/merge-verify.sh"')
merge=${merge%%;*}
echo "parts: job array $array ($P parts, $cpus CPUs each); merge and verify: job $merge (after every part succeeded)"
echo "results: $out/prove.json, $out/verify.json"
