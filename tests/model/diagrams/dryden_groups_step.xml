<?xml version="1.0" encoding="UTF-8"?>
<!-- lib/turbulence.xml's DrydenGroup1 and DrydenGroup2 driven by a
     constant w = [1 -2 0.5] from rest (a unit-step staircase), for
     tests/model/test_turbulence_groups.c. -->
<diagram name="Dryden groups, step input">
  <include lib="turbulence.xml"/>
  <experiment start="0" stop="4" method="erk" rtol="1e-11" atol="1e-13" dt-out="0.5"/>

  <block type="Constant" name="w"><param name="value">1 -2 0.5</param></block>
  <block type="Constant" name="V"><param name="value">35</param></block>
  <block type="DrydenGroup1" name="g1">
    <param name="V">50</param>
    <param name="Lu">50</param><param name="Lv">100</param><param name="Lw">150</param>
    <param name="sigma_u">1.5</param><param name="sigma_v">2</param><param name="sigma_w">0.5</param>
  </block>
  <block type="DrydenGroup2" name="g2">
    <param name="Lu">50</param><param name="Lv">100</param><param name="Lw">150</param>
    <param name="sigma_u">1.5</param><param name="sigma_v">2</param><param name="sigma_w">0.5</param>
  </block>
  <connect from="w.y" to="g1.w"/>
  <connect from="w.y" to="g2.w"/>
  <connect from="V.y" to="g2.V"/>
  <log>
    <signal ref="g1.gust"/>
    <signal ref="g2.gust"/>
  </log>
</diagram>
