<!-- expect: 3: subsystem type 'Gain' is the name of a built-in block type, which would be used instead of this definition -->
<diagram name="a subsystem that the built-in Gain would silently replace">
  <subsystem type="Gain">
    <inport name="u"/>
    <outport name="y"/>
    <connect from="u" to="y"/>
  </subsystem>
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Gain" name="g"><param name="K">2</param></block>
  <connect from="c.y" to="g.u"/>
</diagram>
