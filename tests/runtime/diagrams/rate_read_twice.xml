<?xml version="1.0" encoding="UTF-8"?>
<!--
  xfix_fixed.xml's rates [1 0 3] also read by a gain of 10 that feeds two
  more integrators: xdot = [1 0 3 | 10 0 30 | 10 0 30] at any state. The
  xfix output has a second reader evaluated for the derivatives, and the
  gain's output two integrators, so the runtime copies all three rather
  than have a block write into dx. Used by tests/runtime/test_evaluation.c.
-->
<diagram name="rates read twice">
  <experiment start="0" stop="2" dt-out="0.5"/>
  <block type="Constant" name="c"><param name="value">1 -2 3</param></block>
  <block type="xfix" name="fix"><param name="xfix">1 0 1</param></block>
  <block type="Integrator" name="i"><param name="x0">10 20 30</param></block>
  <block type="Gain" name="ten"><param name="K">10</param></block>
  <block type="Integrator" name="j"><param name="x0">0 0 0</param></block>
  <block type="Integrator" name="k"><param name="x0">5 5 5</param></block>
  <connect from="c.y" to="fix.xdot"/>
  <connect from="fix.xdot" to="i.u"/>
  <connect from="fix.xdot" to="ten.u"/>
  <connect from="ten.y" to="j.u"/>
  <connect from="ten.y" to="k.u"/>
</diagram>
