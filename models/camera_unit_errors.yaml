# The default cell (models/cell.yaml) with the camera's systematic errors (sim/camera_error.h) at a
# typical unit's level, each from its comment in cell.yaml: the cell of every error source at once,
# which the canonical error budget (results/budget/, `rigidcal budget --config
# models/camera_unit_errors.yaml`) is measured on. cell.yaml keeps them at 0 until the error
# theory that the accuracy tests use models them.
noise:
  depth_ripple_mm: 0.5            # RMS of the correlated depth error, fixed per unit (assumption)
  depth_edge_window_px: 10        # the stereo window, about 4 mm at 0.37 m (facts.md)
  depth_drift_mm: 0.3             # per-capture depth offset, 1 sigma (assumption)
  color_depth_extrinsic_mm: 0.5   # factory depth-to-colour translation error, 1 sigma per axis (assumption)
  color_depth_extrinsic_deg: 0.1  # its rotation error, 1 sigma per axis (assumption)
  intrinsics_focal_px: 5          # fx, fy off camera.yaml's, 1 sigma (assumption: 0.5 % of 920 px)
  intrinsics_principal_px: 3      # cx, cy off camera.yaml's, 1 sigma (assumption)
  intrinsics_k1: 0.02             # radial distortion camera.yaml lacks, 1 sigma (assumption)
