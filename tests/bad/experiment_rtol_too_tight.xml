<!-- expect: 3: rtol=1e-300 is below 1e-14: a double carries about 16 digits -->
<diagram name="a relative tolerance no double arithmetic can meet">
  <experiment rtol="1e-300"/>
  <block type="Clock" name="t"/>
</diagram>
