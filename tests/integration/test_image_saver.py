"""image_view's image_saver as a real process, fed by the simulated camera or
by images this test publishes: every frame or one per ~save call, the ROS 1
file names, encodings, unwritable folders and bad parameters."""

from __future__ import annotations

import os
import re
import signal
import subprocess
from pathlib import Path
from typing import Any

import numpy
import pytest
from PIL import Image as PillowImage

from tests.support.bundled import assert_quiet_exit, camera_argv, saver_argv
from tests.support.cli import CATKINPY
from tests.support.graph import GraphProbe
from tests.support.procs import ProcessGroup, wait_for

pytestmark = [pytest.mark.ros, pytest.mark.timeout(60)]


def images_in(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.suffix in (".jpg", ".png"))


def call_save(graph: GraphProbe) -> None:
    from std_srvs.srv import Empty

    graph.call("/image_saver/save", Empty, Empty.Request())


def test_saves_every_frame_with_the_default_name(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    procs.start(camera_argv(pattern="constant", brightness=77, rate=20))
    saver = procs.start(saver_argv(), cwd=tmp_path)
    saver.wait_output(r"Saved image left0002\.jpg", timeout=15)
    names = [p.name for p in images_in(tmp_path)]
    assert names[:3] == ["left0000.jpg", "left0001.jpg", "left0002.jpg"]
    with PillowImage.open(tmp_path / "left0000.jpg") as image:
        assert image.format == "JPEG"
        assert image.size == (640, 480)
        assert abs(numpy.asarray(image).mean() - 77) < 1
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")], "temporary files left"
    umask = os.umask(0)
    os.umask(umask)
    assert (tmp_path / "left0000.jpg").stat().st_mode & 0o777 == 0o666 & ~umask
    assert_quiet_exit(saver, signal.SIGTERM)


def _maps_pillow(pid: int) -> bool:
    """Whether process `pid` has Pillow's C core loaded."""
    try:
        maps = Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False
    return "PIL/_imaging." in maps


def test_pillow_is_loaded_before_the_first_save_is_asked_for(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    # Not inside the first save: a save that paid for Pillow came up to 0.5 s
    # later than asked on a busy machine, and the tutorial's check of the frames
    # between two saves counted 83-89 for the node's 100+.
    fmt = str(tmp_path / "shots" / "image%04d.%s")
    saver = procs.start(saver_argv(save_all_image=False, filename_format=fmt))
    graph.wait_for_node("/image_saver")
    wait_for(lambda: _maps_pillow(saver.pid), 20.0, what="image_saver to load Pillow")
    assert not (tmp_path / "shots").exists()


def test_without_save_all_image_each_save_call_saves_the_next_frame(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    from sensor_msgs.msg import Image

    procs.start(camera_argv(pattern="constant", brightness=50, rate=30))
    fmt = str(tmp_path / "shots" / "image%04d.%s")
    # The remap as the tutorial's launch file writes it: from="/image".
    saver = procs.start(
        saver_argv(remap_from="/image", save_all_image=False, filename_format=fmt)
    )
    graph.wait_for_node("/image_saver")
    graph.collect("/camera/rgb/image_raw", Image, 10)  # frames flow, nothing is saved
    graph.wait_for_condition(
        lambda: graph.node.count_publishers("/camera/rgb/image_raw") == 1
        and graph.node.count_subscribers("/camera/rgb/image_raw") >= 1,
        10, "image_saver subscribed",
    )
    assert not (tmp_path / "shots").exists()
    call_save(graph)
    saver.wait_output(r"Saved image .*image0000\.jpg")
    graph.collect("/camera/rgb/image_raw", Image, 10)
    assert [p.name for p in images_in(tmp_path / "shots")] == ["image0000.jpg"]
    call_save(graph)
    saver.wait_output(r"Saved image .*image0001\.jpg")
    assert len(images_in(tmp_path / "shots")) == 2


def publish_until_saved(graph: GraphProbe, message: Any, folder: Path, qos: Any = 10) -> Path:
    from sensor_msgs.msg import Image

    publisher = graph.node.create_publisher(Image, "/image", qos)
    try:
        def saved() -> list[Path]:
            publisher.publish(message)
            graph.spin_for(0.1)
            return images_in(folder)

        found = wait_for(saved, 15, what=f"an image saved in {folder}")
        assert isinstance(found, list)
        first: Path = found[0]
        return first
    finally:
        graph.node.destroy_publisher(publisher)


def image_message(encoding: str, pixels: numpy.ndarray, bigendian: bool = False) -> Any:
    from sensor_msgs.msg import Image

    message = Image()
    message.height, message.width = pixels.shape[:2]
    message.encoding = encoding
    message.is_bigendian = int(bigendian)
    message.step = pixels.strides[0]
    message.data = pixels.tobytes()
    return message


RGB = numpy.array(
    [[[255, 0, 0], [0, 255, 0], [0, 0, 255], [10, 20, 30]]] * 3, dtype=numpy.uint8
)


@pytest.mark.parametrize(
    ("encoding", "pixels", "target", "expected"),
    [
        ("rgb8", RGB, "bgr8", RGB),
        ("bgr8", RGB[:, :, ::-1].copy(), "bgr8", RGB),
        ("rgba8", numpy.dstack([RGB, numpy.full(RGB.shape[:2], 128, numpy.uint8)]),
         "rgba8", numpy.dstack([RGB, numpy.full(RGB.shape[:2], 128, numpy.uint8)])),
        ("bgra8", numpy.dstack([RGB[:, :, ::-1], numpy.full(RGB.shape[:2], 9, numpy.uint8)]),
         "bgr8", RGB),
        ("mono8", RGB[:, :, 1].copy(), "mono8", RGB[:, :, 1]),
        ("mono16", (RGB[:, :, 0].astype(numpy.uint16) * 250), "mono16",
         RGB[:, :, 0].astype(numpy.uint16) * 250),
    ],
)
def test_encodings_are_written_losslessly_as_png(
    procs: ProcessGroup,
    graph: GraphProbe,
    tmp_path: Path,
    encoding: str,
    pixels: numpy.ndarray,
    target: str,
    expected: numpy.ndarray,
) -> None:
    saver = procs.start(
        saver_argv(image="/image", encoding=target, filename_format=tmp_path / "f%04d.png")
    )
    graph.wait_for_node("/image_saver")
    saved = publish_until_saved(graph, image_message(encoding, pixels), tmp_path)
    with PillowImage.open(saved) as image:
        assert numpy.array_equal(numpy.asarray(image), expected), numpy.asarray(image)
    assert "Traceback" not in saver.output()


def test_the_saves_log_names_each_file_and_the_stamp_of_its_frame(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    # What the tutorial's checks count the camera frames between two saves by.
    log = tmp_path / "saves.log"
    saver = procs.start(saver_argv(image="/image", filename_format=tmp_path / "f%04d.png"),
                        env={**procs.env, "CATKINPY_SAVES_LOG": str(log)})  # fmt: skip
    graph.wait_for_node("/image_saver")
    message = image_message("rgb8", RGB)
    message.header.stamp.sec, message.header.stamp.nanosec = 1234, 567890
    saved = publish_until_saved(graph, message, tmp_path)
    wait_for(lambda: log.is_file() and log.read_text().endswith("\n"), 5, what="the log line")
    assert log.read_text().splitlines()[0] == f"{saved.name} 1234 567890"
    assert "Traceback" not in saver.output()


def test_for_the_checks_save_is_offered_once_frames_come(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    # A check's image_saver: the camera may reach it a second or two after the
    # node asking for saves, and two saves asked for before its first frame
    # made one file; without a frame it offers no ~save, and the tutorial's
    # node (service_is_ready) does not ask.
    fmt = str(tmp_path / "shots" / "image%04d.%s")
    procs.start(saver_argv(save_all_image=False, filename_format=fmt),
                env={**procs.env, "CATKINPY_SAVE_WITH_FRAMES": "1"})  # fmt: skip
    graph.wait_for_node("/image_saver")
    graph.wait_for_condition(lambda: graph.node.count_subscribers("/camera/rgb/image_raw") >= 1,
                             10, "image_saver subscribed")  # fmt: skip
    assert "/image_saver/save" not in graph.services()
    procs.start(camera_argv(pattern="constant", brightness=50, rate=30))
    graph.wait_for_condition(lambda: "/image_saver/save" in graph.services(), 15,
                             "/image_saver/save offered")  # fmt: skip
    call_save(graph)
    wait_for(lambda: len(images_in(tmp_path / "shots")) == 1 if (tmp_path / "shots").is_dir()
             else False, 10, what="one image saved")  # fmt: skip


def test_frames_of_a_best_effort_camera_are_saved(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    """Real camera drivers often publish best effort (sensor data QoS): a
    reliable subscription would get none of their frames."""
    from rclpy.qos import qos_profile_sensor_data

    saver = procs.start(saver_argv(image="/image", filename_format=tmp_path / "f%04d.png"))
    graph.wait_for_node("/image_saver")
    message = image_message("rgb8", RGB)
    saved = publish_until_saved(graph, message, tmp_path, qos_profile_sensor_data)
    with PillowImage.open(saved) as image:
        assert numpy.array_equal(numpy.asarray(image), RGB)
    assert "Traceback" not in saver.output()


def test_unwritable_folder_is_reported_once_and_the_node_keeps_running(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    blocker = tmp_path / "not_a_folder"
    blocker.write_text("a file where a folder should be", encoding="utf-8")
    procs.start(camera_argv(pattern="constant", rate=30))
    saver = procs.start(saver_argv(filename_format=str(blocker / "left%04i.%s")))
    saver.wait_output(r"Couldn't save image .*not_a_folder/left0000\.jpg")
    from sensor_msgs.msg import Image

    graph.collect("/camera/rgb/image_raw", Image, 20)  # ~20 more frames it could not save
    assert len(re.findall(r"Couldn't save image", saver.output())) == 1, saver.output()
    call_save(graph)  # still serving
    assert saver.popen.poll() is None
    assert_quiet_exit(saver, signal.SIGINT)


@pytest.mark.parametrize(
    ("parameters", "message"),
    [
        ({"encoding": "yuv422"}, "unknown encoding 'yuv422'"),
        ({"filename_format": "frame%04d.xyz"}, "unknown image type .xyz"),
        ({"filename_format": "a%db%dc%d.%s"}, "must have at most %04i and %s"),
        ({"save_all_image": "maybe"}, "parameter 'save_all_image' must be true or false"),
    ],
)
def test_bad_parameters_fail_with_one_line(
    parameters: dict[str, str], message: str, ros_env: dict[str, str]
) -> None:
    result = subprocess.run(
        saver_argv(**parameters), env=ros_env, capture_output=True, text=True, timeout=30
    )
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("image_saver: error: ")
    assert message in lines[0]


def test_catkinpy_run_image_saver_as_in_the_tutorial(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    procs.start([*CATKINPY, "run", "astra_launch", "camera", "_rate:=30"], cwd=tmp_path)
    saver = procs.start(
        [*CATKINPY, "run", "image_view", "image_saver", "image:=/camera/rgb/image_raw",
         "_save_all_image:=false", f"_filename_format:={tmp_path}/image%04d.%s"],
        cwd=tmp_path,
    )
    graph.wait_for_node("/image_saver", timeout=20)
    call_save(graph)
    saver.wait_output(r"Saved image .*image0000\.jpg", timeout=20)
    assert [p.name for p in images_in(tmp_path)] == ["image0000.jpg"]
    assert_quiet_exit(saver, signal.SIGTERM)


def test_a_second_run_goes_on_after_the_images_of_the_first(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    procs.start(camera_argv(pattern="constant", brightness=60, rate=20))
    shots = tmp_path / "shots"
    fmt = str(shots / "image%04d.%s")  # the tutorial's image_saver.launch names
    first = procs.start(saver_argv(filename_format=fmt))
    first.wait_output(r"Saved image .*image0002\.jpg", timeout=15)
    assert_quiet_exit(first, signal.SIGINT)
    before = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in images_in(shots)}
    last = max(int(name[5:9]) for name in before)
    second = procs.start(saver_argv(filename_format=fmt))
    second.wait_output(rf"Saved image .*image{last + 2:04d}\.jpg", timeout=15)
    notice = (
        f"{shots}/image{last:04d}.jpg exists: saving from {shots}/image{last + 1:04d}.jpg on, "
        "so that no image is overwritten"
    )
    assert second.output().count(notice) == 1, second.output()
    assert not re.search(rf"Saved image .*image(0000|{last:04d})\.jpg", second.output())
    after = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in images_in(shots)}
    assert {name: after[name] for name in before} == before, "an earlier image was rewritten"
    assert_quiet_exit(second, signal.SIGTERM)


def test_a_format_without_a_count_says_once_that_it_replaces_its_file(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path
) -> None:
    procs.start(camera_argv(pattern="constant", brightness=60, rate=20))
    latest = tmp_path / "latest.jpg"
    latest.write_bytes(b"an earlier picture")
    saver = procs.start(saver_argv(filename_format=latest))
    wait_for(
        lambda: saver.output().count("Saved image ") >= 3, 15, what="three saves of latest.jpg"
    )
    warning = f"filename_format '{latest}' has no count (%04i): each save replaces {latest}"
    assert saver.output().count(warning) == 1, saver.output()
    with PillowImage.open(latest) as image:
        assert image.size == (640, 480)
    assert_quiet_exit(saver, signal.SIGTERM)


def test_a_deleted_parameter_reads_as_its_default(
    procs: ProcessGroup, graph: GraphProbe, tmp_path: Path, ros_env: dict[str, str]
) -> None:
    procs.start(camera_argv(pattern="constant", brightness=60, rate=20))
    saver = procs.start(saver_argv(save_all_image=False), cwd=tmp_path)
    graph.wait_for_node("/image_saver")
    deleted = subprocess.run(
        [*CATKINPY, "param", "delete", "/image_saver/save_all_image"],
        env=ros_env, capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert deleted.returncode == 0, deleted.stderr
    # save_all_image is true by default, as in ROS 1: every frame is saved now.
    saver.wait_output(r"Saved image left0002\.jpg", timeout=15)
    assert "Traceback" not in saver.output()
    assert_quiet_exit(saver, signal.SIGINT)
