<!-- expect: 4: parameter 'K': '1e-999' is too small for a double (below about 4.9e-324) and would read as 0 -->
<diagram name="a gain that a double would hold as 0">
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Gain" name="g"><param name="K">1e-999</param></block>
  <connect from="c.y" to="g.u"/>
</diagram>
