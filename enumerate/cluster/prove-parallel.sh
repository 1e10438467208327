#!/usr/bin/env bash
# prove-parallel.sh: the theorem run on workstations with GNU parallel, in
# three stages: P prove parts (prove-part.sh: `hexnode prove --part i/P`,
# each with its checkpoint, its records in B bucket files), J at a time;
# then the B buckets, each verified alone (verify-bucket.sh:
# `hexnode-verify --bucket b/B` over every part's file of bucket b), J at a
# time; then the join (merge-verify.sh: `prove --merge` of the part
# reports, `hexnode-verify --join` of the bucket reports).
#
#   enumerate/cluster/prove-parallel.sh -N 17 -p 8 -o /tmp/run17 [-b 8] [-m MB] [-j 2] [-c 1] [--db DB] [-- parallel options...]
#
# The verdict: OUT/verify.json (hexnode-verify --join --json), and the exit
# code (0 only when verified); the merged report: OUT/prove.json; each
# bucket's report (SHA-256 of its files, CPU seconds, peak memory):
# OUT/bucket-<b>.json. -m bounds each bucket's verifier (MB).
#
# Over ssh, pass GNU parallel's own options after --, for example
#   -- --sshlogin 4/alice@box1,4/alice@box2
# the repository and -o must then be at the same path on every machine
# (a shared folder). An interrupted run resumes: run the same command again
# (each part skips the chunks in its checkpoint, each bucket a report newer
# than its files).
set -euo pipefail
usage_line="-N max_vertices -p parts -o folder [-b buckets] [-m MB] [-j jobs] [-c threads_per_part] [--db DB] [-- parallel options]"
cpus=1 jobs=2
. "$(dirname "$0")/options.sh"
command -v parallel > /dev/null || { echo "$0: GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }
cluster="$here/enumerate/cluster"
export HEXNODE_CLUSTER="$cluster"
envs=()
for v in HEXNODE_BIN HEXNODE_VERIFY HEXNODE_DB HEXNODE_OUT HEXNODE_N HEXNODE_P HEXNODE_B HEXNODE_MEMORY HEXNODE_RUN HEXNODE_CHUNKS \
    HEXNODE_CPUS HEXNODE_CLUSTER; do envs+=(--env "$v"); done
# The only argument GNU parallel substitutes is a part's or a bucket's number.
seq 1 "$P" | parallel --will-cite --halt now,fail=1 -j "$jobs" "${envs[@]}" "${engine[@]}" bash '"$HEXNODE_CLUSTER/prove-part.sh"'
rc=0
seq 0 $((B - 1)) | parallel --will-cite -j "$jobs" "${envs[@]}" "${engine[@]}" bash '"$HEXNODE_CLUSTER/verify-bucket.sh"' || rc=$?
bash "$cluster/merge-verify.sh" || rc=$?
echo "merged report: $out/prove.json; verifier: $out/verify.json (exit $rc)"
grep -o '"verified": [a-z]*, "theorem_up_to": [0-9]*, "types": [0-9]*' "$out/verify.json" 2> /dev/null || true
exit $rc
