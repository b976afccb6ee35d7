# The simulated cell of the ROS end-to-end test (tests/ros_end_to_end.sh), for `rigidcal sim-node`
# and the in-process `rigidcal simulate` it is compared with: models/cell.yaml with the servoed
# motions' backlash and repeatability at zero. With them, where the ECM truly stops depends on the
# path it took there, and record over ROS steps the ECM in many small moves where the in-process
# simulator makes one, so the two would differ by the physics (about 1 mm at the camera), not by the
# transport that the test checks. The camera's intrinsics error is at zero too: the test bounds
# refined_charuco's X_KC against the truth by the ECM's kinematic error alone (tests/ros_end_to_end.sh),
# and with the nominal intrinsics off the true camera's (models/cell.yaml: focal 5 px, principal
# point 3 px, k1 0.02) its reprojection refinement is biased by them (5.0 mm, 0.86 degrees on seed
# 7), which no theory here predicts yet. The depth drift is at zero as well: it is drawn per
# rendered frame, sim-node renders at 2 Hz and record takes whichever frame follows the ECM's
# arrival, so the two runs' capture 0 would carry different drifts (0.3 mm each, 1 sigma) and the
# comparison would measure them (0.79 mm of camera difference seen), not the transport.
noise:
  hysteresis_touch_mm: 0
  hysteresis_reach_mm: 0
  servo_repeatability_mm: 0
  intrinsics_focal_px: 0
  intrinsics_principal_px: 0
  intrinsics_k1: 0
  depth_drift_mm: 0
