format: rigidcal-dataset
version: 1
arms: [PSM1, PSM2, ECM]
board:
  aruco_dictionary: DICT_4X4_50
  marker_id: 0
  marker_size_m: 0.03
  dot_radius_m: 0.05
  dot_angles_rad: [0, 0.7853981633974483, 1.5707963267948966, 2.356194490192345, 3.141592653589793, 3.9269908169872414, 4.71238898038469, 5.497787143782138]
  above_height_m: 0.03
ecm_adapter:
  X_KA:
    matrix:
      - [1, 0, 0, 0]
      - [0, 1, 0, 0]
      - [0, 0, 1, 0.012]
      - [0, 0, 0, 1]
    translation_m: [0, 0, 0.012]
    quaternion_xyzw: [0, 0, 0, 1]
camera: camera.yaml
provenance:
  generator: "rigidcal synthesize (analytic stand-in, no rendering)
  version: 0.1.0
  source_revision: 3db88799ef62-dirty
  seed: 7
  noise:
    touch_sigma_m: 5e-04
    marker_lateral_sigma_m: 1e-04
    marker_depth_sigma_m: 0.001
    marker_tilt_sigma_rad: 0.008726646259971648
    marker_roll_sigma_rad: 0.0017453292519943296
    ecm_position_sigma_m: 1e-04
    ecm_rotation_sigma_rad: 0.00034906585039886593
  predicted:
    touch_fle_m: 0.0008660254037844386
  ecm_motions: 4
  ecm_motion_rad: 0.17453292519943295
