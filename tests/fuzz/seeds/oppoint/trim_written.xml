<?xml version="1.0" encoding="UTF-8"?>
<operating-point diagram="w.xml" time="0">
  <note name="made_by">fdcrun trim</note>
  <note name="kind">steady</note>
  <note name="max_residual">0</note>
  <state name="x.y" value="1"/>
  <input name="one.y" value="1"/>
</operating-point>
