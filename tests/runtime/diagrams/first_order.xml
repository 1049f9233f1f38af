<?xml version="1.0" encoding="UTF-8"?>
<!--
  A first-order lag dx/dt = -x/tau + u with tau = 2 s (gain plant.K = -1/tau
  from a data file), u = 2, x(0) = 1. Closed form:
    x(t) = u tau + (x0 - u tau) exp(-t/tau) = 4 - 3 exp(-t/2).
  Used by tests/runtime/test_api.c and python/tests.
-->
<diagram name="first-order lag">
  <data href="data/first_order.xml" as="plant"/>
  <experiment start="0" stop="2" rtol="1e-11" atol="1e-13" dt-out="0.1"/>
  <block type="Constant" name="u"><param name="value">2</param></block>
  <block type="Integrator" name="x"><param name="x0">1</param></block>
  <block type="Gain" name="k"><param name="K" ref="plant.K"/></block>
  <block type="Sum" name="rate"><param name="signs">++</param></block>
  <connect from="x.y" to="k.u"/>
  <connect from="k.y" to="rate.u1"/>
  <connect from="u.y" to="rate.u2"/>
  <connect from="rate.y" to="x.u"/>
  <log><signal ref="x.y"/><signal ref="rate.y"/></log>
</diagram>
