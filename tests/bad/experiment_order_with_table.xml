<!-- expect: 3: order=3 with method ARKODE_DORMAND_PRINCE_7_4_5: a named table has its own order -->
<diagram name="an order beside a table, which would be ignored">
  <experiment method="ARKODE_DORMAND_PRINCE_7_4_5" order="3"/>
  <block type="Clock" name="t"/>
</diagram>
