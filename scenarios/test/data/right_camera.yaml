# The right camera of a stereo endoscope as cameracalibrator.py writes it (test input of
# scenarios/test/export_test.cc): R is the rectification rotation, P[0][3] = Tx = -fx * B with
# B = 4.3 mm (../shared/facts.md, "Stereo endoscopes").
image_width: 1280
image_height: 1024
camera_name: right
camera_matrix:
  rows: 3
  cols: 3
  data: [1035.2, 0, 641.3, 0, 1034.8, 509.7, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.31, 0.12, 0.0004, -0.0002, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [0.99995, 0.0087, -0.0051, -0.00872, 0.99995, -0.0042, 0.00506, 0.00424, 0.99998]
projection_matrix:
  rows: 3
  cols: 4
  data: [1012.5, 0, 655.1, -4.35375, 0, 1012.5, 512.4, 0, 0, 0, 1, 0]
