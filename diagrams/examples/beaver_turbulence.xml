<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver_turbulence.xml: the Beaver trimmed for level flight at 45 m/s and
  1000 ft (304.8 m) (fdcrun trim diagrams/beaver.xml -\-V 45 -\-H 304.8
  -\-free de,da,dr,pz), controls fixed, in moderate turbulence: MIL-F-8785C's
  Dryden model with its intensities and scale lengths from the height
  (MIL8785C: at 1000 ft, moderate, L_u = L_v = L_w = 1000 ft = 304.8 m and
  sigma_u = sigma_v = sigma_w = 0.1 * 30 knots = 1.543 m/s), three filters
  (Dryden) at the aircraft's own airspeed, driven by WhiteNoise of unit PSD
  sampled at 100 Hz. The gusts and their rates are the Beaver's uwind.
  Another realisation: -\-seed N (or seed= on the experiment).
    fdcrun diagrams/examples/beaver_turbulence.xml -o turbulence.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: level flight in moderate turbulence at 1000 ft">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-6" atol="1e-8" dt-out="0.1" seed="1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], level trim at 45 m/s, 304.8 m">
    <param name="value">-0.026052300910742326 0.0093160757042291768 -0.043823762119923261 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg]">
    <param name="value">1800 23.106067481349484</param>
  </block>

  <block type="Selector" name="V" doc="airspeed from x"><param name="indices">1</param></block>
  <block type="Selector" name="H" doc="height from x"><param name="indices">12</param></block>
  <block type="MIL8785C" name="intensity"><param name="level">moderate</param></block>
  <block type="WhiteNoise" name="noise">
    <param name="PSD">1 1 1</param>
    <param name="Ts">0.01</param>
  </block>
  <block type="Dryden" name="gusts"/>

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
  <connect from="beaver.x" to="H.u"/>
  <connect from="H.y" to="intensity.h"/>
  <connect from="noise.y" to="gusts.w"/>
  <connect from="V.y" to="gusts.V"/>
  <connect from="intensity.sigma" to="gusts.sigma"/>
  <connect from="intensity.L" to="gusts.L"/>
  <connect from="gusts.gust" to="beaver.uwind"/>

  <log>
    <signal ref="beaver.x"/>
    <signal ref="gusts.gust"/>
    <signal ref="beaver.yacc"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
