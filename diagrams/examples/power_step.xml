<?xml version="1.0" encoding="UTF-8"?>
<!--
  power_step.xml: from FDC 1.4's level trim, the manifold pressure pz goes
  from 21.4 to 24.4 inches Hg at t = 1 s (engine speed n stays 1800 RPM).
  The extra power makes the aircraft climb and speed up; the propeller's
  slipstream changes the yaw and roll balance too, so it slowly banks to
  the left.
    fdcrun diagrams/examples/power_step.xml -o power_step.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: manifold pressure step of +3 inches Hg">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], FDC 1.4 trim">
    <param name="value">-0.108711003 0.00809466546 -0.0645833321 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg], FDC 1.4 trim">
    <param name="value">1800 21.3996401</param>
  </block>
  <block type="Step" name="pz_step" doc="manifold pressure change [inches Hg]">
    <param name="time">1</param>
    <param name="initial">0 0</param>
    <param name="final">0 3</param>
  </block>
  <block type="Sum" name="uprop_total"><param name="signs">++</param></block>
  <block type="Constant" name="uwind" doc="still air">
    <param name="value">0 0 0 0 0 0</param>
  </block>

  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <!-- FDC 1.4's level trim: V alpha beta p q r psi theta phi xe ye H -->
    <param name="x0">35 0.218893146 -0.0225956102 0 0 0 0 0.218893146 0 0 0 609.6</param>
    <param name="alpha0">0.218893146</param>
  </block>

  <connect from="uprop.y" to="uprop_total.u1"/>
  <connect from="pz_step.y" to="uprop_total.u2"/>
  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop_total.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>

  <log>
    <signal ref="uprop_total.y"/>
    <signal ref="beaver.x"/>
    <signal ref="beaver.yfp"/>
    <signal ref="beaver.ypow"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
