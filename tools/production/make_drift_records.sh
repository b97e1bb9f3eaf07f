#!/usr/bin/env bash
# Makes resources/samples/production/tjoint_drift.sqlite: the records of 40
# simulated T-joints (bracket-T6, station cell-1) inspected by a tjoint job,
# whose legs hold 6 mm for 24 parts and then shrink by 0.04 mm a part (a wire
# feed running down), with 0.04 mm of part-to-part scatter. The throat drifts
# with them; the GUI test and the README's Production records screenshot
# chart it. Deterministic: the seeds and sizes are below.
#   bash tools/production/make_drift_records.sh build/release/app/cli/weldbench-cli
set -euo pipefail
cli="$(realpath "$1")"
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="$root/resources/samples/production/tjoint_drift.sqlite"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
cat > job.json <<'JOB'
{"version": 1, "command": "tjoint", "options": {"level": "C", "nominal_throat_mm": 4.2, "slice_step_mm": 5}, "reports": false,
 "part_type": "bracket-T6", "station": "cell-1", "database": "records.sqlite"}
JOB
for i in $(seq 1 40); do
  leg=$(awk -v i="$i" 'BEGIN { srand(1000 + i); n = 0; for (k = 0; k < 12; ++k) n += rand(); n -= 6;
                             d = i > 24 ? 0.04 * (i - 24) : 0; printf "%.3f", 6 - d + 0.04 * n }')
  name=$(printf "part%03d" "$i")
  "$cli" simulate tjoint --seed "$i" --spacing-mm 0.3 --leg-height-mm "$leg" --leg-width-mm "$leg" \
    -o "$name.pcd" --truth "$name.truth.json" > /dev/null
  "$cli" run-job job.json "$name.pcd" --json "$name.run.json"
  rm "$name.pcd"
done
sqlite3 records.sqlite "PRAGMA journal_mode=DELETE; VACUUM;" > /dev/null
mkdir -p "$(dirname "$out")"
cp records.sqlite "$out"
echo "wrote $out ($(stat -c %s "$out") bytes)"
