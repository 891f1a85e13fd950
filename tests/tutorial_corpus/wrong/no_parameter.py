#!/usr/bin/env python3
import rclpy
from rclpy.node import Node
from sensor_msgs.msg import Image


class ExampleNode(Node):
    def __init__(self):
        super().__init__("example_node")
        self.frames = 0
        self.create_subscription(Image, "/camera/rgb/image_raw", self.image_callback, 10)

    def image_callback(self, image):
        self.frames += 1


def main():
    rclpy.init()
    rclpy.spin(ExampleNode())


if __name__ == "__main__":
    main()
