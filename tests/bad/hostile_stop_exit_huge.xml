<!-- expect: 4: stop: exit=1e+23: a stop condition exits with 0 or a code from 10 to 125 -->
<diagram name="an exit code no process can return">
  <block type="Clock" name="t"/>
  <stop signal="t.y" above="1" exit="99999999999999999999999"/>
</diagram>
