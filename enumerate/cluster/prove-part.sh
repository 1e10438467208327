#!/usr/bin/env bash
# prove-part.sh I: part I of P of a cluster theorem run (the map stage of
# prove-slurm.sh and prove-parallel.sh): `hexnode prove --part I/P` with
# its checkpoint, writing its records into B bucket files
# OUT/theorem-I.zst.bucket-<b>. Everything else comes from the HEXNODE_*
# variables that options.sh exports (paths are never parsed as shell code).
# A rerun resumes from the checkpoint.
set -euo pipefail
i=$1
exec "$HEXNODE_BIN" prove -N "$HEXNODE_N" --chunks "$HEXNODE_CHUNKS" --part "$i/$HEXNODE_P" --threads "$HEXNODE_CPUS" --db "$HEXNODE_DB" \
    --buckets "$HEXNODE_B" --run-id "$HEXNODE_RUN" --checkpoint "$HEXNODE_OUT/part-$i.ck" --certificates "$HEXNODE_OUT/theorem-$i.zst" \
    -o "$HEXNODE_OUT/part-$i.json" > "$HEXNODE_OUT/part-$i.txt"
