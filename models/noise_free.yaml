# The default cell (models/cell.yaml) with every noise knob at zero: exact data. What remains in the
# results is the renderer's, the detector's and the methods' own error (rigidcal simulate --config
# models/noise_free.yaml). The base placement jitter is a noise knob too: the true bases are then the
# design ones.
noise:
  kinematic_error_mean_mm: 0
  joint_noise_rad: 0
  joint_noise_m: 0
  base_position_jitter_mm: 0
  base_rotation_jitter_deg: 0
  touch_placement_mm: 0
  adapter_tolerance_mm: 0
  hysteresis_touch_mm: 0
  hysteresis_reach_mm: 0
  servo_repeatability_mm: 0
  touch_bias_mm: 0
  board_print_scale: 0
  depth_subpixel: 0
  depth_scale_bias: 0
  depth_quantisation_mm: 0
  grazing_margin_deg: 0
  depth_edge_jump_mm: 0
  color_noise_sigma: 0
  depth_ripple_mm: 0
  depth_edge_window_px: 0
  depth_drift_mm: 0
  color_depth_extrinsic_mm: 0
  color_depth_extrinsic_deg: 0
  intrinsics_focal_px: 0
  intrinsics_principal_px: 0
  intrinsics_k1: 0
  stereo_epipolar_px: 0
  lens_blur_px: 0
  image_warp_px: 0
