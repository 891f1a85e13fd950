<launch>
  <machine name="robot" address="robot.example.com"/>
</launch>
