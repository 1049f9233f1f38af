<?xml version="1.0" encoding="UTF-8"?>
<!--
  No states: y = t, rows every 0.1 s, as the diagram asks, from 0 to 10
  (101 rows), and to 20 with fdcrun's stop 20 (201 rows, still every
  0.1 s: the diagram's dt-out is kept when the command line moves the
  stop). dt_out_default.xml is the same without dt-out. Used by
  tests/runtime/test_loader.c.
-->
<diagram name="an output interval given">
  <experiment start="0" stop="10" dt-out="0.1"/>
  <block type="Clock" name="clock"/>
  <log><signal ref="clock.y"/></log>
</diagram>
