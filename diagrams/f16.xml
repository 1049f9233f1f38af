<?xml version="1.0" encoding="UTF-8"?>
<!--
  f16.xml: the Stevens and Lewis F-16 (lib/f16.xml over aircraft-independent
  blocks, data lib/aircraft/f16.xml) in straight and level flight at
  502 ft/s, sea level, c.g. at 0.35 cbar. English units: ft, s, slug, lbf;
  the state's angles in rad, the controls in degrees.

  The state, the engine power and the controls are a trim made with

    fdcrun trim diagrams/f16.xml (V 502, H 0, free thtl el ail rdr) -o op.xml

  (every steady-state rate below 2e-14; Stevens and Lewis print thtl 0.1385,
  el -0.7588 deg for this point), so the aircraft holds its speed and height.

    fdcrun diagrams/f16.xml -o f16.csv
    fdcrun diagrams/f16.xml (set f16.xcg=0.30)       another c.g.

  The controls are the Constant u: u.y.thtl (0..1), u.y.el, u.y.ail,
  u.y.rdr (deg). Mass and inertia are the book's rounded 2nd-edition set
  (GM1, GM2: the one its published numbers come from). The physical
  inertias are one option away: (set f16.GM2=0) makes pqrdot work its
  coefficients out from Jx Jy Jz Jxz; the whole physical set, mass
  included, is ref="f16data.GM1_physical" and ref="f16data.GM2_physical"
  below.
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../docs/fdc.xsd" name="F-16 (Stevens and Lewis), level trim at 502 ft/s, sea level, xcg 0.35">
  <include lib="f16.xml"/>
  <data lib="aircraft/f16.xml" as="f16data"/>

  <experiment start="0" stop="60" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.1"/>

  <block type="Constant" name="u" doc="thtl [0..1], el ail rdr [deg], trimmed">
    <param name="value">0.13853496419899336 -0.75877986738716197 0 0</param>
  </block>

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

  <connect from="u.y" to="f16.u"/>


  <!-- Ground contact 1000 ft below the start. The height's origin is the
       atmosphere's sea level, where the book's point is trimmed; a ground at
       H = 0 would end every run that sinks a foot from it. Below sea level
       the air data's formulas go on (denser air) and the thrust tables
       extrapolate from their first interval. -->
  <stop signal="f16.x.H" below="-1000" doc="ground contact, 1000 ft below the sea-level start"/>
  <log>
    <signal ref="f16.x"/>
    <signal ref="f16.POW"/>
    <signal ref="u.y"/>
    <signal ref="f16.yad1"/>
    <signal ref="f16.yload"/>
  </log>
</diagram>
