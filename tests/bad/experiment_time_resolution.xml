<!-- expect: 3: the span from start to stop, 4 is too fine for times near 1e+16, where a double resolves only 2 -->
<diagram name="a start so late that its span is below the time resolution">
  <experiment start="1e16" stop="10000000000000004"/>
  <block type="Clock" name="t"/>
</diagram>
