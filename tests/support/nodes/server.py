"""Test node: serves `~/saved_images` (std_srvs/Trigger: `Saved images: N`,
N counting calls), `~/save` (std_srvs/Empty) and `~/set_flag`
(std_srvs/SetBool). Prints `ready` once its services exist."""

from __future__ import annotations

import sys

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.utilities import try_shutdown
from std_srvs.srv import Empty, SetBool, Trigger


def main() -> None:
    rclpy.init(args=sys.argv)
    node = rclpy.create_node("server")
    state = {"calls": 0, "flag": False}

    def saved(_req: Trigger.Request, resp: Trigger.Response) -> Trigger.Response:
        state["calls"] += 1
        resp.success = True
        resp.message = f"Saved images: {state['calls']}"
        return resp

    def save(_req: Empty.Request, resp: Empty.Response) -> Empty.Response:
        print("save called", flush=True)
        return resp

    def set_flag(req: SetBool.Request, resp: SetBool.Response) -> SetBool.Response:
        state["flag"] = req.data
        resp.success = True
        resp.message = f"flag is {req.data}"
        return resp

    node.create_service(Trigger, "~/saved_images", saved)
    node.create_service(Empty, "~/save", save)
    node.create_service(SetBool, "~/set_flag", set_flag)
    print("ready", flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()  # type: ignore[no-untyped-call]
        try:  # rclpy's signal handler may be shutting down at this moment
            try_shutdown()
        except RuntimeError:
            pass


if __name__ == "__main__":
    main()
