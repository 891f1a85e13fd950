from_file:
  gain: 0.5
  name: camera
