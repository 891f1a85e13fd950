"""The learner's mistakes (issue 12), each a node file written as a learner
would write it (tests/tutorial_corpus/wrong/), run through the checks of its
step: the ✗ lines and their hints are asserted verbatim, in order, and no
other check fails. Right nodes in three styles (tests/tutorial_corpus/right/:
functions with spin_once, a class with other names, module globals with a
timer) pass every step.

One workspace (the reference files of every step) per test worker; each case
puts its node file in place. In the expected texts, {source} is that node
file, {byte} the value of the camera's first byte, {n} a measured number.
A node that crashes on its first image races the checks: which check sees
it first varies, so those cases (first_only) assert the first ✗ only, a
line starting with "*" may begin with any check's expectation, and a case
may list alternatives for it.
"""

from __future__ import annotations

import re
import shutil
from dataclasses import dataclass
from pathlib import Path

import pytest

from catkinpy.bundled.camera_frames import noise_frame
from catkinpy.tutorial.apply import apply_step
from catkinpy.tutorial.checks import run_checks
from catkinpy.tutorial.result import CheckResult
from catkinpy.tutorial.session import CAMERA_SIZE
from catkinpy.tutorial.steps import NODE_FILE, find_step, load_steps

pytestmark = [pytest.mark.ros, pytest.mark.timeout(120)]

CORPUS = Path(__file__).resolve().parent.parent / "tutorial_corpus"
STEPS = load_steps()
# The corpus is the "Creating nodes" tutorial's nodes (steps 3-8); the
# extension steps after it have their cases in test_tutorial_steps.py.
TUTORIAL = [step for step in STEPS if step.number <= 8]
# The right nodes also drive the simulated ROSbot to the light, each its own
# way: step 10 judges that (it needs no message package of their own).
DRIVING = [step for step in STEPS if step.id == "10_drive_to_light"]
BRIGHTNESS = 123  # the camera's average; its bytes are 59 and 187
FIRST_BYTE = noise_frame(int(CAMERA_SIZE[0]) * int(CAMERA_SIZE[1]) * 3, BRIGHTNESS)[0]

DEADLOCK = (
    "{source}:%d calls a client's blocking call(), which waits for the reply on the thread "
    "that should receive it: a deadlock (rclpy's executor runs every callback on that one "
    "thread). Use call_async(request), which returns at once"
)
SAVES_2 = (
    "image_saver should save 2 images at your node's request, more than 100 camera frames "
    "apart, but "
)
SAVED_IMAGES = '/example_node/saved_images (std_srvs/srv/Trigger) should answer "Saved images: '
BRIGHTNESS_TOPIC = (
    "/example_node/brightness should publish std_msgs/msg/UInt8 with data = 123 (the camera's "
    "brightness), but "
)
BRIGHTNESS_STUCK = BRIGHTNESS_TOPIC + "your node answers no request (it is stuck)"
PRINTS = 'run with _print_brightness:=true, the node should print "Brightness: '
PRINTS_STUCK = (
    PRINTS + '123" (the camera\'s brightness), but your node answers no request (it is stuck)'
)
SUBSCRIBES = (
    "/example_node should subscribe to /camera/rgb/image_raw (sensor_msgs/msg/Image), but "
)
NO_IMAGE = (
    PRINTS + "N\" (the camera's brightness): not checked, your node gets no camera image "
    "(see above)", None,
)  # fmt: skip
LAUNCH_NOT_STARTED = (
    "tutorial_pkg/launch/tutorial_pkg_node.launch should load and start /tutorial_pkg_node, "
    "but /tutorial_pkg_node cannot start while your node does not run (see above)",
    "the launch file is right: fix the node, then check again",
)
UNDECLARED = (
    "*, but your node stopped at {source}:%d: it reads the parameter print_brightness without "
    "declaring it first (ParameterNotDeclaredException)",
    'declare it once, where the node is set up, before it is read: %s.declare_parameter('
    '"print_brightness", False)',
)


Line = tuple[str, str | None]  # (✗ line, hint)

# What the parameter check says when it asks before the node crashed.
NOT_DECLARED = (
    "/example_node should declare the parameter print_brightness, but it declares none of its "
    "own",
    'declare it once, where the node starts: self.declare_parameter("print_brightness", False) '
    "(or node.declare_parameter(...) on the node you created)",
)


@dataclass(frozen=True)
class Case:
    file: str  # under wrong/
    step: str
    failures: tuple[Line, ...]  # every ✗ of the step, in order
    first_only: bool = False  # assert the first ✗ only (a crash racing the checks)
    alternatives: tuple[Line, ...] = ()  # for the first ✗


CASES: dict[str, Case] = {
    # Stuck from its first save on, 0.5 s after it starts: the brightness check
    # before the saves may see a message first, or find the node stuck already.
    "1 blocking client.call in the image callback": Case(
        "blocking_call_in_callback", "07", ((
            SAVES_2 + "after its first save your node stopped answering any request "
            "(it is stuck)", DEADLOCK % 28,
        ),), first_only=True, alternatives=((BRIGHTNESS_STUCK, DEADLOCK % 28),),
    ),
    "1 blocking client.call in the spin_once loop, as the C++ loop does": Case(
        "blocking_call_in_loop", "07", ((
            SAVES_2 + "after its first save your node stopped answering any request "
            "(it is stuck)", DEADLOCK % 34,
        ),), first_only=True, alternatives=((BRIGHTNESS_STUCK, DEADLOCK % 34),),
    ),
    # Checked at step 5: stuck before the parameter check (0.5 s after its first
    # frame at 200 Hz), or after it and then when the parameter is set; said
    # so, not "declares none of its own" or "declare the parameter first". When
    # the camera found the node late, stuck only once those checks passed: then
    # the run with _print_brightness:=true stops printing after 101 lines.
    "1 blocking client.call in the image callback, at step 5": Case(
        "blocking_call_in_callback", "05", ((
            "/example_node should declare the parameter print_brightness, but your node "
            "answers no request (it is stuck)", DEADLOCK % 28,
        ),), first_only=True, alternatives=((
            "after catkinpy param set /example_node/print_brightness true the node should "
            'print "Brightness: N", but your node answers no request (it is stuck)',
            DEADLOCK % 28,
        ), (PRINTS_STUCK, DEADLOCK % 28)),
    ),
    # Counting and saving only while it prints: the run without parameters
    # never saves, the run with _print_brightness:=true is stuck at its first.
    "1 the save indented under the print, at step 5": Case(
        "save_in_print_branch", "05", ((PRINTS_STUCK, DEADLOCK % 26),),
    ),
    "2 a save on every frame": Case(
        "save_every_frame", "07", ((
            SAVES_2 + "the saves came {n} camera frames apart",
            "count the frames and call save only once more than 100 have passed, then start "
            "counting again: if self.frames_passed > 100: self.frames_passed = 0; "
            "self.client.call_async(Empty.Request())",
        ),),
    ),
    "3 a constant count of saved images": Case(
        "constant_count", "08", ((
            SAVED_IMAGES + "{n}\" (the images saved so far), but it answered 'Saved images: 99'",
            "count every save request where you make it (self.saved_images += 1 next to "
            'call_async) and answer that count: f"Saved images: {{self.saved_images}}"',
        ),),
    ),
    "4 one byte printed as the brightness": Case(
        "first_byte_prints", "04", ((
            PRINTS + "123\" (the camera's brightness), but it printed 'Brightness: {byte}'",
            "{byte} is the value of single bytes of the image, not the average of all of them: "
            "add up every byte of image.data and divide by their count, "
            "sum(image.data) // len(image.data)",
        ),),
    ),
    "4 a constant printed as the brightness": Case(
        "constant_brightness", "04", ((
            PRINTS + "123\" (the camera's brightness), but it printed 'Brightness: 128'",
            "compute the average of all bytes of the image you received, "
            "sum(image.data) // len(image.data), in the image callback",
        ),),
    ),
    "4 one byte published as the brightness (module globals)": Case(
        "first_byte_publishes", "06", (
            (BRIGHTNESS_TOPIC + "data was {byte}",
             "{byte} is the value of single bytes of the image, not the average of all of them: "
             "sum(image.data) // len(image.data)"),
            (PRINTS + "123\" (the camera's brightness), but it printed 'Brightness: {byte}'",
             "{byte} is the value of single bytes of the image, not the average of all of them: "
             "add up every byte of image.data and divide by their count, "
             "sum(image.data) // len(image.data)"),
        ),
    ),
    "5, 10 main() defined, never called": Case(
        "main_never_called", "03", (
            ("catkinpy run tutorial_pkg tutorial_pkg_node should show /example_node in the "
             "graph, but your node ended at once (exit status 0): {source} defines main() but "
             "never calls it", 'end the file with:  if __name__ == "__main__":  main()'),
            LAUNCH_NOT_STARTED,
        ),
    ),
    "5, 10 main() behind a test that is never true": Case(
        "main_never_called_functions", "03", (
            ("catkinpy run tutorial_pkg tutorial_pkg_node should show /example_node in the "
             "graph, but your node ended at once: {source}:15 compares __name__ with 'main', "
             "which is never true, so main() never runs",
             'compare with "__main__": if __name__ == "__main__":'),
            LAUNCH_NOT_STARTED,
        ),
    ),
    "6 a blocking call when the service is called": Case(
        "blocking_call_in_callback", "08", (
            ("image_saver should save 1 image at your node's request, more than 100 camera "
             "frames apart, but after its first save your node stopped answering any request "
             "(it is stuck)", DEADLOCK % 28),
            (SAVED_IMAGES + "N\", but your node answers no request (it is stuck)", DEADLOCK % 28),
        ), first_only=True, alternatives=((BRIGHTNESS_STUCK, DEADLOCK % 28),),
    ),
    # rclpy declares use_sim_time and start_type_description_service on every
    # node: neither is the learner's ("declares only start_type_description_service").
    "7 no parameter declared at all": Case("no_parameter", "05", (NOT_DECLARED,), first_only=True),
    "7 get_parameter without declare_parameter, in the callback": Case(
        "undeclared_param_in_callback", "05", ((UNDECLARED[0] % 14, UNDECLARED[1] % "self"),),
        first_only=True, alternatives=(NOT_DECLARED,),
    ),
    "8 a float average published in UInt8": Case(
        "float_brightness", "06", ((
            "*, but your node stopped at {source}:21: publish() could not convert the message "
            "(TypeError: an integer is required)",
            "every field must hold its own type: std_msgs/UInt8's data is an int 0-255, and `/` "
            "makes a float: compute the average with // (or int(...))",
        ),), first_only=True,
    ),
    "9 the service callback returns True": Case(
        "service_returns_true", "08", ((
            SAVED_IMAGES + "N\", but your node stopped at {source}:37: a service callback "
            "returned something that is not its response (TypeError in rclpy's send_response)",
            "fill the response and return it: response.success = True; response.message = ...; "
            "return response (a C++ callback returns true; an rclpy one returns the response "
            "object)",
        ),),
    ),
    "11 a publisher on brightness, not ~/brightness": Case(
        "topic_not_private", "06", ((
            BRIGHTNESS_TOPIC + "your node publishes /brightness",
            "the private name ~/brightness makes it /example_node/brightness (a name without ~/ "
            'is not under the node\'s name): self.create_publisher(UInt8, "~/brightness", 1)',
        ),),
    ),
    "12 a service saved_images, not ~/saved_images": Case(
        "service_not_private", "08", ((
            SAVED_IMAGES + "N\", but your node serves /saved_images",
            "the private name ~/saved_images makes it /example_node/saved_images (a name "
            "without ~/ is not under the node's name): self.create_service(Trigger, "
            '"~/saved_images", self.saved_images_callback)',
        ),),
    ),
    "13 a subscriber of the wrong type": Case(
        "subscriber_wrong_type", "04", ((
            SUBSCRIBES + "it subscribes to it as sensor_msgs/msg/CompressedImage",
            "/camera/rgb/image_raw carries sensor_msgs/msg/Image: a subscription of another "
            "type gets no message at all (ROS 2 connects only equal types); use Image (from "
            "sensor_msgs.msg import Image)",
        ), NO_IMAGE),
    ),
    "14 a subscriber on a private name": Case(
        "subscriber_private_topic", "04", ((
            SUBSCRIBES + "your node subscribes to /example_node/camera/rgb/image_raw",
            'a name starting with ~/ is private, under /example_node: use the global name '
            '"/camera/rgb/image_raw": create_subscription(Image, "/camera/rgb/image_raw", '
            "callback, 10)",
        ), NO_IMAGE),
    ),
    "14 a subscriber on a wrong topic": Case(
        "subscriber_wrong_topic", "04", ((
            SUBSCRIBES + "your node subscribes to /camera/image_raw",
            'a typo? The name is /camera/rgb/image_raw: create_subscription(Image, '
            '"/camera/rgb/image_raw", callback, 10)',
        ), NO_IMAGE),
    ),
    "14 a publisher of the wrong type": Case(
        "publisher_wrong_type", "06", ((
            BRIGHTNESS_TOPIC + "it carries std_msgs/msg/Float32",
            "create the publisher with UInt8 (from std_msgs.msg import UInt8)",
        ),),
    ),
    "14 a client of the wrong type": Case(
        "client_wrong_type", "07", ((
            SAVES_2 + "your node's client of /image_saver/save is a std_srvs/srv/Trigger client",
            "image_saver's save is a std_srvs/srv/Empty: a client of another type never "
            'reaches it; self.create_client(Empty, "/image_saver/save") (from std_srvs.srv '
            "import Empty)",
        ),),
    ),
    "14 a client on a private name": Case(
        "client_private_name", "07", ((
            SAVES_2 + "your node has a client of /example_node/image_saver/save",
            'a name starting with ~/ is private, under /example_node: use the global name '
            '"/image_saver/save": self.create_client(Empty, "/image_saver/save") (from '
            "std_srvs.srv import Empty)",
        ),),
    ),
    "14 a service of the wrong type": Case(
        "server_wrong_type", "08", ((
            SAVED_IMAGES + "N\", but it is a std_srvs/srv/Empty service",
            "create it with Trigger (from std_srvs.srv import Trigger): self.create_service("
            'Trigger, "~/saved_images", self.saved_images_callback)',
        ),),
    ),
    "14 a service with a typo in its name": Case(
        "server_typo_name", "08", ((
            SAVED_IMAGES + "N\", but your node serves /example_node/saved_image",
            'a typo? The name is /example_node/saved_images: self.create_service(Trigger, '
            '"~/saved_images", self.saved_images_callback)',
        ),),
    ),
}
# The parameter read at start crashes the node before or after it is seen
# in the graph: the first ✗ says why, wherever it comes.
CASES["7 get_parameter without declare_parameter, at start (functions)"] = Case(
    "undeclared_param_at_start", "05", ((UNDECLARED[0] % 19, UNDECLARED[1] % "n"),),
    first_only=True, alternatives=(NOT_DECLARED,),
)
RIGHT = ["functions_spin_once", "class_other_names", "globals_timer"]


@pytest.fixture(scope="module")
def corpus_workspace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The reference files of every tutorial step; the cases swap the node file."""
    workspace = tmp_path_factory.mktemp("corpus") / "ros_workspace"
    for step in TUTORIAL:
        apply_step(step, STEPS, workspace, lambda change: True)
    return workspace


def _check(workspace: Path, node: Path, step_id: str, ros_env: dict[str, str]) -> list[
    CheckResult
]:
    shutil.copyfile(node, workspace / "src" / "tutorial_pkg" / NODE_FILE)
    env = {**ros_env, "CATKINPY_TUTORIAL_DOMAIN_ID": ros_env["ROS_DOMAIN_ID"]}
    return run_checks(find_step(step_id, STEPS), workspace, env, brightness=BRIGHTNESS)


def _pattern(text: str, source: Path) -> re.Pattern[str]:
    escaped = re.escape(text.format(source=source, byte=FIRST_BYTE, n="\0"))
    escaped = escaped.replace("\0", r"\d+").replace(r"\*", ".*")
    return re.compile(escaped)


def report(results: list[CheckResult]) -> str:
    return "\n".join(
        f"{'✓' if r.ok else '✗'} {r.label}" + (f"\n  hint: {r.hint}" if r.hint else "")
        for r in results
    )


@pytest.mark.parametrize("case", list(CASES))
def test_a_wrong_node_gets_its_lines(
    case: str, corpus_workspace: Path, ros_env: dict[str, str]
) -> None:
    wanted = CASES[case]
    results = _check(corpus_workspace, CORPUS / "wrong" / f"{wanted.file}.py", wanted.step, ros_env)
    source = corpus_workspace / "src" / "tutorial_pkg" / NODE_FILE
    failing = [result for result in results if not result.ok]
    if wanted.first_only:
        assert failing, report(results)
        assert any(_matches(failing[0], line, source) for line in (wanted.failures[0],
                   *wanted.alternatives)), report(results)  # fmt: skip
        return
    assert len(failing) == len(wanted.failures), report(results)
    for result, line in zip(failing, wanted.failures, strict=True):
        assert _matches(result, line, source), report(results)


def _matches(result: CheckResult, line: Line, source: Path) -> bool:
    label, hint = line
    if not _pattern(label, source).fullmatch(result.label):
        return False
    if hint is None or result.hint is None:
        return hint is None and result.hint is None
    return _pattern(hint, source).fullmatch(result.hint) is not None


@pytest.mark.parametrize("style", RIGHT)
@pytest.mark.parametrize(
    "step_id", [step.id for step in TUTORIAL + DRIVING if step.number >= 3]
)
def test_a_right_node_passes(
    style: str, step_id: str, corpus_workspace: Path, ros_env: dict[str, str]
) -> None:
    results = _check(corpus_workspace, CORPUS / "right" / f"{style}.py", step_id, ros_env)
    assert all(result.ok for result in results), report(results)
    if style == "functions_spin_once" and step_id == "05_param":
        # it reads print_brightness once, as the C++ tutorial does: a tip, no failure
        assert [r.tip is not None for r in results].count(True) == 1, report(results)


def test_a_node_that_prints_less_often_passes(
    corpus_workspace: Path, ros_env: dict[str, str]
) -> None:
    """Its lines stop for a second at a time, and it has a client: asked
    whether it is stuck (check_support.stopped_printing), it answers."""
    results = _check(corpus_workspace, CORPUS / "right" / "prints_once_a_second.py", "04", ros_env)
    assert all(result.ok for result in results), report(results)
