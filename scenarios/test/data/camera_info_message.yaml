# `rostopic echo -n 1 /camera/color/camera_info` of a RealSense D435 (test input of
# scenarios/test/export_test.cc): the message's flat keys.
header:
  seq: 42
  stamp:
    secs: 1700000000
    nsecs: 0
  frame_id: "camera_color_optical_frame"
height: 720
width: 1280
distortion_model: "plumb_bob"
D: [0.0, 0.0, 0.0, 0.0, 0.0]
K: [921.5, 0.0, 643.2, 0.0, 920.9, 361.8, 0.0, 0.0, 1.0]
R: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
P: [921.5, 0.0, 643.2, 0.0, 0.0, 920.9, 361.8, 0.0, 0.0, 0.0, 1.0, 0.0]
binning_x: 0
binning_y: 0
roi:
  x_offset: 0
  y_offset: 0
  height: 0
  width: 0
  do_rectify: False
---
