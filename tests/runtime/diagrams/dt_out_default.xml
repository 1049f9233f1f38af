<?xml version="1.0" encoding="UTF-8"?>
<!--
  No states: y = t from 0 to 10 without a dt-out, so rows come every
  (10 - 0) / 100 = 0.1 s; with fdcrun's stop 20 the default follows the
  span: every 0.2 s. Used by tests/runtime/test_loader.c.
-->
<diagram name="the default output interval">
  <experiment start="0" stop="10"/>
  <block type="Clock" name="clock"/>
  <log><signal ref="clock.y"/></log>
</diagram>
