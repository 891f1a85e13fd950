"""`catkinpy make` on workspaces of 1, 10 and 100 packages: a full make
(build/ and devel/ removed first), a no-op make (nothing changed) and a make
after one node source was edited (the learner's loop).

Targets: 1 package full < 0.3 s, no-op < 0.15 s; 100 packages full < 2 s,
no-op < 0.3 s; the cost per package at 100 no more than twice that at 10
(time grows no faster than linearly).
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from benchmarks.results import Result, Timing, catkinpy_argv, measure, repeat_count, run_command

NODE = '''\
"""A node like the tutorial's: subscribes to images, publishes brightness."""

import rclpy
from rclpy.node import Node
from sensor_msgs.msg import Image
from std_msgs.msg import UInt8


class ExampleNode(Node):
    def __init__(self) -> None:
        super().__init__("example_node")
        self.declare_parameter("print_brightness", False)
        self.publisher = self.create_publisher(UInt8, "~/brightness", 1)
        self.create_subscription(Image, "/camera/rgb/image_raw", self.on_image, 10)

    def on_image(self, image: Image) -> None:
        data = bytes(image.data)
        value = sum(data) // len(data) if data else 0
        if self.get_parameter("print_brightness").value:
            self.get_logger().info(f"Brightness: {value}")
        self.publisher.publish(UInt8(data=value))


def main() -> None:
    rclpy.init()
    node = ExampleNode()
    try:
        rclpy.spin(node)
    except KeyboardInterrupt:
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
'''


COUNTS = (1, 10, 100)


def _package(src: Path, name: str, deps: list[str]) -> None:
    folder = src / name
    (folder / "src").mkdir(parents=True)
    depends = "".join(f"  <depend>{dep}</depend>\n" for dep in deps)
    (folder / "package.xml").write_text(
        '<?xml version="1.0"?>\n<package format="2">\n'
        f"  <name>{name}</name>\n  <version>0.0.0</version>\n"
        f"  <description>The {name} package</description>\n"
        '  <maintainer email="learner@example.com">learner</maintainer>\n'
        "  <license>BSD</license>\n  <buildtool_depend>catkin</buildtool_depend>\n"
        f"{depends}</package>\n"
    )
    (folder / "CMakeLists.txt").write_text(
        f"cmake_minimum_required(VERSION 3.0.2)\nproject({name})\n"
        "find_package(catkin REQUIRED COMPONENTS rclpy)\ncatkin_package()\n"
        "add_executable(${PROJECT_NAME}_node src/node.py)\n"
    )
    (folder / "src" / "node.py").write_text(NODE)


def make_workspace(root: Path, count: int) -> Path:
    """A workspace of `count` packages; package i depends on package i // 2."""
    src = root / "src"
    src.mkdir(parents=True)
    for index in range(count):
        deps = ["rclpy", "std_msgs", "sensor_msgs"]
        if index:
            deps.append(f"pkg_{index // 2:03d}")
        _package(src, f"pkg_{index:03d}", deps)
    return root


def measure_make(count: int, repeat: int) -> dict[str, Timing]:
    """Timings of a full make, a no-op make and a make after one node edit."""
    with tempfile.TemporaryDirectory(prefix="catkinpy-bench-") as tmp:
        ws = make_workspace(Path(tmp) / "ws", count)
        make = run_command([*catkinpy_argv(), "make"], cwd=ws)
        node = ws / "src" / "pkg_000" / "src" / "node.py"

        def clean() -> None:
            shutil.rmtree(ws / "build", ignore_errors=True)
            shutil.rmtree(ws / "devel", ignore_errors=True)

        def edit() -> None:
            node.write_text(node.read_text() + "\n")

        return {
            "full": measure(make, repeat, prepare=clean),
            "no-op": measure(make, repeat),
            "one edit": measure(make, repeat, prepare=edit),
        }


def run() -> list[Result]:
    figures = {count: measure_make(count, repeat_count(10 if count < 100 else 5))
               for count in COUNTS}
    limits = {(1, "full"): 0.3, (1, "no-op"): 0.15, (100, "full"): 2.0, (100, "no-op"): 0.3}
    results = []
    for count, timings in figures.items():
        noun = "package" if count == 1 else "packages"
        for kind, timing in timings.items():
            results.append(
                Result(
                    f"make, {count} {noun}, {kind}",
                    timing.wall,
                    timing.cpu,
                    limit=limits.get((count, kind)),
                )
            )
    # Linear growth: the CPU cost of each package beyond the first, at 100
    # packages, at most twice what it is at 10 (CPU: steadier than wall time).
    first, ten, hundred = (figures[count]["full"].cpu for count in COUNTS)
    per10, per100 = (ten - first) / 9, (hundred - first) / 99
    results.append(
        Result(
            "make full, cpu per extra package @100",
            per100,
            limit=2 * max(per10, 0.001),
            note=f"@10: {per10 * 1000:.2f} ms",
        )
    )
    return results
