<?xml version="1.0" encoding="UTF-8"?>
<!--
  elevator_step.xml: from FDC 1.4's level trim (35 m/s, 2000 ft), the
  elevator steps by -1 deg (-0.01745 rad, trailing edge up) at t = 1 s.
  Cmde < 0, so the nose pitches up (q > 0 at first); the short-period
  motion settles within seconds and the slow phugoid (speed traded for
  height) follows; with nobody at the stick the lateral motion slowly
  drifts too (the spiral mode is unstable).
    fdcrun diagrams/examples/elevator_step.xml -o elevator_step.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: elevator step of -1 deg">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="40" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], FDC 1.4 trim">
    <param name="value">-0.108711003 0.00809466546 -0.0645833321 0</param>
  </block>
  <block type="Step" name="de_step" doc="elevator deflection change [rad]">
    <param name="time">1</param>
    <param name="initial">0 0 0 0</param>
    <param name="final">-0.017453293 0 0 0</param>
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
  <connect from="de_step.y" to="uaero_total.u2"/>
  <connect from="uaero_total.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>

  <log>
    <signal ref="uaero_total.y"/>
    <signal ref="beaver.x"/>
    <signal ref="beaver.yfp"/>
    <signal ref="beaver.yacc"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
