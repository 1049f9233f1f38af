<?xml version="1.0" encoding="UTF-8"?>
<!--
  boundary_layer_climb.xml: the Beaver climbing at 2 m/s and 40 m/s from
  10 m, heading North, controls fixed at the still-air trim (fdcrun trim
  diagrams/beaver.xml -\-V 40 -\-H 10 -\-climb-rate 2 -\-free de,da,dr,pz),
  through FDC's boundary-layer wind BLwind: blowing North (psi_w = pi, a
  tailwind), 1.03 m/s at 10 m growing to 2.87 m/s at 300 m. BodyWind gives
  uwind's rate from the profile's slope times the climb rate: a tailwind
  that grows with height takes energy from the aircraft, which climbs
  about 15 m less in 150 s than into the same profile as a headwind
  (-\-set blwind.psi_w=0). The controls are fixed: the spiral mode slowly
  turns the aircraft to the left.
    fdcrun diagrams/examples/boundary_layer_climb.xml -o blclimb.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: climb through the boundary-layer wind">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="150" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.5"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], still-air trim">
    <param name="value">-0.057613802628614069 0.010147836053034941 -0.07217573746607206 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg], still-air trim">
    <param name="value">1800 28.850230781235208</param>
  </block>
  <block type="BLwind" name="blwind" doc="FDC's profile, blowing North"/>
  <block type="BodyWind" name="bodywind"/>

  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <!-- V alpha beta p q r psi theta phi xe ye H: the trimmed 2 m/s climb -->
    <param name="x0">40 0.14285802907965667 -0.021209639571382301 0 0 0 0 0.19289014830404325 0 0 0 10</param>
    <param name="alpha0">0.14285802907965667</param>
  </block>

  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="beaver.x" to="blwind.x"/>
  <connect from="beaver.x" to="bodywind.x"/>
  <connect from="blwind.wind" to="bodywind.wind"/>
  <connect from="blwind.grad" to="bodywind.grad"/>
  <connect from="bodywind.uwind" to="beaver.uwind"/>

  <log>
    <signal ref="beaver.x"/>
    <signal ref="blwind.wind"/>
    <signal ref="bodywind.uwind"/>
    <signal ref="beaver.ygnd"/>
  </log>
  <stop signal="beaver.x.H" below="0" doc="ground contact: the run ends when the aircraft reaches the ground"/>
</diagram>
