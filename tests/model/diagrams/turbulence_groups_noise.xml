<?xml version="1.0" encoding="UTF-8"?>
<!-- lib/turbulence.xml's TurbulenceGroup1 (noise every 0.02 s) and
     TurbulenceGroup2 (every 0.01 s) with their noise logged, for
     tests/model/test_turbulence_groups.c; a second TurbulenceGroup2 at
     another path has a stream of its own. -->
<diagram name="Turbulence groups with their own noise">
  <include lib="turbulence.xml"/>
  <experiment start="0" stop="2" method="erk" rtol="1e-8" atol="1e-10" dt-out="0.01" seed="3"/>

  <block type="Constant" name="V"><param name="value">35</param></block>
  <block type="TurbulenceGroup1" name="t1">
    <param name="V">50</param>
    <param name="Lu">50</param><param name="Lv">100</param><param name="Lw">150</param>
    <param name="sigma_u">1.5</param><param name="sigma_v">2</param><param name="sigma_w">0.5</param>
    <param name="Ts">0.02</param>
  </block>
  <block type="TurbulenceGroup2" name="t2">
    <param name="Lu">50</param><param name="Lv">100</param><param name="Lw">150</param>
    <param name="sigma_u">1.5</param><param name="sigma_v">2</param><param name="sigma_w">0.5</param>
  </block>
  <block type="TurbulenceGroup2" name="other">
    <param name="Lu">50</param><param name="Lv">100</param><param name="Lw">150</param>
    <param name="sigma_u">1.5</param><param name="sigma_v">2</param><param name="sigma_w">0.5</param>
  </block>
  <connect from="V.y" to="t2.V"/>
  <connect from="V.y" to="other.V"/>
  <log>
    <signal ref="t1.gust"/>
    <signal ref="t1.noise.y"/>
    <signal ref="t2.gust"/>
    <signal ref="t2.noise.y"/>
    <signal ref="other.gust"/>
  </log>
</diagram>
