<!-- expect: 4: block 't' (Lookup): bp1 must be strictly increasing: bp1[3] = 1 follows bp1[2] = 2 -->
<diagram name="breakpoints out of order">
  <block type="Constant" name="c"><param name="value">0.5</param></block>
  <block type="Lookup" name="t">
    <param name="bp1">0 2 1</param>
    <param name="table">1 2 3</param>
  </block>
  <block type="Integrator" name="i"/>
  <connect from="c.y" to="t.u"/>
  <connect from="t.y" to="i.u"/>
</diagram>
