<?xml version="1.0" encoding="UTF-8"?>
<!--
  flap_step.xml: from FDC 1.4's level trim, the flaps go down by 5 deg
  (0.0873 rad) at t = 1 s. More lift (CZdf < 0) and a nose-up moment
  (Cmdf > 0): the aircraft balloons upwards at first and slows down, then
  the phugoid follows. The aileron and rudder trim no longer balance at
  the new angle of attack, and the Beaver's spiral mode is slowly
  unstable, so over half a minute it also banks away to the left.
    fdcrun diagrams/examples/flap_step.xml -o flap_step.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: flap step of 5 deg">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="30" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], FDC 1.4 trim">
    <param name="value">-0.108711003 0.00809466546 -0.0645833321 0</param>
  </block>
  <block type="Step" name="df_step" doc="flap deflection change [rad]">
    <param name="time">1</param>
    <param name="initial">0 0 0 0</param>
    <param name="final">0 0 0 0.087266463</param>
  </block>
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

  <connect from="uaero.y" to="uaero_total.u1"/>
  <connect from="df_step.y" to="uaero_total.u2"/>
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
