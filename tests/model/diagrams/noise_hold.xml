<?xml version="1.0" encoding="UTF-8"?>
<!-- WhiteNoise sampled at Ts = 0.1 s, logged every 0.02 s, with a state
     integrating it (so that the solver runs), for
     tests/model/test_noise_runs.c. -->
<diagram name="white noise, held">
  <experiment start="0" stop="3" rtol="1e-10" atol="1e-12" dt-out="0.02" seed="5"/>
  <block type="WhiteNoise" name="noise">
    <param name="PSD">0.1 0.4</param>
    <param name="Ts">0.1</param>
  </block>
  <block type="Integrator" name="sum"><param name="x0">0 0</param></block>
  <connect from="noise.y" to="sum.u"/>
  <log>
    <signal ref="noise.y"/>
    <signal ref="sum.y"/>
  </log>
</diagram>
