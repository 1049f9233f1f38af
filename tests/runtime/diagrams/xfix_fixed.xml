<?xml version="1.0" encoding="UTF-8"?>
<!--
  pass_through.xml with the second state fixed: xdot = [1 0 3], and the
  xfix is called. Used by tests/runtime/test_evaluation.c.
-->
<diagram name="second state fixed">
  <experiment start="0" stop="2" dt-out="0.5"/>
  <block type="Constant" name="c"><param name="value">1 -2 3</param></block>
  <block type="xfix" name="fix"><param name="xfix">1 0 1</param></block>
  <block type="Integrator" name="i"><param name="x0">10 20 30</param></block>
  <block type="Gain" name="twice"><param name="K">2</param></block>
  <connect from="c.y" to="fix.xdot"/>
  <connect from="fix.xdot" to="i.u"/>
  <connect from="i.y" to="twice.u"/>
  <log><signal ref="fix.xdot"/><signal ref="i.y"/><signal ref="twice.y"/></log>
</diagram>
