<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver.xml: FDC 1.4's DHC-2 Beaver flying its published level trim:
  V = 35 m/s at H = 609.6 m (2000 ft), gamma = 0, n = 1800 RPM, flaps up,
  still air. The state and the inputs are a trim made with

    fdcrun trim diagrams/beaver.xml (V 35, H 609.6, free de da dr pz) -o op.xml

  (every steady-state rate below 1e-13; FDC 1.4's published trim agrees to
  its printed digits: 4e-8 rad, 2e-6 inches Hg), so the aircraft holds its
  speed and height for the whole minute.

    fdcrun diagrams/beaver.xml -o beaver.csv      one row per 0.1 s
    fdcrun check diagrams/beaver.xml              blocks in evaluation order

  The inputs are Constant blocks called uaero, uprop and uwind: operating
  points and the trim command address them as uaero.y.de, uprop.y.pz, ...
  Another aircraft: change the <data> line (see beaver_heavy.xml).
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../docs/fdc.xsd" name="DHC-2 Beaver, FDC 1.4 level trim at 35 m/s, 2000 ft">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], trimmed">
    <param name="value">-0.10871096192693265 0.0080946660498036269 -0.06458331425498709 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg], trimmed">
    <param name="value">1800 21.399641860987099</param>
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
    <param name="x0">35 0.21889310542981011 -0.02259560311541655 0 0 0 0 0.21889310542981008 0 0 0 609.6</param>
    <param name="alpha0">0.21889310542981011</param>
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
