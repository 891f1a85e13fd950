#!/usr/bin/env python3
# Not one of RIGHT (it only prints, for step 4): a node with a service
# client that prints once every 200 frames, a second of the check's camera.
# Its lines stop for a while, and it answers: printing less often is right.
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
        self.frames = 0

    def image_callback(self, image):
        if self.frames % 200 == 0 and self.get_parameter("print_brightness").value:
            print("Brightness:", sum(image.data) // len(image.data), flush=True)
        self.frames += 1


def main():
    rclpy.init()
    rclpy.spin(ExampleNode())


if __name__ == "__main__":
    main()
