<?xml version="1.0" encoding="UTF-8"?>
<!--
  x = 1 + 2 t rises above 4 at t = 1.5 exactly; the run stops there and
  exits with code 9. Used by tests/runtime/test_numerics.c.
-->
<diagram name="ramp to a threshold">
  <experiment start="0" stop="10" dt-out="0.4"/>
  <block type="Constant" name="rate"><param name="value">2</param></block>
  <block type="Integrator" name="x"><param name="x0">1</param></block>
  <connect from="rate.y" to="x.u"/>
  <stop signal="x.y" above="4" exit="19" doc="threshold reached"/>
</diagram>
