#!/usr/bin/env bash
# The ROS 1 backend end to end (ctest label `ros`, only when the backend is built):
#   calibrates  a roscore on loopback on a port of its own, `rigidcal sim-node --seed 7`, and
#               `rigidcal record --backend ros --auto` (reading local/measured_cp: the node's
#               measured_cp carries a base frame, which would spoil the registration); the recorded
#               dataset, with its endoscope type, is calibrated and
#               evaluated against the node's truth, and its errors compared with the in-process
#               simulator's on the same seed (`rigidcal simulate --seed 7`). Both record the
#               ChArUco session (15 poses; tests/ros_record_charuco.yaml for record): its
#               tsai_charuco and refined_charuco estimates must be usable, and refined_charuco's
#               X_KC within a bound of the truth.
#   node-stops  the same, with the node killed part-way: record must fail with a timeout that
#               names the topic, and leave no dataset (nor a staging folder) behind.
#   dry-run     record --dry-run: every motion printed, none commanded (the node executes no
#               move command), nothing written; and, first, record without an endoscope type and
#               nobody to ask (--auto) is refused with exit code 2.
#   interrupt   Ctrl-C (SIGINT) to record during its first commanded motion: it stops, tells the
#               arms to hold (the node executes the holds without refusing any), exits non-zero
#               and leaves nothing at --out.
#   charuco-refuses  record with the ChArUco target configured out of the camera's view: refused
#               before the touching starts (exit 2, the message names the target and the view),
#               nothing moved (the node executes no move command) and nothing written.
#   refuses     rig/ros/test/ros_rig_test.cc (its path is the 4th argument) against the node: a
#               target outside the envelope is refused before anything is published.
#   stereo      the stereo endoscope: sim-node on models/cell_endoscope.yaml (the servoed motions'
#               backlash and repeatability at zero, as tests/ros_sim_cell.yaml for the D435, and the
#               per-frame image warp at zero)
#               publishing the rectified pair on dvrk_video's topics, `rigidcal record` with
#               tests/ros_record_stereo.yaml; the recorded stereo dataset (both eyes, camera_right.yaml
#               with the baseline from the right camera_info's Tx) is calibrated with every stereo
#               camera method and compared with the in-process simulator's on the same seed.
# Usage: ros_end_to_end.sh calibrates|node-stops|dry-run|interrupt|charuco-refuses|refuses|stereo RIGIDCAL_BINARY WORK_DIR [TEST]
set -euo pipefail
mode=$1
rigidcal=$(realpath "$2")
work=$3
tests_dir=$(dirname "$(realpath "$0")")
config=$tests_dir/ros_record_fast.yaml
cell=$tests_dir/ros_sim_cell.yaml   # the simulated cell, without path-dependent ECM stops
charuco_config=$tests_dir/ros_record_charuco.yaml
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# roscore on a port of its own; `pids` and the cleanup at exit (ros_graph.sh).
source "$tests_dir/ros_graph.sh"

start_node() {
  mkdir -p node_truth
  setsid "$rigidcal" sim-node --seed 7 --config "${2:-$cell}" --truth-out node_truth/truth.yaml > "sim-node-$1.log" 2>&1 &
  node_pid=$!
  pids+=($node_pid)
}

if [ "$mode" = calibrates ]; then
  t0=$(date +%s.%N)
  # Both with the ChArUco session (the practitioner's AX = XB baseline, README): the in-process
  # one with models/cell.yaml's 15 poses, record with the same cell's target and mount.
  cat "$config" "$charuco_config" > with_charuco.yaml
  "$rigidcal" simulate --seed 7 --config "$cell" --out inproc > /dev/null
  "$rigidcal" calibrate inproc -o inproc_calibration.yaml > inproc_calibrate.log
  "$rigidcal" evaluate inproc_calibration.yaml --truth inproc/truth.yaml --json inproc_evaluation.json > /dev/null
  t1=$(date +%s.%N)
  start_node 1
  "$rigidcal" record --backend ros --auto --config with_charuco.yaml --out recorded | tee record.log
  t2=$(date +%s.%N)
  "$rigidcal" calibrate recorded -o recorded_calibration.yaml > recorded_calibrate.log
  "$rigidcal" evaluate recorded_calibration.yaml --truth node_truth/truth.yaml --json recorded_evaluation.json
  # The node wrote its truth again when the ECM arrived at the calibration pose, from its true
  # joints there; in this cell (no servoed backlash or repeatability) those are the goal, so its
  # X_WC is the in-process truth's (the camera at capture 0) to rounding.
  grep -q "arrived at the calibration pose: wrote the truth again" "sim-node-1.log" \
    || { echo "sim-node did not write the truth at the calibration pose"; cat sim-node-1.log; exit 1; }
  python3 - <<'EOF_PY'
import sys, yaml
a = yaml.safe_load(open("inproc/truth.yaml"))["camera"]["X_WC"]["matrix"]
b = yaml.safe_load(open("node_truth/truth.yaml"))["camera"]["X_WC"]["matrix"]
d = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
print(f"truth X_WC: sim-node's against the in-process one, largest element difference {d:.3g}")
sys.exit(0 if d < 1e-12 else 1)
EOF_PY
  grep -q "generator: \"rigidcal record\"\|generator: rigidcal record" recorded/dataset.yaml \
    || { echo "provenance lacks the generator"; exit 1; }
  grep -q "^ecm_endoscope: straight" recorded/dataset.yaml || { echo "the endoscope type is not recorded"; exit 1; }
  [ "$(tail -n +2 recorded/charuco_captures.csv | wc -l)" -eq 15 ] || { echo "expected 15 ChArUco captures"; exit 1; }
  [ -f recorded/images/charuco_014.png ] || { echo "no images/charuco_014.png"; exit 1; }
  python3 -c "print('timings: in-process simulate + calibrate + evaluate %.1f s, ROS record %.1f s' % ($t1 - $t0, $t2 - $t1))"
  # The comparison, transform by transform (evaluation.json: errors[] with transform, method,
  # board_points_rms_mm). The two runs share the true cell (seed 7) and the simulated operator's
  # placements (the node draws them from the same stream in the same order), so:
  #  - arms (X_WB): they differ only by the joint-reading noise (one encoder count, about 2 um at
  #    the tip per reading; the ROS touches average a still window of ~50 readings, the in-process
  #    ones take one): agree within 0.05 mm, 25 times that, and far below the 1 mm they measure;
  #  - camera and the paper's chain (X_WC, X_KC, methods rigidcal*): the same depth bias (7 mm,
  #    deterministic) but fresh depth and colour noise: white depth noise averages to under
  #    0.02 mm over the board's points, colour noise moves the marker's corners by a fraction of a
  #    pixel (under 0.1 mm at 0.37 m): agree within 0.5 mm. An image taken before the ECM arrived
  #    (7 degrees away), or colour paired with the wrong depth frame, is off by tens of mm;
  #  - AX = XB (tsai*): a different noise draw over small motions moves it more (its rotation
  #    error goes as 1/motion angle): both usable and within 50 % + 1 mm of each other.
  python3 - <<'EOF'
import json, sys
inproc = {(e["transform"], e["method"]): e for e in json.load(open("inproc_evaluation.json"))["errors"]}
recorded = {(e["transform"], e["method"]): e for e in json.load(open("recorded_evaluation.json"))["errors"]}
failures, checked = [], 0
for key, a in sorted(inproc.items()):
    b = recorded.get(key)
    if b is None:
        failures.append(f"{key}: missing from the ROS recording's evaluation")
        continue
    if not a["usable"]:
        continue
    transform, method = key
    if not b["usable"]:
        failures.append(f"{key}: usable in process, not from ROS: {b.get('reason')}")
        continue
    x, y = a.get("board_points_rms_mm", a["translation_mm"]), b.get("board_points_rms_mm", b["translation_mm"])
    if "X_WB" in transform:
        tolerance = 0.05
    elif method.startswith("rigidcal"):
        tolerance = 0.5
    elif method in ("tsai", "tsai_depth", "tsai_charuco"):
        tolerance = 0.5 * x + 1.0
    elif method == "refined_charuco":
        # The same true cell and (the same rule on the same design) the same 15 poses; fresh
        # colour noise moves the ChArUco corners by a fraction of a pixel, and the reprojection
        # refinement over 15 x 35 corners averages it: agree within 0.5 mm, as rigidcal's.
        tolerance = 0.5
    else:
        continue  # OpenCV's solvers: compared through tsai, the same AX = XB data
    checked += 1
    status = "ok" if abs(x - y) <= tolerance else "DIFFERS"
    print(f"{transform:14s} {method:24s} in-process {x:7.3f} mm   ROS {y:7.3f} mm   |diff| {abs(x - y):6.3f} <= {tolerance:.3f}  {status}")
    if status != "ok":
        failures.append(f"{key}: {x:.3f} mm in process, {y:.3f} mm from ROS")
print(f"{checked} estimates compared")
# The session's estimates against the truth. refined_charuco's X_KC: the ECM's readings carry the
# true arm's kinematic error (noise model: 1.02 mm mean at the tip, facts.md "dVRK accuracy"),
# which no hand-eye solver removes, so the bound is twice that: 2 mm (and 0.5 degrees: 2 mm over
# the 0.23 m from the camera to the target's far corner). The in-process session on this seed
# gives 0.80 mm and 0.20 degrees.
for method in ("tsai_charuco", "refined_charuco"):
    e = recorded.get(("hand_eye.X_KC", method))
    if e is None or not e["usable"]:
        failures.append(f"{method}: no usable X_KC from the ROS recording: {e and e.get('reason')}")
        continue
    print(f"hand_eye.X_KC  {method:24s} ROS {e['translation_mm']:7.3f} mm {e['rotation_deg']:6.3f} deg from the truth")
    if method == "refined_charuco" and (e["translation_mm"] > 2.0 or e["rotation_deg"] > 0.5):
        failures.append(f"refined_charuco X_KC {e['translation_mm']:.3f} mm, {e['rotation_deg']:.3f} deg: over 2 mm / 0.5 deg")
if failures or checked < 8:
    print("\n".join(failures) or "too few estimates compared")
    sys.exit(1)
EOF
elif [ "$mode" = node-stops ]; then
  start_node 2
  set +e
  "$rigidcal" record --backend ros --auto --config "$config" --out stopped > record.log 2>&1 &
  record_pid=$!
  # Stop the node once the recording is under way (PSM2 touching), not before it started.
  for _ in $(seq 1 300); do grep -q "connecting" record.log && break; sleep 0.1; done
  sleep 12
  kill -KILL "$node_pid"
  wait "$record_pid"
  code=$?
  set -e
  cat record.log
  [ "$code" -ne 0 ] || { echo "record exited 0 with the node stopped"; exit 1; }
  grep -q "timeout" record.log || { echo "no timeout message"; exit 1; }
  grep -Eq "/(PSM1|PSM2|ECM|camera|rigidcal_sim)/[a-z_/]+" record.log || { echo "the message names no topic"; exit 1; }
  [ ! -e stopped ] || { echo "a dataset was left at --out"; exit 1; }
  ! ls -a | grep -q "stopped" || { echo "something named after --out was left: $(ls -a)"; exit 1; }
  echo "record stopped with exit code $code and left nothing"
elif [ "$mode" = interrupt ]; then
  start_node 5
  set +e
  echo "endoscope: straight" > straight.yaml  # else the default (slow) speeds of rig/ros/record.yaml
  "$rigidcal" record --backend ros --auto --config straight.yaml --out interrupted > record.log 2>&1 &
  record_pid=$!
  # The default (slow) speeds: PSM1's parking takes seconds, so the interrupt lands inside it.
  for _ in $(seq 1 1200); do
    grep -q "commanding" record.log && break
    kill -0 "$record_pid" 2> /dev/null || break  # it failed before: reported below
    sleep 0.05
  done
  sleep 0.5
  kill -INT "$record_pid"
  wait "$record_pid"
  code=$?
  set -e
  kill -INT "$node_pid"
  for _ in $(seq 1 50); do grep -q "sim-node: stopped" sim-node-5.log && break; sleep 0.1; done
  cat record.log sim-node-5.log
  [ "$code" -ne 0 ] || { echo "record exited 0 after Ctrl-C"; exit 1; }
  grep -q "interrupted (Ctrl-C) during PSM1 move_jp" record.log || { echo "not interrupted in the motion"; exit 1; }
  grep -q "hold" record.log || { echo "no hold"; exit 1; }
  grep -q "(0 refused)" sim-node-5.log || { echo "the node refused a command (a hold outside the limits?)"; exit 1; }
  [ ! -e interrupted ] || { echo "a dataset was left at --out"; exit 1; }
  ! ls -a | grep -q "interrupted" || { echo "something named after --out was left: $(ls -a)"; exit 1; }
elif [ "$mode" = charuco-refuses ]; then
  start_node 6
  # The target 0.5 m to the side of where it lies: no pose of the envelope sees it.
  sed -e 's/p_BkT_m: \[-0.1,/p_BkT_m: [0.4,/' "$charuco_config" > moved_target.yaml
  grep -q "p_BkT_m: \[0.4," moved_target.yaml || { echo "the test's sed did not move the target"; exit 1; }
  cat "$config" moved_target.yaml > out_of_view.yaml
  set +e
  "$rigidcal" record --backend ros --auto --config out_of_view.yaml --out refused > record.log 2>&1
  code=$?
  set -e
  kill -INT "$node_pid"
  for _ in $(seq 1 50); do grep -q "sim-node: stopped" sim-node-6.log && break; sleep 0.1; done
  cat record.log sim-node-6.log
  [ "$code" -eq 2 ] || { echo "record with the target out of view exited $code, not 2"; exit 1; }
  grep -q "ChArUco session.*target in view.*outside the view" record.log || { echo "the refusal does not name the target and the view"; exit 1; }
  grep -q "charuco.p_BkT_m" record.log || { echo "the refusal does not name the key to check"; exit 1; }
  grep -q "after executing 0 move commands" sim-node-6.log || { echo "something moved before the refusal"; exit 1; }
  [ ! -e refused ] || { echo "a refused recording wrote a dataset"; exit 1; }
elif [ "$mode" = stereo ]; then
  # The endoscope cell with the servoed motions' path-dependent stops at zero (tests/ros_sim_cell.yaml
  # says why), written from models/cell_endoscope.yaml so that the two cannot drift apart; and its
  # image warp at zero: a frame's warp is drawn from that frame's key, and the node publishes frames
  # at its own rate, so the frame record keeps is not the draw the in-process capture makes (the
  # colour noise is as well, but it moves the corners by 0.002 px; the warp by 0.07 px, which the
  # comparison's 0.05 mm bounds are not for).
  python3 - "$tests_dir/../models/cell_endoscope.yaml" stereo_cell.yaml <<'EOF_PY'
import sys, yaml
cell = yaml.safe_load(open(sys.argv[1]))
for knob in ("hysteresis_touch_mm", "hysteresis_reach_mm", "servo_repeatability_mm",
             "image_warp_px"):
    cell["noise"][knob] = 0
# No ChArUco session in process: the recording's configuration has none (the calibrates mode
# compares the session's AX = XB methods).
cell["procedure"]["charuco_captures"] = 0
yaml.safe_dump(cell, open(sys.argv[2], "w"), sort_keys=False)
EOF_PY
  "$rigidcal" simulate --seed 7 --config stereo_cell.yaml --out inproc > /dev/null
  "$rigidcal" calibrate inproc -o inproc_calibration.yaml > inproc_calibrate.log
  "$rigidcal" evaluate inproc_calibration.yaml --truth inproc/truth.yaml --json inproc_evaluation.json > /dev/null
  start_node 7 stereo_cell.yaml
  "$rigidcal" record --backend ros --auto --config "$tests_dir/ros_record_stereo.yaml" --out recorded | tee record.log
  kill -INT "$node_pid"
  [ -f recorded/camera_right.yaml ] || { echo "no camera_right.yaml in the recorded dataset"; exit 1; }
  [ -f recorded/images/right_000.png ] && [ ! -e recorded/images/depth_000.png ] \
    || { echo "the recorded captures are not a stereo pair's: $(ls recorded/images | head)"; exit 1; }
  python3 -c "import yaml, sys; p = yaml.safe_load(open('recorded/dataset.yaml'))['provenance']; sys.exit(0 if p['config']['camera']['type'] == 'stereo' else 1)" \
    || { echo "the camera type is not in the provenance"; exit 1; }
  grep -q "/jhu_daVinci/right/camera_info" recorded/dataset.yaml || { echo "the right camera_info topic is not in the provenance"; exit 1; }
  "$rigidcal" calibrate recorded -o recorded_calibration.yaml > recorded_calibrate.log
  # --dataset: the board points of board_mm are the recorded endoscope board's (the node's truth
  # folder holds no dataset; the default board is the D435 cell's).
  "$rigidcal" evaluate recorded_calibration.yaml --truth node_truth/truth.yaml --dataset recorded \
    --json recorded_evaluation.json
  # The comparison, as for the D435 (calibrates, above): the same true cell and the same
  # placements, so the arms agree within 0.05 mm (the joint-reading noise averaged over a still
  # window against one reading). The camera methods see fresh colour noise (2 levels): it moves
  # the marker's corners by thousandths of a pixel (0.002 px on this cell, README), under 0.01 mm
  # of triangulated depth at 120 mm, so the corner methods (stereo_aruco, stereo_joint,
  # stereo_left) and the paper's chains through them agree within 0.05 mm; stereo_sgbm's dense
  # matches move with the noise itself (0.1 mm seen): 0.5 mm. Half a pixel of disparity lost in the
  # transport or the rectification is 1.6 mm of depth there; a frame taken before the ECM arrived,
  # millimetres; swapped eyes are refused. The right eye's camera from its camera_info must be the
  # simulated one's exactly: the same fx, cx, baseline.
  python3 - <<'EOF_PY'
import json, sys, yaml
def right(folder):
    r = yaml.safe_load(open(folder + "/camera_right.yaml"))
    return r["image_width"], r["image_height"], r["projection_matrix"]["data"]
a, b = right("inproc"), right("recorded")
print(f"camera_right: in-process {a}, recorded {b}")
failures = [] if a[:2] == b[:2] and max(abs(x - y) for x, y in zip(a[2], b[2])) < 1e-9 else ["camera_right.yaml differs"]
inproc = {(e["transform"], e["method"]): e for e in json.load(open("inproc_evaluation.json"))["errors"]}
recorded = {(e["transform"], e["method"]): e for e in json.load(open("recorded_evaluation.json"))["errors"]}
checked, stereo_methods = 0, set()
for key, x in sorted(inproc.items()):
    transform, method = key
    y = recorded.get(key)
    if y is None:
        failures.append(f"{key}: missing from the ROS recording's evaluation")
        continue
    if not x["usable"]:
        continue
    if not y["usable"]:
        failures.append(f"{key}: usable in process, not from ROS: {y.get('reason')}")
        continue
    if "X_WB" in transform:
        tolerance = 0.05
    elif method.startswith("rigidcal") or method.startswith("stereo_"):
        tolerance = 0.5 if method == "stereo_sgbm" else 0.05
        if transform == "camera.X_WC":
            stereo_methods.add(method)
    else:
        continue  # AX = XB: compared in the D435 test
    a, b = x["board_points_rms_mm"], y["board_points_rms_mm"]
    checked += 1
    status = "ok" if abs(a - b) <= tolerance else "DIFFERS"
    print(f"{transform:14s} {method:24s} in-process {a:7.3f} mm   ROS {b:7.3f} mm   |diff| {abs(a - b):6.3f} <= {tolerance:.3f}  {status}")
    if status != "ok":
        failures.append(f"{key}: {a:.3f} mm in process, {b:.3f} mm from ROS")
print(f"{checked} estimates compared; camera methods {sorted(stereo_methods)}")
expected = {"stereo_aruco", "stereo_sgbm", "stereo_joint"}
if not expected <= stereo_methods:
    failures.append(f"camera methods compared {sorted(stereo_methods)}: expected at least {sorted(expected)}")
if failures or checked < 8:
    print("\n".join(failures) or "too few estimates compared")
    sys.exit(1)
EOF_PY
elif [ "$mode" = refuses ]; then
  start_node 4
  "$4"
elif [ "$mode" = dry-run ]; then
  # Without the endoscope type and nobody to ask (--auto): refused before anything starts.
  set +e
  "$rigidcal" record --backend ros --auto --out noscope > noscope.log 2>&1
  code=$?
  set -e
  cat noscope.log
  [ "$code" -eq 2 ] || { echo "record without an endoscope type exited $code, not 2"; exit 1; }
  grep -q "endoscope: straight" noscope.log || { echo "the refusal does not say how to set the endoscope"; exit 1; }
  [ ! -e noscope ] || { echo "a refused recording wrote a dataset"; exit 1; }
  start_node 3
  "$rigidcal" record --backend ros --auto --dry-run --config "$config" --out dry | tee record.log
  kill -INT "$node_pid"
  for _ in $(seq 1 50); do grep -q "sim-node: stopped" sim-node-3.log && break; sleep 0.1; done
  cat sim-node-3.log
  # 2 parks and 5 ECM poses would have been commanded; the node executed none.
  [ "$(grep -c "dry run, not commanded" record.log)" -eq 7 ] || { echo "expected 7 printed motions"; exit 1; }
  grep -q "no motion was commanded" record.log || { echo "no dry-run summary"; exit 1; }
  grep -q "after executing 0 move commands" sim-node-3.log || { echo "the node executed a move command"; exit 1; }
  [ ! -e dry ] || { echo "a dry run wrote a dataset"; exit 1; }
else
  echo "unknown mode $mode"
  exit 2
fi
