<?xml version="1.0" encoding="UTF-8"?>
<!--
  A 2x2 gain fed a three-element signal: the width mismatch is located at
  the connection (line 12), and a note at the gain (line 10) says where
  its width comes from: K is 2x2. Used by tests/runtime/test_loader.c.
-->
<diagram name="gain width">
  <experiment start="0" stop="1"/>
  <block type="Constant" name="c"><param name="value">1 2 3</param></block>
  <block type="Gain" name="g"><param name="K">1 2; 3 4</param></block>
  <block type="Integrator" name="i"><param name="x0">0 0</param></block>
  <connect from="c.y" to="g.u"/>
  <connect from="g.y" to="i.u"/>
</diagram>
