#!/usr/bin/env python3
# The frame counting and the save indented one level too deep, under the
# `if` that prints: the node saves only while it prints, and its blocking
# call() stops it at the first save.
import rclpy
from rclpy.node import Node
from sensor_msgs.msg import Image
from std_srvs.srv import Empty


class ExampleNode(Node):
    def __init__(self):
        super().__init__("example_node")
        self.create_subscription(Image, "/camera/rgb/image_raw", self.image_callback, 10)
        self.declare_parameter("print_brightness", False)
        self.client = self.create_client(Empty, "/image_saver/save")
        self.frames_passed = 0

    def image_callback(self, image):
        avg = sum(image.data) // len(image.data)
        if self.get_parameter("print_brightness").value:
            print("Brightness:", avg, flush=True)
            self.frames_passed += 1
            if self.frames_passed > 100:
                self.frames_passed = 0
                self.client.call(Empty.Request())


def main():
    rclpy.init()
    rclpy.spin(ExampleNode())


if __name__ == "__main__":
    main()
