<!-- expect: 5: outport 'x' has the name of the inport on line 4; a connection from outside names only one of them -->
<diagram name="an inport and an outport of one name: the outport is unreachable">
  <subsystem type="Pass">
    <inport name="x"/>
    <outport name="x"/>
    <connect from="x" to="x"/>
  </subsystem>
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Pass" name="p"/>
  <connect from="c.y" to="p.x"/>
</diagram>
