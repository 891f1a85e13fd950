title: Write your first node
stage: basic
files:
  - launch/tutorial_pkg_node.launch
uncomment_executable: true
checks:
  - package_exists: tutorial_pkg
  - executable: {package: tutorial_pkg, name: tutorial_pkg_node}
  - make_passes
  - node_in_graph: {run: [tutorial_pkg, tutorial_pkg_node], name: /example_node}
  - launch_file: {name: tutorial_pkg_node.launch, nodes: [/tutorial_pkg_node]}
