#!/usr/bin/env bash
# verify-bucket.sh B [THREADS]: bucket B of a cluster theorem run (the reduce
# stage): `hexnode-verify --theorem` of bucket B of every part, --bucket
# B/m, into OUT/bucket-B.json (written whole, then renamed). A report that
# is verified and newer than every file of its bucket is kept (a rerun
# resumes); THREADS defaults to $HEXNODE_CPUS. Exit 0 only when verified.
set -euo pipefail
b=$1 threads=${2:-$HEXNODE_CPUS}
report="$HEXNODE_OUT/bucket-$b.json"
streams=() fresh=yes
for i in $(seq 1 "$HEXNODE_P"); do
    f="$HEXNODE_OUT/theorem-$i.zst.bucket-$b"
    streams+=(--theorem "$f")
    [ "$report" -nt "$f" ] || fresh=
done
if [ -n "$fresh" ] && grep -q '^{"verified": true' "$report" 2> /dev/null; then exit 0; fi
rc=0
"$HEXNODE_VERIFY" "${streams[@]}" --bucket "$b/$HEXNODE_B" ${HEXNODE_MEMORY:+--memory "$HEXNODE_MEMORY"} --db "$HEXNODE_DB" \
    --threads "$threads" --json > "$report.tmp" || rc=$?
mv -- "$report.tmp" "$report"
exit $rc
