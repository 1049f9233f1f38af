<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver_heavy.xml: the heavier Beaver (aircraft/beaver_heavy.xml, 2600 kg
  instead of 2288 kg) started from the light aircraft's trim of
  beaver.xml. Apart from this comment the diagram differs from beaver.xml
  only in its <data> line: a second aircraft is a data file, not new code.
  Being heavier, it is not in trim at those values: it sinks and pitches
  into a phugoid.

    fdcrun diagrams/beaver_heavy.xml -o heavy.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../docs/fdc.xsd" name="DHC-2 Beaver, 2600 kg, from the 2288 kg level trim">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver_heavy.xml" as="aircraft"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], FDC 1.4's trim">
    <param name="value">-0.108711003 0.00809466546 -0.0645833321 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg], FDC 1.4's trim">
    <param name="value">1800 21.3996401</param>
  </block>
  <block type="Constant" name="uwind" doc="uw vw ww [m/s], uwdot vwdot wwdot [m/s^2]: still air">
    <param name="value">0 0 0 0 0 0</param>
  </block>

  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <!-- V alpha beta p q r psi theta phi xe ye H: alpha = theta (gamma = 0) -->
    <param name="x0">35 0.218893146 -0.0225956102 0 0 0 0 0.218893146 0 0 0 609.6</param>
    <param name="alpha0">0.218893146</param>
  </block>

  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>

  <log>
    <signal ref="beaver.x"/>
    <signal ref="beaver.yfp"/>
    <signal ref="beaver.yad2"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
