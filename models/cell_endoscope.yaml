# The simulated dVRK cell with the da Vinci stereo endoscope as its camera, in place of the
# RealSense D435 (models/cell.yaml): `rigidcal simulate --config models/cell_endoscope.yaml`. The
# keys and units are cell.yaml's (sim/config.h); a key absent here takes the compiled default,
# which is cell.yaml's. Frames as in calib/frames.h. Every noise knob at 0 gives exact data.
#
# The endoscope works at 100-200 mm from the tissue (facts.md, "Stereo endoscopes": the PSMs'
# remote centres sit 0.13-0.18 m from the camera in dvrk_camera_registration's samples), where its
# view is small: about 149 x 119 mm at the calibration pose's 120 mm (1280 x 1024 px, fx 1035 px).
# The board is scaled to that view: the dot circle and the marker shrink to fit it.

cell:
  board:
    aruco_dictionary: DICT_4X4_50 # as the RealSense board's (and dvrk_camera_registration's marker)
    marker_id: 0
    marker_size_m: 0.015          # 129 px wide at 120 mm (fx 1035): dvrk_camera_registration's
                                  # markers are 10-25 mm (facts.md)
    dot_radius_m: 0.035           # R: the dots 35 mm from the centre, 302 px at 120 mm, inside
                                  # the view's 59 mm half-height
    above_height_m: 0.02          # the point above the board
    dot_angles_deg: [0, 45, 90, 135, 180, 225, 270, 315]
    # The ChArUco patch in place of the single marker (calib/board.h; README, "The ChArUco
    # patch"): these three keys and marker_size_m 0.03 print a 30 mm patch of 6 x 6 squares of
    # 5 mm (43 px at 120 mm), DICT_4X4_50 markers of 3.75 mm, 25 corners inside the dots' circle.
    # pattern: charuco
    # charuco_squares: 6
    # charuco_marker_size_m: 0.00375
  board_size_m: 0.15              # side of the square white board (wider than the view)
  dot_diameter_m: 0.003           # printed dots (26 px at 120 mm)
  ring_outer_diameter_m: 0.015    # the ring of benchmark 1 (found by stereo: bench/bench.h)
  ring_tube_diameter_m: 0.003
  psm1_marker_diameter_m: 0.006
  # The ring locations: a 3 x 3 grid in the view from the calibration pose.
  ring_locations_m: [[-0.035, 0.035], [0, 0.035], [0.035, 0.035], [-0.035, 0], [0, 0], [0.035, 0], [-0.035, -0.035], [0, -0.035], [0.035, -0.035]]
  arms:
    PSM1: {rcm_m: [0, -0.1, 0.09], vertical: false, yaw_deg: 0}
    PSM2: {rcm_m: [0, 0.1, 0.09], vertical: false, yaw_deg: 0}
    # The ECM's RCM 0.22 m above the board: at the calibration pose's insertion of 0.10 m its tip
    # (and the eyes) look down at the board from 119.3 mm (the tip 0.7 mm past the insertion).
    ECM: {rcm_m: [0, 0, 0.22], vertical: true, yaw_deg: 0}
  # The left eye (the camera frame C) on the ECM tip K: at the endoscope's tip, half the baseline
  # to the left of its axis, looking along it (the right eye is at +baseline_m along C's x, so
  # the two straddle the axis).
  camera_mount: {p_KC_m: [-0.00215, 0, 0], rpy_KC_deg: [0, 0, 0]}
  # The practitioner's AX = XB baseline (as models/cell.yaml's), its ChArUco target scaled to this
  # view as cell.yaml's is to the D435's: 64 x 48 mm (43 x 40 % of the view at 119.3 mm; the D435's
  # is 39 x 52 %), 35 corners, each square 69 px wide in the left eye, the markers' 5 x 5 cells
  # 7 px (8 mm squares are an ordinary laser print). On the board, centred on W, only while its
  # session runs; the left eye takes its frames.
  charuco:
    aruco_dictionary: DICT_5X5_100
    squares_x: 8
    squares_y: 6
    square_length_m: 0.008
    marker_length_m: 0.0059         # 74 % of the square, as cell.yaml's
    p_WT_m: [-0.032, 0.024, 0.003]  # the chessboard centred on W, on the plate's top
    yaw_deg: 0
  adapter: {p_KA_m: [0, 0, 0.03]}   # the touching adapter's tip A on K (taken off before the
                                    # captures: the simulated endoscope does not render it)

camera:
  # The Xi's scope as the SCARED dataset gives it (facts.md, "Stereo endoscopes"; no published
  # figures for the Classic or Si scopes): 1280 x 1024 per eye (the DeckLink's crop of the
  # HD sensors), fx 1035 px (published 1035-1087): fovy = 2 atan(512 / 1035) = 52.641915 deg,
  # horizontal FOV 63.5 deg; baseline 4.3 mm (published 4.14-4.36 mm).
  model: stereo_endoscope
  width_px: 1280
  height_px: 1024
  fovy_deg: 52.641915
  baseline_m: 0.0043

noise:
  # Arms: as models/cell.yaml (facts.md, "dVRK accuracy"; the modelling choices stated there).
  kinematic_error_mean_mm: 1.02
  joint_noise_rad: 7.7e-06
  joint_noise_m: 1.3e-06
  base_position_jitter_mm: 10
  base_rotation_jitter_deg: 1
  touch_placement_mm: 0.25
  adapter_tolerance_mm: 0.1
  hysteresis_touch_mm: 0.3
  hysteresis_reach_mm: 0.5
  servo_repeatability_mm: 0.1
  touch_bias_mm: 0.3
  board_print_scale: 0.001
  # The D435's depth knobs: unused by the stereo endoscope, which has no depth image (its stereo
  # depth is computed from the two eyes by the calibration, calib/stereo_marker.h).
  depth_subpixel: 0.08
  depth_focal_px: 640
  depth_baseline_m: 0.05
  depth_scale_bias: -0.002
  depth_quantisation_mm: 1
  disparity_search_px: 126
  grazing_margin_deg: 5
  depth_edge_jump_mm: 10
  # Each eye's colour noise, 8-bit levels, 1 sigma per channel (as the D435's: a modelling choice)
  color_noise_sigma: 2
  # The camera's systematic errors: not modelled for the stereo endoscope yet (must be 0).
  depth_ripple_mm: 0
  depth_ripple_length_px: 200
  depth_edge_window_px: 0
  depth_drift_mm: 0
  color_depth_extrinsic_mm: 0
  color_depth_extrinsic_deg: 0
  intrinsics_focal_px: 0
  intrinsics_principal_px: 0
  intrinsics_k1: 0
  # The stereo calibration's error: the right eye's rows this many px below the left's at the image
  # centre (the true right eye turned about its x axis). facts.md: below 0.1 px is ideal, about
  # 1.3 px was reported on an old scope; no typical figure is published, so the default is a
  # calibration at the ideal bound (assumption), and examples/sweeps/stereo_epipolar_px.yaml sweeps
  # it to the old scope's 1.3 px.
  stereo_epipolar_px: 0.1
  # The optics' blur: each eye's image blurred by a Gaussian of this sigma, px, before its colour
  # noise. No figure is published for the da Vinci scopes: 0, and examples/sweeps/lens_blur_px.yaml
  # sweeps it to 2 px.
  lens_blur_px: 0
  # What the rendered eyes lack: their marker corners are about 0.002 px off (the rows' disagreement
  # between the eyes), a real camera's 0.05-0.1 px (facts.md). Each eye's image displaced by a
  # smooth random field of this RMS per axis, px (32 px correlation, drawn per capture and eye;
  # sim/stereo_camera.h) stands in for what does it in a real one (the calibration's residual
  # distortion, the print's edges, the light). At 0.1 px the corners are about 0.07 px off per
  # coordinate (0.6-0.8 of the level: sim/test/stereo_camera_test.cc), the middle of facts.md's
  # band. A stand-in, not a measured source: examples/sweeps/image_warp_px.yaml sweeps it from the
  # renderer's floor (0) to 0.3 px.
  image_warp_px: 0.1

procedure:
  # ECM joints (yaw rad, pitch rad, insertion m, roll rad): capture 0 looks down at the board from
  # 0.12 m; the further poses turn about non-parallel axes (AX = XB), the marker staying in view.
  ecm_calibration_jp: [0, 0, 0.1, 0]
  ecm_further_jp: [[0.12, 0, 0.1, 0.2], [0, 0.12, 0.1, -0.2], [-0.1, -0.08, 0.12, 0.3], [0.08, -0.12, 0.1, -0.3]]
  # The ChArUco session: 15 poses by rig/charuco_poses.h's rule, the simulated lab's envelope
  # (rig/ros/record.yaml's) moved along the shaft to this insertion (scenarios/simulate.cc).
  charuco_captures: 15
  park_jp:
    PSM1: [0, 0, 0, 0, 0, 0]
    PSM2: [0, 0, 0, 0, 0, 0]
