<!-- expect: 4: stop: exit=4: a stop condition exits with 0 or a code from 10 to 125 -->
<diagram name="a stop that would read as fdcrun's 'simulation failed'">
  <block type="Clock" name="t"/>
  <stop signal="t.y" above="1" exit="4"/>
</diagram>
