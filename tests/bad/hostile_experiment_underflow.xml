<!-- expect: 3: start='-1e-999' is too small for a double -->
<diagram name="a start time a double would hold as 0">
  <experiment start="-1e-999" stop="1"/>
  <block type="Constant" name="c"><param name="value">1</param></block>
</diagram>
