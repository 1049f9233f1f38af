<?xml version="1.0" encoding="UTF-8"?>
<!--
  rudder_doublet.xml: from FDC 1.4's level trim, a rudder doublet:
  +2 deg (0.0349 rad) for 1 s from t = 1 s, then -2 deg for 1 s. Cndr < 0,
  so the first half yaws the nose left (r < 0) and the sideslip angle
  grows from its trimmed value; a Dutch roll follows and dies out within
  about ten seconds.
    fdcrun diagrams/examples/rudder_doublet.xml -o rudder_doublet.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: rudder doublet of 2 deg">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="20" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], FDC 1.4 trim">
    <param name="value">-0.108711003 0.00809466546 -0.0645833321 0</param>
  </block>
  <block type="Doublet" name="dr_doublet" doc="rudder deflection change [rad]">
    <param name="start">1</param>
    <param name="width">1</param>
    <param name="amplitude">0.034906585</param>
  </block>
  <block type="Constant" name="zero2"><param name="value">0 0</param></block>
  <block type="Constant" name="zero1"><param name="value">0</param></block>
  <!-- [0, 0, dr, 0]: the doublet in the rudder's place -->
  <block type="Mux" name="delta"><param name="widths">2 1 1</param></block>
  <block type="Sum" name="uaero_total"><param name="signs">++</param></block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg], FDC 1.4 trim">
    <param name="value">1800 21.3996401</param>
  </block>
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

  <connect from="zero2.y" to="delta.u1"/>
  <connect from="dr_doublet.y" to="delta.u2"/>
  <connect from="zero1.y" to="delta.u3"/>
  <connect from="uaero.y" to="uaero_total.u1"/>
  <connect from="delta.y" to="uaero_total.u2"/>
  <connect from="uaero_total.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>

  <log>
    <signal ref="uaero_total.y"/>
    <signal ref="beaver.x"/>
    <signal ref="beaver.yfp"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
