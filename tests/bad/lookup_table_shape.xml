<!-- expect: 4: block 't' (Lookup): table is 3x2 but the breakpoints (2 x 3) and 1 output need 2x3 -->
<diagram name="a table written transposed">
  <block type="Constant" name="c"><param name="value">0.5 1</param></block>
  <block type="Lookup" name="t">
    <param name="bp1">0 1</param>
    <param name="bp2">0 1 2</param>
    <param name="table">1 2; 3 4; 5 6</param>
  </block>
  <block type="Integrator" name="i"/>
  <connect from="c.y" to="t.u"/>
  <connect from="t.y" to="i.u"/>
</diagram>
