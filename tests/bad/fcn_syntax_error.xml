<!-- expect: 4: block 'f' (Fcn): expression 2 ('b'), in '2*x + * 3': Unexpected operator "*" found at position 6 -->
<diagram name="an expression that does not compile">
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Fcn" name="f">
    <param name="inputs">x</param>
    <param name="y">a = x; b = 2*x + * 3</param>
  </block>
  <block type="Integrator" name="i"><param name="x0">0 0</param></block>
  <connect from="c.y" to="f.u1"/>
  <connect from="f.y1" to="i.u"/>
</diagram>
