<!-- expect: 3: step=0.5 is longer than dt-out=0.1: each output time ends a step, so the solver would take shorter ones; use a step of at most 0.1 -->
<diagram name="a fixed step that ARKODE would shorten at every output time without a word">
  <experiment stop="1" dt-out="0.1" step="0.5"/>
  <block type="Clock" name="t"/>
</diagram>
