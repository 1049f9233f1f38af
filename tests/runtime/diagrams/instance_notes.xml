<?xml version="1.0" encoding="UTF-8"?>
<!--
  One subsystem, Hold, instanced twice, and only the second instance gives
  its xfix a value it refuses (2 is neither 0 nor 1): the error is located
  at the xfix in the definition (line 14), and a note names the instance
  it is in, 'bad' (line 19). Used by tests/runtime/test_loader.c.
-->
<diagram name="which instance">
  <experiment start="0" stop="1"/>
  <subsystem type="Hold">
    <parameter name="fix"/>
    <inport name="u"/>
    <outport name="y"/>
    <block type="xfix" name="x"><param name="xfix" ref="fix"/></block>
    <connect from="u" to="x.xdot"/>
    <connect from="x.xdot" to="y"/>
  </subsystem>
  <block type="Hold" name="good"><param name="fix">1 1</param></block>
  <block type="Hold" name="bad"><param name="fix">1 2</param></block>
  <block type="Constant" name="c"><param name="value">1 2</param></block>
  <connect from="c.y" to="good.u"/>
  <connect from="c.y" to="bad.u"/>
</diagram>
