<?xml version="1.0" encoding="UTF-8"?>
<!--
  A zero-order hold of the time, Ts = 0.25, into a continuous integrator,
  beside a discrete accumulator of the same samples (DiscreteStateSpace
  A = 1, B = Ts, C = 1). The staircase holds t_k = 0.25 k on
  [t_k, t_k+1), so the integral is
    I(t) = 0.25 (t_0 + ... + t_(n-1)) + (t - t_n) t_n,  t_n <= t < t_n+1,
  and the accumulator shows 0.25 (t_0 + ... + t_(k-1)) = I(t_k) from t_k on.
  Used by tests/runtime/test_sampled.c.
-->
<diagram name="staircase">
  <experiment start="0" stop="2" rtol="1e-10" atol="1e-12" dt-out="0.125"/>
  <block type="Clock" name="clock"/>
  <block type="ZeroOrderHold" name="zoh"><param name="Ts">0.25</param></block>
  <block type="Integrator" name="int"/>
  <block type="DiscreteStateSpace" name="acc">
    <param name="A">1</param><param name="B">0.25</param><param name="C">1</param>
    <param name="Ts">0.25</param>
  </block>
  <connect from="clock.y" to="zoh.u"/>
  <connect from="zoh.y" to="int.u"/>
  <connect from="clock.y" to="acc.u"/>
  <log><signal ref="zoh.y"/><signal ref="int.y"/><signal ref="acc.y"/></log>
</diagram>
