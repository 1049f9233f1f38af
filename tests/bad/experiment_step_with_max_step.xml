<!-- expect: 3: step=0.01 fixes the step size, and max-step=0.001 would not bound it: give one or the other -->
<diagram name="a fixed step beside a bound that a fixed step ignores">
  <experiment stop="1" dt-out="0.1" step="0.01" max-step="0.001"/>
  <block type="Clock" name="t"/>
</diagram>
