<!-- expect: 4: parameter 'value': an empty field between commas (row 1, after value 1) -->
<diagram name="a vector with a field left empty: two numbers, not three">
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Constant" name="v"><param name="value">1,,2</param></block>
</diagram>
