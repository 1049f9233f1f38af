<?xml version="1.0" encoding="UTF-8"?>
<!-- noise_hold.xml with a second noise block added (another path), for
     tests/model/test_noise_runs.c: the first block's samples must not
     change. -->
<diagram name="white noise, held, and another">
  <experiment start="0" stop="3" rtol="1e-10" atol="1e-12" dt-out="0.02" seed="5"/>
  <block type="WhiteNoise" name="extra">
    <param name="PSD">1</param>
    <param name="Ts">0.03</param>
  </block>
  <block type="WhiteNoise" name="noise">
    <param name="PSD">0.1 0.4</param>
    <param name="Ts">0.1</param>
  </block>
  <block type="Integrator" name="sum"><param name="x0">0 0</param></block>
  <block type="Integrator" name="sum2"/>
  <connect from="noise.y" to="sum.u"/>
  <connect from="extra.y" to="sum2.u"/>
  <log>
    <signal ref="noise.y"/>
    <signal ref="sum.y"/>
  </log>
</diagram>
