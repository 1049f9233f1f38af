<operating-point time="1e-999">
  <state name="z.y" value="1e-999"/>
  <state name="z.y" value="0x1p3"/>
  <state name="z.y" value="-0.0e+0"/>
  <state name="z.y" value=".5"/>
  <state name="z.y" value="4.9e-324"/>
  <state name="z.y" value="1.7976931348623157e308"/>
  <input name="k.y" value="1,,2"/>
  <input name="k.y" value=" 3 "/>
</operating-point>
