# What made the table beside this file (sweep/README.md). sensor: analytic is the fast mode
# (camera measurements from the analytic sensor model, no rendering); rendered is the MuJoCo
# cell's images through the vision pipeline.
generator: rigidcal sweep
version: 0.1.0
source_revision: a2769d1b1923
config_id: "08493ee27683cdce"
shard: {index: 0, count: 1}
trials_in_shard: 120
total_trials: 120
sensor: rendered
config: |
  seed: 1
  trials: 20
  sensor: rendered
  others: as_configured
  benchmarks: []
  quick_benchmarks: true
  sources:
    stereo_epipolar_px: [0, 0.1, 0.3, 0.6, 1, 1.3]
  cell:
    cell:
      board:
        aruco_dictionary: DICT_4X4_50
        marker_id: 0
        marker_size_m: 0.015
        dot_radius_m: 0.035
        above_height_m: 0.02
        dot_angles_deg: [0, 45, 90, 135, 180, 225, 270, 315]
      board_size_m: 0.15
      dot_diameter_m: 0.003
      ring_outer_diameter_m: 0.015
      ring_tube_diameter_m: 0.003
      psm1_marker_diameter_m: 0.006
      ring_locations_m: [[-0.035, 0.035], [0, 0.035], [0.035, 0.035], [-0.035, 0], [0, 0], [0.035, 0], [-0.035, -0.035], [0, -0.035], [0.035, -0.035]]
      arms:
        ECM: {rcm_m: [0, 0, 0.22], vertical: true, yaw_deg: 0}
        PSM1: {rcm_m: [0, -0.1, 0.09], vertical: false, yaw_deg: 0}
        PSM2: {rcm_m: [0, 0.1, 0.09], vertical: false, yaw_deg: 0}
      camera_mount: {p_KC_m: [-0.00215, 0, 0], rpy_KC_deg: [0, -0, 0]}
      adapter: {p_KA_m: [0, 0, 0.03]}
      charuco:
        aruco_dictionary: DICT_5X5_100
        squares_x: 8
        squares_y: 6
        square_length_m: 0.025
        marker_length_m: 0.0185
        p_WT_m: [-0.1, 0.075, 0.003]
        yaw_deg: 0
    camera: {width_px: 1280, height_px: 1024, fovy_deg: 52.641915, model: stereo_endoscope, baseline_m: 0.0043}
    noise:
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
      depth_subpixel: 0.08
      depth_focal_px: 640
      depth_baseline_m: 0.05
      depth_scale_bias: -0.002
      depth_quantisation_mm: 1
      disparity_search_px: 126
      grazing_margin_deg: 5
      depth_edge_jump_mm: 10
      color_noise_sigma: 2
      depth_ripple_mm: 0
      depth_ripple_length_px: 200
      depth_edge_window_px: 0
      depth_drift_mm: 0
      color_depth_extrinsic_mm: 0
      color_depth_extrinsic_deg: 0
      intrinsics_focal_px: 0
      intrinsics_principal_px: 0
      intrinsics_k1: 0
      stereo_epipolar_px: 0.1
      lens_blur_px: 0
      image_warp_px: 0.1
    procedure:
      ecm_calibration_jp: [0, 0, 0.1, 0]
      ecm_further_jp: [[0.12, 0, 0.1, 0.2], [0, 0.12, 0.1, -0.2], [-0.1, -0.08, 0.12, 0.3], [0.08, -0.12, 0.1, -0.3]]
      charuco_captures: 0
      park_jp:
        PSM1: [0, 0, 0, 0, 0, 0]
        PSM2: [0, 0, 0, 0, 0, 0]
