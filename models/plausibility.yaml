# The plausibility gates' bounds (docs/plausibility.md; scenarios/plausibility.h): what a dVRK cell
# can be, whatever the data say. These are the compiled defaults (a test keeps them equal); pass a
# file of this form to `rigidcal calibrate --plausibility FILE` and `rigidcal evaluate
# --plausibility FILE` to change some (a key left out keeps its default; unknown keys are refused;
# every value must be a finite positive number). Units in the key names.
plausibility:
  # Every touch and capture reading (measured_cp relative to the arm's RCM) at most this far beyond
  # the arm's nominal reach from facts.md's DH table (PSM 0.2335 m, ECM 0.2557 m).
  reach_margin_m: 0.05
  # |p_KC| of every hand-eye estimate: the camera on its mount on the endoscope (the simulated
  # cell's: 0.156 m).
  max_camera_offset_m: 0.5
  # |p_KA|, dataset.yaml's ecm_adapter.X_KA: a touching tip on the endoscope (the cell's: 0.03 m).
  max_adapter_offset_m: 0.1
  # The 3-D RMS touch error assumed when the dataset states a smaller one or none: the dVRK's
  # largest error reaching fiducials (Kwartowitz et al. 2006, facts.md).
  touch_error_m: 0.00272
  # Each arm's all-dots layout residual: RMS at most this times the expected FRE sqrt(1 - 2/N) FLE
  # (Fitzpatrick-West), any one dot at most layout_max_factor times FLE.
  layout_rms_factor: 3
  layout_max_factor: 4
  # The AX = XB estimates' RMS residuals over all capture pairs.
  max_hand_eye_rotation_residual_deg: 5
  max_hand_eye_translation_residual_m: 0.03
  # evaluate without a truth: a disagreement with the selected estimate beyond this many times the
  # predicted errors in quadrature (the arms), or beyond these figures where no prediction exists.
  disagreement_factor: 3
  max_camera_disagreement_m: 0.025
  max_hand_eye_disagreement_m: 0.1
