<?xml version="1.0" encoding="UTF-8"?>
<!--
  Ten subsystems deep, every instance, block and port name 64 characters
  long (the longest a name may be): the innermost instance's ports
  pa_xxx... and pb_xxx... are 10 x 65 + 64 = 714 characters from the top,
  and differ only in their last 64. Two constant rates, 1 and 2, into two
  integrators (x0 = 0) that drive them: pa = t and pb = 2 t, each a
  distinct signal and state under its own full name. Used by
  tests/runtime/test_loader.c.
-->
<diagram name="long names nested deep">
  <experiment start="0" stop="1" dt-out="0.5"/>
  <subsystem type="D1">
    <block type="D2" name="n02_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D2">
    <block type="D3" name="n03_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D3">
    <block type="D4" name="n04_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D4">
    <block type="D5" name="n05_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D5">
    <block type="D6" name="n06_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D6">
    <block type="D7" name="n07_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D7">
    <block type="D8" name="n08_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D8">
    <block type="D9" name="n09_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D9">
    <block type="D10" name="n10_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <subsystem type="D10">
    <outport name="pa_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
    <outport name="pb_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
    <block type="Constant" name="ca"><param name="value">1</param></block>
    <block type="Constant" name="cb"><param name="value">2</param></block>
    <block type="Integrator" name="ia_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
    <block type="Integrator" name="ib_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
    <connect from="ca.y" to="ia_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.u"/>
    <connect from="cb.y" to="ib_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.u"/>
    <connect from="ia_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.y" to="pa_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
    <connect from="ib_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.y" to="pb_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
  </subsystem>
  <block type="D1" name="n01_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"/>
</diagram>
