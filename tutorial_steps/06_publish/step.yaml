title: Publish to a topic
stage: publish
uncomment_executable: true
checks:
  - executable: {package: tutorial_pkg, name: tutorial_pkg_node}
  - make_passes
  - node_in_graph: {run: [tutorial_pkg, tutorial_pkg_node], name: /example_node}
  - topic: {name: /example_node/brightness, type: std_msgs/msg/UInt8, equals: camera_brightness}
  - prints:
      pattern: "Brightness: (\\d+)"
      equals: camera_brightness
      args: ["_print_brightness:=true"]
