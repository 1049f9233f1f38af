<?xml version="1.0" encoding="UTF-8"?>
<!--
  A constant rate c = [1 -2 3] through an xfix with every state free into
  an integrator from x0 = [10 20 30], and the states doubled by a gain:
  xdot = c and gain.y = 2 x at any state x. The xfix is the identity here,
  so the runtime passes c on without calling it; the integrator's output
  and derivative are the runtime's own copies. Used by
  tests/runtime/test_evaluation.c (as is xfix_fixed.xml, the same with the
  second state fixed).
-->
<diagram name="pass-through">
  <experiment start="0" stop="2" dt-out="0.5"/>
  <block type="Constant" name="c"><param name="value">1 -2 3</param></block>
  <block type="xfix" name="fix"><param name="xfix">1 1 1</param></block>
  <block type="Integrator" name="i"><param name="x0">10 20 30</param></block>
  <block type="Gain" name="twice"><param name="K">2</param></block>
  <connect from="c.y" to="fix.xdot"/>
  <connect from="fix.xdot" to="i.u"/>
  <connect from="i.y" to="twice.u"/>
  <log><signal ref="fix.xdot"/><signal ref="i.y"/><signal ref="twice.y"/></log>
</diagram>
