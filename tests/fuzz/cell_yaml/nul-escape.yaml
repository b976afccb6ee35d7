camera:
  model: "rgbd\u0000d435"
