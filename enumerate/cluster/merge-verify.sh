#!/usr/bin/env bash
# merge-verify.sh: the last stage of a cluster theorem run (prove-slurm.sh,
# prove-parallel.sh): `prove --merge` of the parts' reports into
# $HEXNODE_OUT/prove.json, then `hexnode-verify --join` of the buckets'
# reports (verify-bucket.sh) into $HEXNODE_OUT/verify.json. Everything comes
# from the HEXNODE_* variables that options.sh exports (paths are never
# parsed as shell code). Exit 0 only when verified.
set -euo pipefail
parts=() reports=()
for i in $(seq 1 "$HEXNODE_P"); do parts+=("$HEXNODE_OUT/part-$i.json"); done
for b in $(seq 0 $((HEXNODE_B - 1))); do reports+=("$HEXNODE_OUT/bucket-$b.json"); done
"$HEXNODE_BIN" prove --merge "${parts[@]}" -o "$HEXNODE_OUT/prove.json" > "$HEXNODE_OUT/prove.txt"
rc=0
"$HEXNODE_VERIFY" --join "${reports[@]}" --json > "$HEXNODE_OUT/verify.json" || rc=$?
exit $rc
