<!-- expect: 4: parameter 'K': '0x1p99999' is not a decimal number -->
<diagram name="a hexadecimal float that overflows">
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Gain" name="g"><param name="K">0x1p99999</param></block>
  <connect from="c.y" to="g.u"/>
</diagram>
