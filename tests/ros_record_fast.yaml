# rigidcal record's configuration for the ROS end-to-end test against rigidcal sim-node
# (tests/ros_end_to_end.sh): rig/ros/record.yaml's defaults except faster motions, so that the
# test's parking and ECM moves take seconds, not a minute. Every motion is still planned, checked
# against the envelope and stepped below these limits. Not for a real robot.
envelope:
  PSM1: {max_revolute_speed_deg_s: 90, max_prismatic_speed_mm_s: 100, max_tip_speed_mm_s: 200}
  PSM2: {max_revolute_speed_deg_s: 90, max_prismatic_speed_mm_s: 100, max_tip_speed_mm_s: 200}
  ECM: {max_revolute_speed_deg_s: 60, max_prismatic_speed_mm_s: 100, max_tip_speed_mm_s: 200}
endoscope: straight   # the simulated ECM's (sim/: the straight scope's tip frame)
