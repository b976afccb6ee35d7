# The simulated cell of the ROS end-to-end test (tests/ros_end_to_end.sh), for `rigidcal sim-node`
# and the in-process `rigidcal simulate` it is compared with: models/cell.yaml with the servoed
# motions' backlash and repeatability at zero. With them, where the ECM truly stops depends on the
# path it took there, and record over ROS steps the ECM in many small moves where the in-process
# simulator makes one, so the two would differ by the physics (about 1 mm at the camera), not by the
# transport that the test checks.
noise:
  hysteresis_touch_mm: 0
  hysteresis_reach_mm: 0
  servo_repeatability_mm: 0
