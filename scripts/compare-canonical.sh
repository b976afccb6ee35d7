#!/usr/bin/env bash
# Regenerates part of the canonical results (the calibration of seed 7, `bench --seed 7`, and the
# sweeps named, default two fast-mode ones) into a temporary folder with build/cli/rigidcal, and
# compares them with the committed results/, file by file. Lines that may differ without the
# behaviour changing are left out of the comparison: the source revision, the version, absolute or
# temporary paths, and the stage timings (seconds, frames per second, report.md's timing table).
# Images are compared byte for byte. Exits 1 when any file differs (and shows how); for a refactor
# that must leave every result as it was.
#
#   scripts/compare-canonical.sh [KNOB...]     e.g. scripts/compare-canonical.sh touch_placement_mm
set -uo pipefail
cd "$(dirname "$0")/.."
rigidcal=build/cli/rigidcal
knobs=("$@")
((${#knobs[@]})) || knobs=(touch_placement_mm depth_scale_bias)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
differ=0

# What names where or when a result was made, not what it is: revisions (replaced by REV), the
# version, dates, paths of the inputs, and the stage timings. JSON files lose those keys (python3);
# text files those lines.
normalise() {
  if [[ "$1" == *.json ]]; then
    python3 - "$1" <<'PY'
import json, sys
TIMINGS = {"timings_s", "capture_seconds", "frames_per_second"}
# Provenance: only where the value is text (a revision, a date, a path), never a result.
WHERE = {"source_revision", "version", "date_utc", "calibration", "calibration.dataset", "truth",
         "dataset"}
def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items()
                if k not in TIMINGS and not (isinstance(v, str) and (k in WHERE or
                                                     k.endswith(".source_revision")))}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value
print(json.dumps(strip(json.load(open(sys.argv[1]))), indent=1, sort_keys=True))
PY
  else
    sed -E 's/\b[0-9a-f]{12}(-dirty)?\b/REV/g' "$1" |
      grep -vE 'source_revision|version:|date_utc|dataset:|seconds|frames_per_second|^\| (calibrate|simulate|dual_arm|grasping|moving_ecm|spiral|report|total) \| [0-9.]+ \|'
  fi
}
compare() {  # regenerated committed
  if [ ! -f "$1" ]; then echo "missing  $2 (not regenerated)"; differ=1; return; fi
  if [[ "$2" == *.png ]]; then
    if cmp -s "$1" "$2"; then echo "same     $2"; else echo "DIFFERS  $2 (image bytes)"; differ=1; fi
    return
  fi
  if diff <(normalise "$1") <(normalise "$2") > "$work/diff"; then
    echo "same     $2"
  else
    echo "DIFFERS  $2"; head -8 "$work/diff"; differ=1
  fi
}

"$rigidcal" simulate --out "$work/dataset" --seed 7 > /dev/null
"$rigidcal" calibrate "$work/dataset" -o "$work/calibration.yaml" \
  --report "$work/calibration_report.png" > /dev/null
"$rigidcal" evaluate "$work/calibration.yaml" --truth "$work/dataset/truth.yaml" \
  --json "$work/evaluation.json" | grep -v '^wrote' > "$work/evaluation.txt"
for f in calibration.yaml calibration_report.png evaluation.json evaluation.txt; do
  compare "$work/$f" "results/calibration/$f"
done
"$rigidcal" bench --out "$work/bench" --seed 7 > /dev/null
for f in results/bench/*; do compare "$work/bench/$(basename "$f")" "$f"; done
for knob in "${knobs[@]}"; do
  "$rigidcal" sweep --config "examples/sweeps/$knob.yaml" --out "$work/sweeps/$knob" --parents > /dev/null 2>&1
  gunzip -c "results/sweeps/$knob/rows.csv.gz" > "$work/$knob.committed_rows.csv"
  compare "$work/sweeps/$knob/rows.csv" "$work/$knob.committed_rows.csv"
  while IFS= read -r f; do compare "$work/sweeps/$knob/$f" "results/sweeps/$knob/$f"; done \
    < <(cd "results/sweeps/$knob" && find . -type f ! -name rows.csv.gz | sed 's#^\./##')
done
if [ $differ = 0 ]; then echo "compare-canonical: every result as committed"; fi
exit $differ
