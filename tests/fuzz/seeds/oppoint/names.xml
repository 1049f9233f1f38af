<operating-point diagram="d.xml" time="0">
  <input name="uaero.y[1]" value="0"/>
  <input name="uaero.y[99999999999999999999]" value="0"/>
  <input name="uaero.y[0]" value="0"/>
  <input name="uaero.y[-1]" value="0"/>
  <input name="ac.u.dr.x" value="0"/>
  <state name="ac.x" value="0"/>
  <state name="ac.x.V.V" value="0"/>
  <state name="" value="0"/>
  <note name="c1">&#x9b;2J&#x85;</note>
</operating-point>
