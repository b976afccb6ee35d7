# rigidcal record --backend ros: the configuration (rig/ros/record_config.h). Every key is optional:
# absent keys keep these values, which are the compiled defaults (a test keeps them equal); unknown
# keys are refused. Units are in the key names; joint vectors are radians and metres in the arm's
# joint order, as on the dVRK's topics. Frames as in calib/frames.h: B is the frame an arm reports
# the pose in: its RCM, as local/measured_cp reports it whatever base frame the dVRK console has.

arms:                    # the arms recorded, in touching order; ECM is required (it moves the camera)
  PSM1:
    prefix: /PSM1                 # topics <prefix>/local/measured_cp, measured_js, operating_state, move_jp, move_cp, hold
    cp_topic: local/measured_cp   # the pose read: local/measured_cp (relative to the RCM, any base frame; dVRK >= 2.0) or measured_cp (only with no base frame set)
    measured_cp_type: auto        # auto (asked of the ROS master), PoseStamped (dVRK >= 2.2) or TransformStamped (before)
    move_cp_type: PoseStamped     # how move_cp is published: PoseStamped or TransformStamped
    require_operating_state: true # command motion only when <prefix>/operating_state (crtk_msgs) says ENABLED and homed
  PSM2:
    prefix: /PSM2
    cp_topic: local/measured_cp
    measured_cp_type: auto
    move_cp_type: PoseStamped
    require_operating_state: true
  ECM:
    prefix: /ECM
    cp_topic: local/measured_cp
    measured_cp_type: auto
    move_cp_type: PoseStamped
    require_operating_state: true

camera:
  type: rgbd                      # rgbd (a RealSense) or stereo (the da Vinci stereo endoscope); each reads only its own topics
  # rgbd: the RealSense ROS driver (realsense2_camera with align_depth enabled)
  color_topic: /camera/color/image_raw                   # rgb8 (bgr8 is converted)
  depth_topic: /camera/aligned_depth_to_color/image_raw  # 16UC1, millimetres, aligned to colour
  camera_info_topic: /camera/color/camera_info           # K, D (plumb_bob) of the colour camera
  # stereo: the endoscope's eyes as dvrk_video publishes them (rig name jhu_daVinci), each with the
  # camera_info of the stereo calibration (camera_calibration: K, D, R, P; the right P's Tx = -fx B)
  left_topic: /jhu_daVinci/left/image_raw                # rgb8 or bgr8
  right_topic: /jhu_daVinci/right/image_raw
  left_camera_info_topic: /jhu_daVinci/left/camera_info
  right_camera_info_topic: /jhu_daVinci/right/camera_info
  rectified: false                # false: raw images, rectified here with K, D, R, P; true: stereo_image_proc's image_rect_color (only P applies)
  sync_tolerance_s: 0.01          # a frame is a colour and a depth image (the two eyes) stamped at most this far apart

timing:
  topic_timeout_s: 5              # longest wait for any topic; the error names the topic
  arm_max_age_s: 0.5              # an arm reading older than this (or stamped 0: CRTK's invalid) is refused
  camera_max_age_s: 2             # likewise a camera frame
  motion_timeout_s: 30            # after the last step of a commanded motion: longest wait to arrive
  revolute_tolerance_deg: 0.057295779513082  # arrived when every revolute joint is this close (1 mrad)...
  prismatic_tolerance_mm: 0.2     # ...and the insertion this close
  command_rate_hz: 50             # a commanded motion is published as steps at this rate
  still_window_s: 0.5             # a touch is the mean of measured_cp over this window after the confirmation...
  still_min_samples: 5            # ...of at least this many readings (the dVRK publishes at 100 Hz or more)...
  still_position_mm: 0.5          # ...refused (the person is asked again) if a reading strays farther from the mean...
  still_rotation_deg: 0.57295779513082  # ...or turns more than this (10 mrad)

envelope:                # motion safety: the tool commands no motion outside this (README, "Calibrating a real dVRK")
  # joint_lower/upper narrow the arm model's limits (kinematics/dvrk_kinematics.h, which always
  # apply); the tip box is relative to the arm's RCM (B while no base frame is set), metres, on the
  # nominal forward kinematics of the joints, so a base frame set in the dVRK does not move it;
  # speeds bound every step. Every goal and every point of the path to it is checked before anything
  # is published.
  PSM1:                           # PSMs are commanded only to park after their touches
    joint_lower: [-1.588, -0.925, 0, -4.538, -1.396, -1.396]
    joint_upper: [1.588, 0.925, 0.24, 4.538, 1.396, 1.396]
    tip_box_min_m: [-0.25, -0.25, -0.25]
    tip_box_max_m: [0.25, 0.25, 0.25]
    max_revolute_speed_deg_s: 20
    max_prismatic_speed_mm_s: 20
    max_tip_speed_mm_s: 50
  PSM2:
    joint_lower: [-1.588, -0.925, 0, -4.538, -1.396, -1.396]
    joint_upper: [1.588, 0.925, 0.24, 4.538, 1.396, 1.396]
    tip_box_min_m: [-0.25, -0.25, -0.25]
    tip_box_max_m: [0.25, 0.25, 0.25]
    max_revolute_speed_deg_s: 20
    max_prismatic_speed_mm_s: 20
    max_tip_speed_mm_s: 50
  ECM:                            # the ECM turns the camera a little about its RCM for AX = XB
    joint_lower: [-0.35, -0.35, 0, -0.5]
    joint_upper: [0.35, 0.35, 0.05, 0.5]
    tip_box_min_m: [-0.05, -0.05, -0.06]
    tip_box_max_m: [0.05, 0.05, 0.06]
    max_revolute_speed_deg_s: 10
    max_prismatic_speed_mm_s: 10
    max_tip_speed_mm_s: 20

board:                   # the calibration board (../shared/method.md, "The cell"; calib/board.h)
  aruco_dictionary: DICT_4X4_50
  marker_id: 0
  marker_size_m: 0.03
  dot_radius_m: 0.05
  above_height_m: 0.03
  dot_angles_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  # With the stereo endoscope, a ChArUco patch of side marker_size_m in place of the single marker
  # (docs/dataset-format.md, "board"; README, "The ChArUco patch"):
  # pattern: charuco
  # charuco_squares: 6
  # charuco_marker_size_m: 0.00375

adapter: {p_KA_m: [0, 0, 0.03]}  # the ECM touching adapter's tip A, as designed, in the straight scope's tip frame K0 (z along the shaft)

# The endoscope on the ECM: straight, 30_up or 30_down, as the dVRK console is configured (the ECM's
# endoscope type turns its tip frame K by -30 / +30 degrees about x: mtsIntuitiveResearchKitECM.cpp,
# set_endoscope_type). Recorded in the dataset and applied to the ECM model and to the adapter
# (the dataset's X_KA is p_KA_m turned into K). No default: when absent, record asks; with --auto
# or without a terminal it refuses.
# endoscope: straight

procedure:
  command_ecm: false              # interactive mode: true commands the ECM to the poses below (inside the envelope), false asks the person
  command_park: false             # interactive mode: true parks the PSMs at park_jp, false asks the person to move them out of view
  # --auto always commands both.
  park_jp:                        # PSM joints after touching, out of the camera's view
    PSM1: [0, 0, 0, 0, 0, 0]
    PSM2: [0, 0, 0, 0, 0, 0]
  ecm_calibration_jp: [0, 0, 0, 0]  # ECM joints (yaw, pitch, insertion m, roll) of capture 0
  # Further ECM poses for AX = XB: rotations about non-parallel axes, inside the envelope.
  ecm_further_jp: [[0.12, 0, 0, 0.2], [0, 0.12, 0, -0.2], [-0.1, -0.08, 0.02, 0.3], [0.08, -0.12, 0, -0.3]]

# The ChArUco session (the practitioner's AX = XB baseline; README, "Calibrating a real dVRK"): after
# the touching procedure, the person lays the target where the camera sees it, and the ECM goes
# through `captures` poses chosen by rig/charuco_poses.h's rule (rotations spread over the ECM's
# envelope, roll included, the target whole in view on the nominal kinematics), each checked against
# the envelope before it is commanded; at each, the ECM still (the still window) and one colour
# frame (images/charuco_NNN.png, charuco_captures.csv). The plan is checked before the touching
# starts: a target out of view or too few poses is refused then, with nothing moved.
charuco:
  captures: 0                     # 0: no session; 3 to 100 poses
  aruco_dictionary: DICT_5X5_100  # the target as printed (OpenCV 4.6 CharucoBoard; calib/charuco_target.h)
  squares_x: 8
  squares_y: 6
  square_length_m: 0.025
  marker_length_m: 0.0185
  # Needed with captures > 0, no default (each lab measures its own; a few cm and degrees do):
  # where the target lies, its frame T (the chessboard's outer corner at the drawing's top left, x
  # along squares_x, z into the print) in the ECM's base frame Bk (its RCM), R = Rz Ry Rx; e.g.
  # lying face up 0.247 m below the RCM:
  # p_BkT_m: [-0.1, 0.075, -0.247]
  # rpy_BkT_deg: [180, 0, 0]
  # and the camera's optical frame C (OpenCV axes) on the straight scope's tip frame K0, as the
  # mount is designed:
  # p_K0C_m: [0.1, 0, -0.12]
  # rpy_K0C_deg: [0, -10, 0]

sim_operator_prefix: /rigidcal_sim  # SIMULATION ONLY (--auto against rigidcal sim-node): the simulated operator's topics
