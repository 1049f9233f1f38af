<?xml version="1.0" encoding="UTF-8"?>
<!--
  microburst_approach.xml: the Beaver on a 3 degree approach at 40 m/s from
  300 m, heading North, controls fixed at the still-air trim (fdcrun trim
  diagrams/beaver.xml -\-V 40 -\-H 300 -\-gamma -3 -\-free de,da,dr,pz),
  through an Oseguera-Bowles microburst centred 2500 m ahead: R = 1000 m,
  zstar = 600 m, eps = 30 m, lambda = 0.02 1/s (outflow up to 5.1 m/s,
  downflow about 3.5 m/s at the centre at 170 m). First the outflow is a
  headwind (the airspeed rises and the aircraft balloons), then the
  downdraft, then the tailwind on the far side takes airspeed and height
  away: the classic wind-shear encounter. BodyWind gives uwind with the
  change of the wind along the flight path, which is what makes the shear
  felt. In still air (-\-set burst.lambda=0) the descent would reach the
  ground after 300 / (40 sin 3 deg) = 143 s and be 91 m up at 100 s;
  through the microburst it is down to about 10 m by then. The run stops at
  100 s, or on reaching the ground.
    fdcrun diagrams/examples/microburst_approach.xml -o microburst.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="Beaver: approach through a microburst">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>

  <experiment start="0" stop="100" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.5"/>

  <block type="Constant" name="uaero" doc="de da dr df [rad], still-air trim">
    <param name="value">-0.045207928324761268 0.0096784376731260738 -0.039528399567648059 0</param>
  </block>
  <block type="Constant" name="uprop" doc="n [RPM], pz [inches Hg], still-air trim">
    <param name="value">1800 14.656873721571348</param>
  </block>
  <block type="Microburst" name="burst">
    <param name="centre">2500 0</param>
    <param name="R">1000</param>
    <param name="zstar">600</param>
    <param name="eps">30</param>
    <param name="lambda">0.02</param>
  </block>
  <block type="BodyWind" name="bodywind"/>

  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <!-- V alpha beta p q r psi theta phi xe ye H: the trimmed 3 degree descent -->
    <param name="x0">40 0.17192811064274727 -0.0138698237033662 0 0 0 0 0.11956319178325815 0 0 0 300</param>
    <param name="alpha0">0.17192811064274727</param>
  </block>

  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="beaver.x" to="burst.x"/>
  <connect from="beaver.x" to="bodywind.x"/>
  <connect from="burst.wind" to="bodywind.wind"/>
  <connect from="burst.grad" to="bodywind.grad"/>
  <connect from="bodywind.uwind" to="beaver.uwind"/>

  <stop signal="beaver.x.H" below="0" exit="0" doc="ground contact"/>

  <log>
    <signal ref="beaver.x"/>
    <signal ref="burst.wind"/>
    <signal ref="bodywind.uwind"/>
    <signal ref="beaver.ygnd"/>
  </log>
</diagram>
