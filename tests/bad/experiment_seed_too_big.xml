<!-- expect: 3: seed='18446744073709551616' is not an integer from 0 to 18446744073709551615 -->
<diagram name="a seed past 2^64 - 1">
  <experiment start="0" stop="1" seed="18446744073709551616"/>
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Integrator" name="i"/>
  <connect from="c.y" to="i.u"/>
</diagram>
