<!-- expect: 4: block 'f' (Fcn): expression 1 ('y1'), in 'x*k': Unexpected token "k" found at position 2 -->
<diagram name="an expression that names what is neither input, parameter nor result">
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Fcn" name="f">
    <param name="inputs">x</param>
    <param name="y">x*k</param>
  </block>
  <block type="Integrator" name="i"/>
  <connect from="c.y" to="f.u1"/>
  <connect from="f.y1" to="i.u"/>
</diagram>
