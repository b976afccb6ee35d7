#!/usr/bin/env bash
# `rigidcal import` of a recording of the simulated cell, against the live `record` of the same
# cell (ctest label `ros`, when the ROS 1 backend and the bag reader are built). Both modes record
# the same way: a roscore of its own on loopback, `rigidcal sim-node --seed 7`, and rosbag's
# recorder on the topics `record` reads, while `rigidcal record --backend ros --auto` runs the
# procedure. Then
#   calibrates  imports the ROS 1 bag (lz4 chunks, as a lab records images);
#   mcap        rewrites the bag, every message, as a ROS 2 MCAP file with the MCAP reference
#               writer (scripts/mcap/ros1_to_mcap.mjs: @mcap/core, @foxglove/cdr; CDR messages,
#               ros2msg schemas, zstd chunks: what `ros2 bag record -s mcap` writes) and imports
#               that. Skipped (exit 77) when node or scripts/mcap's npm packages are absent
#               (scripts/setup.sh installs them).
#   stereo      the stereo endoscope: sim-node on models/cell_endoscope.yaml, recorded with
#               tests/ros_record_stereo.yaml (dvrk_video's topics: both eyes and each eye's
#               camera_info), the ROS 1 bag imported; both eyes' images byte-identical,
#               camera_right.yaml identical, the calibrations as above;
#   stereo-mcap the same recording rewritten as MCAP (as mcap) and imported.
# Both datasets are calibrated. The bag holds the very messages `record` read, so the import must
# find the same touches and the same frames: every selected transform of the two calibrations
# within 0.01 mm of each other at the board (the issue's bar; the touches' windows may differ by a
# reading or two at their ends, which moves a mean of ~50 readings of about 2 um noise by well
# under 0.1 um), and the captures' images byte-identical. Then the same recording refused, exit
# code 1, naming what is wrong, nothing written: a topic it lacks (the colour topic renamed in the
# configuration), and fewer still windows than touches (a still window longer than the touches'
# dwell). Last, the marked moments: `rigidcal guide` on piped Enters (a stamp per step, in order,
# of this computer's clock; input that ends early writes nothing), its file given the middle of
# each window the import took, and `import --events` with it: the same dataset, file for file; an
# event moved to where the tip was moving is refused, naming the event.
# Usage: ros_bag_import.sh calibrates|mcap|stereo|stereo-mcap RIGIDCAL_BINARY ROSBAG_RECORD_BINARY WORK_DIR
set -euo pipefail
mode=$1
rigidcal=$(realpath "$2")
recorder=$(realpath "$3")
work=$4
tests_dir=$(dirname "$(realpath "$0")")
config=$tests_dir/ros_record_fast.yaml
# The cell of ros_end_to_end.sh (tests/ros_sim_cell.yaml: no path-dependent ECM stops).
cell=$tests_dir/ros_sim_cell.yaml
mcap_dir=$(realpath "$tests_dir/../scripts/mcap")
# The camera's topics, and where the calibrations are compared (below): the board's dot radius and
# the camera's distance from it.
camera_topics=(/camera/color/image_raw /camera/aligned_depth_to_color/image_raw /camera/color/camera_info)
dot_radius_m=0.05
view_distance_m=0.37
# The mode's camera (rgbd or stereo) and bag format (ros1 or mcap).
case "$mode" in
  calibrates) camera=rgbd; format=ros1 ;;
  mcap) camera=rgbd; format=mcap ;;
  stereo) camera=stereo; format=ros1 ;;
  stereo-mcap) camera=stereo; format=mcap ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
if [ "$camera" = stereo ]; then
  config=$tests_dir/ros_record_stereo.yaml
  # The endoscope cell as a lab's would be (its ChArUco session is not recorded here: the
  # recording configuration has none).
  cell=$tests_dir/../models/cell_endoscope.yaml
  camera_topics=(/jhu_daVinci/left/image_raw /jhu_daVinci/right/image_raw
                 /jhu_daVinci/left/camera_info /jhu_daVinci/right/camera_info)
  dot_radius_m=0.035
  view_distance_m=0.12
fi
if [ "$format" = mcap ]; then
  command -v node > /dev/null || { echo "skipped: node is not installed (scripts/setup.sh installs nodejs)"; exit 77; }
  missing=$(cd "$mcap_dir" && node --input-type=module -e '
    const missing = [];
    for (const p of ["@mcap/core", "@foxglove/cdr", "@foxglove/rosbag", "@foxglove/wasm-zstd", "lz4js"])
      await import(p).catch(() => missing.push(p));
    console.log(missing.join(" "));')
  [ -z "$missing" ] || { echo "skipped: npm packages missing in $mcap_dir: $missing (cd scripts/mcap && npm ci; scripts/setup.sh does it)"; exit 77; }
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# roscore on a port of its own; `pids` and the cleanup at exit (ros_graph.sh).
source "$tests_dir/ros_graph.sh"

mkdir -p node_truth
setsid "$rigidcal" sim-node --seed 7 --config "$cell" --truth-out node_truth/truth.yaml > sim-node.log 2>&1 &
pids+=($!)
topics=()
for arm in PSM1 PSM2 ECM; do topics+=("/$arm/local/measured_cp" "/$arm/measured_js"); done
# The ECM's commands too (what `rosbag record -a` would hold): the import counts a commanded arm as
# arrived as record does (scenarios/import_bag.h).
topics+=(/ECM/move_jp)
topics+=("${camera_topics[@]}")
# lz4-compressed chunks, as a lab would record images (`rosbag record --lz4`).
setsid "$recorder" -O cell.bag --lz4 "${topics[@]}" > recorder.log 2>&1 &
recorder_pid=$!
pids+=($recorder_pid)
# The recorder subscribes once the node advertises: wait until it has every topic.
for _ in $(seq 1 150); do
  subscribed=$(python3 - "$ROS_MASTER_URI" "${topics[@]}" <<'PY'
import sys, xmlrpc.client
state = xmlrpc.client.ServerProxy(sys.argv[1]).getSystemState("/probe")[2][1]
subs = {topic for topic, nodes in state if any(n.startswith("/record") for n in nodes)}
print(sum(t in subs for t in sys.argv[2:]))
PY
)
  [ "$subscribed" -eq "${#topics[@]}" ] && break
  sleep 0.2
done
[ "$subscribed" -eq "${#topics[@]}" ] || { echo "the recorder subscribed to $subscribed of ${#topics[@]} topics"; cat recorder.log; exit 1; }

"$rigidcal" record --backend ros --auto --config "$config" --out recorded | tail -1
sleep 1  # the recorder's queue: the last messages written
kill -INT "$recorder_pid"
for _ in $(seq 1 100); do [ -e cell.bag ] && [ ! -e cell.bag.active ] && break; sleep 0.1; done
ls -l cell.bag
bag=cell.bag
if [ "$format" = mcap ]; then
  t0=$(date +%s.%N)
  node "$mcap_dir/ros1_to_mcap.mjs" cell.bag cell.mcap
  t1=$(date +%s.%N)
  python3 -c "print('the MCAP written in %.1f s' % ($t1 - $t0))"
  bag=cell.mcap
  rm cell.bag  # the import must read the MCAP alone
fi
t0=$(date +%s.%N)
"$rigidcal" import "$bag" --config "$config" --out imported | tee import.log
t1=$(date +%s.%N)
python3 -c "print('import took %.1f s' % ($t1 - $t0))"
grep -q 'generator: "rigidcal import"\|generator: rigidcal import' imported/dataset.yaml || { echo "provenance lacks the generator"; exit 1; }
for image in recorded/images/*.png; do
  cmp -s "$image" "imported/images/$(basename "$image")" || { echo "$(basename "$image") differs: another frame was taken"; exit 1; }
done
echo "every capture's images identical ($(ls recorded/images | wc -l) files)"
if [ "$camera" = stereo ]; then
  [ -e recorded/images/right_000.png ] || { echo "the recording has no right eye's images"; exit 1; }
  cmp recorded/camera_right.yaml imported/camera_right.yaml || { echo "camera_right.yaml differs"; exit 1; }
  echo "camera_right.yaml identical"
fi
"$rigidcal" calibrate recorded -o recorded_calibration.yaml > recorded_calibrate.log
"$rigidcal" calibrate imported -o imported_calibration.yaml > imported_calibrate.log
python3 - "$dot_radius_m" "$view_distance_m" <<'EOF_PY'
import math, sys, yaml
# Where each transform is used: the board's points (centre and the 8 dots on their circle, radius
# argv[1]) for X_WB and X_WC (compared through their inverses, as points of W seen from B or C),
# points argv[2] in front of the camera (the board's range) for X_KC. Plain Python: no numpy on a
# bare Debian.
a = yaml.safe_load(open("recorded_calibration.yaml"))
b = yaml.safe_load(open("imported_calibration.yaml"))
radius, distance = float(sys.argv[1]), float(sys.argv[2])
board_W = [(0.0, 0.0, 0.0)] + [(radius * math.cos(math.radians(t)), radius * math.sin(math.radians(t)), 0.0)
                               for t in range(0, 360, 45)]
view_C = [(x, y, distance) for x in (-radius, 0, radius) for y in (-radius, 0, radius)]
def apply(X, p):
    return [sum(X[r][c] * p[c] for c in range(3)) + X[r][3] for r in range(3)]
def apply_inverse(X, p):  # R^T (p - t)
    d = [p[r] - X[r][3] for r in range(3)]
    return [sum(X[r][c] * d[r] for r in range(3)) for c in range(3)]
def difference_mm(name, X, Y):
    f, points = (apply, view_C) if name == "X_KC" else (apply_inverse, board_W)
    return 1e3 * max(math.dist(f(X, p), f(Y, p)) for p in points)
failures, checked = [], 0
sections = [(f"arms.{arm}", a["arms"][arm], b["arms"][arm], "X_WB") for arm in a["arms"]]
sections += [("camera", a["camera"], b["camera"], "X_WC")]
# hand_eye lists its methods directly; the paper's chain (rigidcal) is what calibrate selects.
sections += [("hand_eye", {"X_KC": a["hand_eye"]["rigidcal"]["X_KC"], "method": "rigidcal", "by_method": a["hand_eye"]},
              {"X_KC": b["hand_eye"]["rigidcal"]["X_KC"], "by_method": b["hand_eye"]}, "X_KC")]
for where, x, y, name in sections:
    if name in x:  # the selected estimate: the issue's bar
        d = difference_mm(name, x[name]["matrix"], y[name]["matrix"])
        checked += 1
        status = "ok" if d <= 0.01 else "DIFFERS"
        print(f"{where:12s} {name} selected ({x.get('method')}): {d:.6f} mm <= 0.01  {status}")
        if status != "ok":
            failures.append(f"{where} {name}: {d:.4f} mm")
    for method, e in sorted(x.get("by_method", {}).items()):
        f = y.get("by_method", {}).get(method)
        if not e.get("usable") or f is None or not f.get("usable") or name not in e:
            continue
        print(f"{where:12s} {name} {method:24s} {difference_mm(name, e[name]['matrix'], f[name]['matrix']):.6f} mm")
print(f"{checked} selected transforms compared")
if failures or checked < 5:
    print("\n".join(failures) or "too few transforms compared")
    sys.exit(1)
EOF_PY

refused() {  # refused NAME EXPECTED_TEXT: import with NAME.yaml must fail with exit 1 and write nothing
  set +e
  "$rigidcal" import "$bag" --config "$1.yaml" --out "out_$1" > "$1.log" 2>&1
  local code=$?
  set -e
  tail -n 3 "$1.log"
  [ "$code" -eq 1 ] || { echo "$1: exit code $code, not 1"; exit 1; }
  grep -qF "$2" "$1.log" || { echo "$1: the message does not say '$2'"; exit 1; }
  ! ls -a | grep -q "out_$1" || { echo "$1: a refused import left something at --out: $(ls -a)"; exit 1; }
}
if [ "$camera" = stereo ]; then
  sed 's|^  type: stereo|&\n  left_topic: /jhu_daVinci/left/image_rect|' "$config" > no_colour.yaml
  refused no_colour "/jhu_daVinci/left/image_rect: not in the bag"
else
  { cat "$config"; printf 'camera:\n  color_topic: /camera/color/image_rect\n'; } > no_colour.yaml
  refused no_colour "/camera/color/image_rect: not in the bag"
fi
{ cat "$config"; printf 'timing:\n  still_window_s: 0.7\n'; } > long_window.yaml
refused long_window "the procedure needs 9 (9 touches: dots 1..8 and above): missing"
echo "refusals ok"
# The marked moments below do not depend on the camera: the other modes check them.
[ "$camera" = stereo ] && exit 0

# The marked moments (`rigidcal guide`, `import --events`). The guide, its Enters piped: a stamp per
# step, in order, of this computer's clock; input that ends early writes nothing.
steps=32  # 3 arms x (8 dots + above) + 5 captures (ros_record_fast.yaml)
before=$(date +%s.%N)
printf '\n%.0s' $(seq $steps) | "$rigidcal" guide --config "$config" --out guide_events.yaml > guide.log
after=$(date +%s.%N)
tail -n 1 guide.log
set +e
printf '\n\n' | "$rigidcal" guide --config "$config" --out short_events.yaml > guide_short.log 2>&1
code=$?
set -e
[ "$code" -eq 1 ] && grep -qF "the input ended at step 3 of $steps (PSM1 dot 3)" guide_short.log &&
  [ ! -e short_events.yaml ] || { echo "guide, input ended early: exit $code"; cat guide_short.log; exit 1; }
# The bag's own moments for the guide's steps: the middle of each window the automatic import
# took (its log), written into the guide's file in place of its stamps; and PSM1's dot 3 marked
# between two windows (the tip moving), which must be refused by name.
python3 - "$before" "$after" "$steps" <<'EOF_PY'
import re, sys, yaml
before, after, steps = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
guide = yaml.safe_load(open("guide_events.yaml"))
assert guide["generator"] == "rigidcal guide", guide
events = guide["events"]
stamps = [e["sec"] + 1e-9 * e["nanosec"] for e in events]
assert len(events) == steps and stamps == sorted(stamps), events
assert before <= stamps[0] and stamps[-1] <= after, (before, stamps[0], stamps[-1], after)
assert [e["step"] for e in events[:10]] == [f"PSM1 dot {i}" for i in range(1, 9)] + ["PSM1 above", "PSM2 dot 1"]
log = open("import.log").read()
t0 = float(re.search(r"times from the bag's first stamp, ([0-9.]+) s", log).group(1))
windows = {}
for arm, target, a, b in re.findall(r"^(PSM1|PSM2|ECM) (dot \d|above): still from ([0-9.]+) s to ([0-9.]+) s", log, re.M):
    windows[f"{arm} {target}"] = (float(a), float(b))
for j, a, b in re.findall(r"^capture (\d): the ECM still from ([0-9.]+) s to ([0-9.]+) s", log, re.M):
    windows[f"ECM capture {j}"] = (float(a), float(b))
def stamp(event, t):
    event["sec"], event["nanosec"] = int(t), int(round((t - int(t)) * 1e9)) % 1000000000
for e in events:
    a, b = windows[e["step"]]
    stamp(e, t0 + 0.5 * (a + b))
yaml.safe_dump(guide, open("events.yaml", "w"), sort_keys=False)
# The widest gap between two of PSM1's touches: an Enter pressed while the tip moved.
psm1 = [windows[f"PSM1 dot {i}"] for i in range(1, 9)] + [windows["PSM1 above"]]
gap, k = max((psm1[i + 1][0] - psm1[i][1], i) for i in range(8))
assert gap > 0.005, f"PSM1's touches are {gap * 1e3:.1f} ms apart at most: no moment between them"
moved = events[k]["step"]
stamp(events[k], t0 + 0.5 * (psm1[k][1] + psm1[k + 1][0]))
yaml.safe_dump(guide, open("moving_events.yaml", "w"), sort_keys=False)
open("moving_step", "w").write(moved)
print(f"events at the middle of every window; {moved} moved into a {gap * 1e3:.0f} ms gap")
EOF_PY
"$rigidcal" import "$bag" --config "$config" --events events.yaml --out imported_events > import_events.log
tail -n 1 import_events.log
grep -q "marked at" import_events.log || { echo "import --events did not say the marked moments"; exit 1; }
# The same windows as the automatic import, so the same dataset (its provenance apart).
compared=0
for file in $(cd imported && find . -type f ! -name dataset.yaml ! -name .rigidcal-output); do
  cmp -s "imported/$file" "imported_events/$file" || { echo "import --events: $file differs"; exit 1; }
  compared=$((compared + 1))
done
[ "$compared" -ge 13 ] || { echo "import --events: only $compared files compared"; exit 1; }  # touches, captures, camera, 10 images
grep -q "touches_from:.*events.yaml" imported_events/dataset.yaml || { echo "the dataset does not record the events file"; exit 1; }
echo "import --events: the same dataset as the still windows in order ($compared files identical)"
refused_events() {  # like refused(), with --events
  set +e
  "$rigidcal" import "$bag" --config "$config" --events "$1.yaml" --out "out_$1" > "$1.log" 2>&1
  local code=$?
  set -e
  tail -n 2 "$1.log"
  [ "$code" -eq 1 ] || { echo "$1: exit code $code, not 1"; exit 1; }
  grep -qF "$2" "$1.log" || { echo "$1: the message does not say '$2'"; exit 1; }
  [ ! -e "out_$1" ] || { echo "$1: a refused import left something at --out"; exit 1; }
}
refused_events moving_events "event '$(cat moving_step)' (stamped"
echo "events refusals ok"
