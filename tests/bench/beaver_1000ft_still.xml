<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver_1000ft_still.xml: for bench_turbulence, the still-air twin of
  diagrams/examples/beaver_turbulence.xml: the same trim (45 m/s, 304.8 m,
  controls fixed), the same experiment, no disturbance blocks.
-->
<diagram name="Beaver: level flight in still air at 1000 ft">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-6" atol="1e-8" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], level trim at 45 m/s, 304.8 m">
    <param name="value">-0.026052300910742326 0.0093160757042291768 -0.043823762119923261 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg]">
    <param name="value">1800 23.106067481349484</param>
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
    <param name="x0">45 0.12182056881435327 -0.013509445420280099 0 0 0 0 0.12182056881435326 0 0 0 304.8</param>
    <param name="alpha0">0.12182056881435327</param>
  </block>

  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>

  <log>
    <signal ref="beaver.x"/>
  </log>
</diagram>
