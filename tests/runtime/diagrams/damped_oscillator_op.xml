<?xml version="1.0" encoding="UTF-8"?>
<!-- An operating point for damped_oscillator.xml in place of its x(0) = 1,
     x'(0) = 0; tests/runtime/test_loader.c loads the diagram with it. -->
<operating-point diagram="tests/runtime/diagrams/damped_oscillator.xml">
  <state name="pos.y" value="0.25"/>
  <state name="vel.y" value="-2"/>
</operating-point>
