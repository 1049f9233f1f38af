<!-- expect: 3: order=1: the implicit method has orders 2, 3, 4 and 5 -->
<diagram name="a first-order implicit method, which ARKODE would replace without a word">
  <experiment method="implicit" order="1"/>
  <block type="Clock" name="t"/>
</diagram>
