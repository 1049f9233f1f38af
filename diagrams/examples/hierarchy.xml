<?xml version="1.0" encoding="UTF-8"?>
<!--
  hierarchy.xml: a small hierarchical diagram from generic blocks only, a
  damped oscillator as a subsystem inside a subsystem:

    diagram
      osc: Oscillator            two integrators: v' = a, x' = v
        force: SpringDamper      a = -k x - c v  (two gains and a sum)

  x'' + c x' + k x = 0 with k = 4 1/s^2 (omega = 2 rad/s) and c = 0.4 1/s
  (zeta = c / (2 omega) = 0.1), x(0) = 1, v(0) = 0, so
    x(t) = exp(-zeta omega t) (cos(wd t) + zeta omega / wd sin(wd t)),
    wd = omega sqrt(1 - zeta^2).
  The parameters k and c are given once, on osc, and passed down by ref=.

    fdcrun check diagrams/examples/hierarchy.xml   # 5 blocks, 2 states
    fdcrun diagrams/examples/hierarchy.xml         # osc.x and osc.v every 0.1 s
-->
<diagram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="damped oscillator, two levels of subsystems">

  <subsystem type="SpringDamper" doc="restoring acceleration a = -k x - c v">
    <parameter name="k" unit="1/s^2" doc="stiffness over mass"/>
    <parameter name="c" unit="1/s" doc="damping over mass"/>
    <inport name="x" width="1"/>
    <inport name="v" width="1"/>
    <outport name="a" width="1"/>
    <block type="Gain" name="spring"><param name="K" ref="k"/></block>
    <block type="Gain" name="damper"><param name="K" ref="c"/></block>
    <block type="Sum" name="sum"><param name="signs">--</param></block>
    <connect from="x" to="spring.u"/>
    <connect from="v" to="damper.u"/>
    <connect from="spring.y" to="sum.u1"/>
    <connect from="damper.y" to="sum.u2"/>
    <connect from="sum.y" to="a"/>
  </subsystem>

  <subsystem type="Oscillator" doc="x'' = -k x - c v, from rest at x0">
    <parameter name="k" unit="1/s^2"/>
    <parameter name="c" unit="1/s"/>
    <parameter name="x0" unit="m">1</parameter>
    <outport name="x" width="1"/>
    <outport name="v" width="1"/>
    <block type="Integrator" name="vel"><param name="x0">0</param></block>
    <block type="Integrator" name="pos"><param name="x0" ref="x0"/></block>
    <block type="SpringDamper" name="force">
      <param name="k" ref="k"/>
      <param name="c" ref="c"/>
    </block>
    <connect from="pos.y" to="force.x"/>
    <connect from="vel.y" to="force.v"/>
    <connect from="force.a" to="vel.u"/>
    <connect from="vel.y" to="pos.u"/>
    <connect from="pos.y" to="x"/>
    <connect from="vel.y" to="v"/>
  </subsystem>

  <experiment start="0" stop="20" method="erk" rtol="1e-10" atol="1e-12" dt-out="0.1"/>

  <block type="Oscillator" name="osc">
    <param name="k">4</param>
    <param name="c">0.4</param>
  </block>

  <log>
    <signal ref="osc.x"/>
    <signal ref="osc.v"/>
  </log>
</diagram>
