<?xml version="1.0" encoding="UTF-8"?>
<!--
  constant_wind.xml: FDC 1.4's level trim flown in a steady 5 m/s wind
  blowing from the north (the aircraft heads north, psi = 0), i.e. a
  headwind. uwind holds the wind along the body axes: the Earth-axes wind
  (-5, 0, 0) m/s turned through the pitch angle theta = 0.218893146 rad,
  uw = -5 cos(theta) = -4.880691999, ww = -5 sin(theta) = -1.085746568.
  A steady wind changes nothing relative to the air (Fwind is zero while
  p = q = r = 0 and uwdot = vwdot = wwdot = 0): V, alpha and H stay at
  their trimmed values, and only the ground speed drops by 5 m/s
  (xedot about 30 m/s instead of 35).
    fdcrun diagrams/examples/constant_wind.xml -o constant_wind.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: level trim in a 5 m/s headwind">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], FDC 1.4 trim">
    <param name="value">-0.108711003 0.00809466546 -0.0645833321 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg], FDC 1.4 trim">
    <param name="value">1800 21.3996401</param>
  </block>
  <block type="Constant" name="uwind" doc="uw vw ww [m/s], uwdot vwdot wwdot [m/s^2]: 5 m/s headwind">
    <param name="value">-4.880691999 0 -1.085746568 0 0 0</param>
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

  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>

  <log>
    <signal ref="beaver.x"/>
    <signal ref="beaver.xdot"/>
    <signal ref="beaver.ygnd"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
