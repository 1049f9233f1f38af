<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver_turbulence_group.xml: the Beaver trimmed for level flight at 45 m/s
  and 1000 ft (as beaver_turbulence.xml), controls fixed, in moderate
  turbulence from FDC's Turbulence Group 2 (lib/turbulence.xml's
  TurbulenceGroup2: its own white noise at 100 Hz, the three Dryden filters
  at the aircraft's airspeed) with MIL-F-8785C's values at 1000 ft worked
  out by hand: the low-altitude formulas at h = 1000 ft give
  0.177 + 0.000823 h = 1, so L_u = L_v = L_w = 1000 ft = 304.8 m and
  sigma_u = sigma_v = sigma_w = 0.1 W20 = 0.1 * 30 knots = 1.543 m/s.
  The noise's stream: the experiment's seed and the path gusts.noise.
    fdcrun diagrams/examples/beaver_turbulence_group.xml -o turbulence.csv
-->
<diagram name="Beaver: level flight in turbulence from FDC's Turbulence Group 2">
  <include lib="beaver.xml"/>
  <include lib="turbulence.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>
  <experiment start="0" stop="60" method="erk" rtol="1e-6" atol="1e-8" dt-out="0.1" seed="1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], level trim at 45 m/s, 304.8 m">
    <param name="value">-0.026052300910742326 0.0093160757042291768 -0.043823762119923261 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg]">
    <param name="value">1800 23.106067481349484</param>
  </block>

  <block type="Selector" name="V" doc="airspeed from x"><param name="indices">1</param></block>
  <block type="TurbulenceGroup2" name="gusts">
    <param name="Lu">304.8</param><param name="Lv">304.8</param><param name="Lw">304.8</param>
    <param name="sigma_u">1.543</param><param name="sigma_v">1.543</param><param name="sigma_w">1.543</param>
    <param name="Ts">0.01</param>
  </block>

  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <param name="x0">45 0.12182056881435327 -0.013509445420280099 0 0 0 0 0.12182056881435326 0 0 0 304.8</param>
    <param name="alpha0">0.12182056881435327</param>
  </block>

  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="beaver.x" to="V.u"/>
  <connect from="V.y" to="gusts.V"/>
  <connect from="gusts.gust" to="beaver.uwind"/>

  <log>
    <signal ref="beaver.x"/>
    <signal ref="gusts.gust"/>
    <signal ref="beaver.yacc"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
