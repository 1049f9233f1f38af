<!-- expect: 17: width mismatch: port 'beaver.uprop' is declared with width 2 but carries 'uprop.y' of width 3 -->
<diagram name="the Beaver whose manifold pressure is written with a decimal comma">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>
  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <param name="x0">35 0.2 0 0 0 0 0 0.2 0 0 0 1000</param>
  </block>
  <block type="Constant" name="uaero"><param name="value">0 0 0 0</param></block>
  <block type="Constant" name="uprop"><param name="value">1800 21,3996</param></block>
  <block type="Constant" name="uwind"><param name="value">0 0 0 0 0 0</param></block>
  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>
</diagram>
