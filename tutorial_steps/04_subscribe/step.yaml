title: Subscribe to a topic
stage: subscribe
files:
  - launch/tutorial_2.launch
uncomment_executable: true
checks:
  - executable: {package: tutorial_pkg, name: tutorial_pkg_node}
  - make_passes
  - node_in_graph: {run: [tutorial_pkg, tutorial_pkg_node], name: /example_node}
  - subscribes: {name: /camera/rgb/image_raw, type: sensor_msgs/msg/Image}
  - prints: {pattern: "Brightness: (\\d+)", equals: camera_brightness}
  - launch_file: {name: tutorial_2.launch, nodes: [/camera, /tutorial_pkg_node]}
