<operating-point>
  <operating-point time="0"/>
  <state/>
  <input name="k.y"/>
  <note/>
  <unknown name="x" value="1"/>
</operating-point>
