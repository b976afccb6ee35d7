# rigidcal export (easy_handeye, eye on hand): the camera on the ECM tip, hand-eye method rigidcal,
# camera axes: the OpenCV optical frame (x right, y down, z forward).
parameters:
  namespace: /rigidcal_eye_on_hand/
  eye_on_hand: true
  robot_base_frame: ECM_base
  robot_effector_frame: ECM
  tracking_base_frame: camera_color_optical_frame
  tracking_marker_frame: aruco_marker
  freehand_robot_movement: false
transformation:
  x: 0.025
  y: 0.0
  z: -0.15
  qx: 0.02617694830787313
  qy: 0.0
  qz: 0.0
  qw: 0.9996573249755573
