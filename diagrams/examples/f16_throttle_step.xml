<?xml version="1.0" encoding="UTF-8"?>
<!--
  f16_throttle_step.xml: the F-16 from its trim at 502 ft/s, sea level,
  xcg 0.35, given a throttle step from 0.1385 to 0.6385 at t = 1 s. The
  commanded power TGEAR(0.6385) = 41.5 % is below military power, so the
  engine follows it through the book's lag: 1/tau = RTAU(dp), 1 1/s for a
  gap of at most 25 %, 1.9 - 0.036 dp for a larger one (0.41 1/s for the
  32.5 % of this step); POW rises from 9 % to 41.5 % in about 5 s, and
  the aircraft speeds up. (Open loop, the F-16 at xcg 0.35 has a slow
  unstable pitch root, T2 = 7 s, so the run stops at 12 s.)
    fdcrun diagrams/examples/f16_throttle_step.xml -o f16_throttle.csv
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="F-16: throttle step at 502 ft/s (the power lag)">
  <include lib="f16.xml"/>
  <data lib="aircraft/f16.xml" as="f16data"/>

  <experiment start="0" stop="12" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.02"/>

  <block type="Constant" name="u" doc="thtl [0..1], el ail rdr [deg]: the trim at 502 ft/s">
    <param name="value">0.13853496419899336 -0.75877986738716197 0 0</param>
  </block>
  <block type="Step" name="step" doc="throttle change">
    <param name="time">1</param>
    <param name="initial">0</param>
    <param name="final">0.5</param>
  </block>
  <!-- the trimmed controls plus the manoeuvre -->
  <block type="Fcn" name="controls">
    <param name="inputs">thtl0 el0 ail0 rdr0; dthtl</param>
    <param name="y">thtl = thtl0 + dthtl; el = el0; ail = ail0; rdr = rdr0</param>
    <param name="outputs">thtl el ail rdr</param>
  </block>
  <connect from="u.y" to="controls.u1"/>
  <connect from="step.y" to="controls.u2"/>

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
    <param name="x0">502 0.036910941446854244 0 0 0 0 0 0.036910941446854237 0 0 0 0</param>
    <param name="POW0">8.9964605750826419</param>
    <param name="alpha0">0.036910941446854244</param>
  </block>

  <connect from="controls.y1" to="f16.u"/>


  <!-- Ground contact 1000 ft below the start. The height's origin is the
       atmosphere's sea level, where the book's point is trimmed; a ground at
       H = 0 would end every run that sinks a foot from it. Below sea level
       the air data's formulas go on (denser air) and the thrust tables
       extrapolate from their first interval. -->
  <stop signal="f16.x.H" below="-1000" doc="ground contact, 1000 ft below the sea-level start"/>
  <log>
    <signal ref="controls.y1"/>
    <signal ref="f16.POW"/>
    <signal ref="f16.ypow"/>
    <signal ref="f16.x.V"/>
    <signal ref="f16.x.H"/>
    <signal ref="f16.x.alpha"/>
  </log>
</diagram>
