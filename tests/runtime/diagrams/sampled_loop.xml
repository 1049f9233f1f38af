<?xml version="1.0" encoding="UTF-8"?>
<!--
  A discrete loop closed through a UnitDelay (Ts = 1): u_k = 1 + 0.5 y_k,
  y_k = u_(k-1), y_0 = x0 = 0, so y_k = 2 - 2 (0.5)^k: 0, 1, 1.5, 1.75, ...
  The delay's input has no direct feedthrough: no algebraic loop. No
  continuous state: the hits are evaluated between output rows (dt-out
  0.5, so every other row is a hit and the rows between show the value
  held). Used by tests/runtime/test_sampled.c.
-->
<diagram name="discrete loop">
  <experiment start="0" stop="5" dt-out="0.5"/>
  <block type="UnitDelay" name="delay"><param name="Ts">1</param></block>
  <block type="Gain" name="half"><param name="K">0.5</param></block>
  <block type="Constant" name="one"><param name="value">1</param></block>
  <block type="Sum" name="sum"/>
  <connect from="delay.y" to="half.u"/>
  <connect from="one.y" to="sum.u1"/>
  <connect from="half.y" to="sum.u2"/>
  <connect from="sum.y" to="delay.u"/>
  <log><signal ref="delay.y"/><signal ref="sum.y"/></log>
</diagram>
