# The ChArUco session for the ROS end-to-end test (tests/ros_end_to_end.sh appends it to
# ros_record_fast.yaml): the simulated cell's target and mount as designed (models/cell.yaml), so
# that record plans the same 15 poses as `rigidcal simulate`'s session.
charuco:
  captures: 15
  aruco_dictionary: DICT_5X5_100
  squares_x: 8
  squares_y: 6
  square_length_m: 0.025
  marker_length_m: 0.0185
  # cell.charuco's X_WT (p_WT_m [-0.1, 0.075, 0.003], face up) in the ECM's designed base frame
  # (cell.arms.ECM: the RCM 0.25 m above W's origin, vertical, yaw 0): 0.247 m below the RCM.
  p_BkT_m: [-0.1, 0.075, -0.247]
  rpy_BkT_deg: [180, 0, 0]
  # cell.camera_mount (the straight scope: K0 is K).
  p_K0C_m: [0.1, 0, -0.12]
  rpy_K0C_deg: [0, -10, 0]
