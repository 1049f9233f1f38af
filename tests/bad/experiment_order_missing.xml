<!-- expect: 3: order=7: the explicit (erk) method has orders 2, 3, 4, 5, 6 and 8 -->
<diagram name="an order ARKODE's explicit method does not have">
  <experiment order="7"/>
  <block type="Clock" name="t"/>
</diagram>
