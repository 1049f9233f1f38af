<?xml version="1.0" encoding="UTF-8"?>
<!--
  x = 1 + 2 t with 65 stop conditions: the first 64 (x below 0, exit 1)
  never hold, as x only rises; the 65th, x above 4, holds from
  t = (4 - 1) / 2 = 1.5 and ends the run with exit code 7. More stop
  conditions than a fixed table of 64 would hold. Used by
  tests/runtime/test_numerics.c.
-->
<diagram name="the last of many stop conditions">
  <experiment start="0" stop="10" dt-out="0.4"/>
  <block type="Constant" name="rate"><param name="value">2</param></block>
  <block type="Integrator" name="x"><param name="x0">1</param></block>
  <connect from="rate.y" to="x.u"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" below="0" exit="11"/>
  <stop signal="x.y" above="4" exit="17"/>
</diagram>
