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
  # _print_brightness:=true: a node of a later step prints only when asked (a
  # node of this step ignores it), so `tutorial next` does not send it back here.
  - prints: {pattern: "Brightness: (\\d+)", equals: camera_brightness, args: ["_print_brightness:=true"]}
  - launch_file: {name: tutorial_2.launch, nodes: [/camera, /tutorial_pkg_node]}
