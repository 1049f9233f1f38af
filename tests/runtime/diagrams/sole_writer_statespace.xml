<?xml version="1.0" encoding="UTF-8"?>
<!--
  A constant 3 through a gain of 2 into an integrator, so that its rate is
  2 * 3 = 6 at any state, beside an unrelated StateSpace fed a constant 1:
  xdot = -x + 1. The gain is still the integrator input's one writer (the
  StateSpace's derivative() neither reads nor writes the gain's output),
  so it writes into dx itself. Used by tests/runtime/test_evaluation.c.
-->
<diagram name="a sole writer beside a derivative() call">
  <experiment start="0" stop="1" dt-out="0.5"/>
  <block type="Constant" name="c"><param name="value">3</param></block>
  <block type="Gain" name="g"><param name="K">2</param></block>
  <block type="Integrator" name="i"/>
  <block type="Constant" name="one"><param name="value">1</param></block>
  <block type="StateSpace" name="ss">
    <param name="A">-1</param><param name="B">1</param><param name="C">1</param>
    <param name="x0">0.5</param>
  </block>
  <connect from="c.y" to="g.u"/>
  <connect from="g.y" to="i.u"/>
  <connect from="one.y" to="ss.u"/>
</diagram>
