<!-- expect: 4: elements: 'V' names elements 1 and 2; a name.V would mean only the first -->
<diagram name="two elements of one port with one name">
  <subsystem type="Pair">
    <inport name="u" width="2" elements="V V"/>
    <outport name="y" width="2"/>
    <connect from="u" to="y"/>
  </subsystem>
  <block type="Constant" name="c"><param name="value">1 2</param></block>
  <block type="Pair" name="p"/>
  <connect from="c.y" to="p.u"/>
</diagram>
