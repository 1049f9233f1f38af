<?xml version="1.0" encoding="UTF-8"?>
<!--
  f16_coordinated_turn.xml: the F-16 in a steady coordinated turn to the
  right at 0.3 rad/s (17.2 deg/s), 502 ft/s, sea level, xcg 0.35, made with

    fdcrun trim diagrams/f16.xml (V 502, H 0, turn-rate 17.188733853924695,
                                  free thtl el ail rdr)

  (the coordination constraint takes g0 = 32.17 ft/s^2 from the aircraft's
  f16.g0). Bank 78.3 deg, alpha 13.7 deg, POW 64 % (afterburner): psi
  grows at 0.3 rad/s and the aircraft flies a circle of 502/0.3 = 1673 ft
  radius at constant height.
    fdcrun diagrams/examples/f16_coordinated_turn.xml -o f16_turn.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="F-16: steady coordinated turn at 0.3 rad/s, 502 ft/s">
  <include lib="f16.xml"/>
  <data lib="aircraft/f16.xml" as="f16data"/>

  <experiment start="0" stop="20" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.05"/>

  <block type="Constant" name="u" doc="thtl [0..1], el ail rdr [deg]: the turn trim">
    <param name="value">0.83496001805581688 -1.4817671348734189 0.09552655225311342 -0.41179818137461532</param>
  </block>
  <block type="Fcn" name="controls" doc="the controls as they are">
    <param name="inputs">thtl el ail rdr</param>
    <param name="y">thtl; el; ail; rdr</param>
    <param name="outputs">y1 y2 y3 y4</param>
  </block>
  <connect from="u.y" to="controls.u1"/>

  <block type="F16" name="f16">
    <param name="GM1" ref="f16data.GM1"/>
    <param name="GM2" ref="f16data.GM2"/>
    <param name="g0" ref="f16data.g0"/>
    <param name="xcg">0.35</param>
    <param name="xcgr" ref="f16data.xcgr"/>
    <param name="he" ref="f16data.he"/>
    <param name="alpha_bp" ref="f16data.alpha_bp"/>
    <param name="de_bp" ref="f16data.de_bp"/>
    <param name="absbeta_bp" ref="f16data.absbeta_bp"/>
    <param name="beta_bp" ref="f16data.beta_bp"/>
    <param name="mach_bp" ref="f16data.mach_bp"/>
    <param name="h_bp" ref="f16data.h_bp"/>
    <param name="DAMP" ref="f16data.DAMP"/>
    <param name="CX0" ref="f16data.CX0"/>
    <param name="CZ0" ref="f16data.CZ0"/>
    <param name="Cm0" ref="f16data.Cm0"/>
    <param name="Cl0" ref="f16data.Cl0"/>
    <param name="Cn0" ref="f16data.Cn0"/>
    <param name="DLDA" ref="f16data.DLDA"/>
    <param name="DLDR" ref="f16data.DLDR"/>
    <param name="DNDA" ref="f16data.DNDA"/>
    <param name="DNDR" ref="f16data.DNDR"/>
    <param name="Tidle" ref="f16data.Tidle"/>
    <param name="Tmil" ref="f16data.Tmil"/>
    <param name="Tmax" ref="f16data.Tmax"/>
    <!-- V alpha beta p q r psi theta phi xe ye H -->
    <param name="x0">502 0.23926279906774117 0.0005062688363354752 -0.014996193845221001 0.29338110788625499 0.060849319680585996 0 0.050008153738436346 1.3662888227348646 0 0 0</param>
    <param name="POW0">64.123608724973451</param>
    <param name="alpha0">0.23926279906774117</param>
  </block>

  <connect from="controls.y1" to="f16.u"/>


  <!-- Ground contact 1000 ft below the start. The height's origin is the
       atmosphere's sea level, where the book's point is trimmed; a ground at
       H = 0 would end every run that sinks a foot from it. Below sea level
       the air data's formulas go on (denser air) and the thrust tables
       extrapolate from their first interval. -->
  <stop signal="f16.x.H" below="-1000" doc="ground contact, 1000 ft below the sea-level start"/>
  <log>
    <signal ref="f16.x"/>
    <signal ref="f16.POW"/>
    <signal ref="f16.yload"/>
  </log>
</diagram>
