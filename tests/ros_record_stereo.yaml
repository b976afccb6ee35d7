# rigidcal record's configuration for the ROS end-to-end test of the stereo endoscope
# (tests/ros_end_to_end.sh stereo) against rigidcal sim-node on models/cell_endoscope.yaml:
# tests/ros_record_fast.yaml's faster motions, the stereo camera on dvrk_video's topics (sim-node's
# rendered pair is rectified already, and its camera_info says so: K = P, no distortion, R = I, so
# the raw path's rectification is the identity), the endoscope cell's board, and its ECM poses,
# 100-120 mm inserted, for which the ECM's envelope is widened (insertion up to 0.13 m, the tip
# box deeper). Not for a real robot.
camera:
  type: stereo
envelope:
  PSM1: {max_revolute_speed_deg_s: 90, max_prismatic_speed_mm_s: 100, max_tip_speed_mm_s: 200}
  PSM2: {max_revolute_speed_deg_s: 90, max_prismatic_speed_mm_s: 100, max_tip_speed_mm_s: 200}
  ECM:
    joint_lower: [-0.35, -0.35, 0, -0.5]
    joint_upper: [0.35, 0.35, 0.13, 0.5]
    tip_box_min_m: [-0.08, -0.08, -0.2]
    tip_box_max_m: [0.08, 0.08, 0.06]
    max_revolute_speed_deg_s: 60
    max_prismatic_speed_mm_s: 100
    max_tip_speed_mm_s: 200
board:
  aruco_dictionary: DICT_4X4_50
  marker_id: 0
  marker_size_m: 0.015
  dot_radius_m: 0.035
  above_height_m: 0.02
  dot_angles_deg: [0, 45, 90, 135, 180, 225, 270, 315]
procedure:
  ecm_calibration_jp: [0, 0, 0.1, 0]
  ecm_further_jp: [[0.12, 0, 0.1, 0.2], [0, 0.12, 0.1, -0.2], [-0.1, -0.08, 0.12, 0.3], [0.08, -0.12, 0.1, -0.3]]
endoscope: straight   # the simulated ECM's
