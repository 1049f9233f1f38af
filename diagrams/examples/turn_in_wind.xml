<?xml version="1.0" encoding="UTF-8"?>
<!--
  turn_in_wind.xml: the Beaver in a 10 m/s wind from the West (psi_w =
  -90 deg, blowing East), fixed in the Earth frame. Cwind gives the wind in
  Earth axes, BodyWind turns it into uwind with its true derivatives (the
  body turning through the wind): relative to the air nothing changes, and
  the ground track drifts East at 10 m/s. Trim a coordinated turn in the
  wind and fly it:
    fdcrun trim diagrams/examples/turn_in_wind.xml -\-V 45 -\-H 1828.8 -\-turn-rate 3 -\-free de,da,dr,pz -o turn.xml
    fdcrun diagrams/examples/turn_in_wind.xml -\-init turn.xml -o turn.csv
  The air-relative states (V alpha beta p q r) hold their trimmed values,
  as in still air (Vw = 0: -\-set wind.Vw=0), and xe, ye are the still-air
  track plus (0, 10 t).
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: a steady turn in a constant wind">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-10" atol="1e-12" dt-out="0.5"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad]">
    <param name="value">-0.108711003 0.00809466546 -0.0645833321 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg]">
    <param name="value">1800 21.3996401</param>
  </block>
  <block type="Cwind" name="wind" doc="10 m/s from the West">
    <param name="Vw">10</param>
    <param name="psi_w">-1.5707963267948966</param>
  </block>
  <block type="BodyWind" name="bodywind"/>

  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <param name="x0">35 0.218893146 -0.0225956102 0 0 0 0 0.218893146 0 0 0 609.6</param>
    <param name="alpha0">0.218893146</param>
  </block>

  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="beaver.x" to="bodywind.x"/>
  <connect from="wind.wind" to="bodywind.wind"/>
  <connect from="wind.grad" to="bodywind.grad"/>
  <connect from="bodywind.uwind" to="beaver.uwind"/>

  <log>
    <signal ref="beaver.x"/>
    <signal ref="bodywind.uwind"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
