<package>
  <name>x</name>
</package>
