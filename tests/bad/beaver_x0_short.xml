<!-- expect once: 11: 'x0' has 11 values, but 'beaver.x' takes width 12 -->
<diagram name="the Beaver given an initial state of 11 numbers (H left out)">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>
  <block type="Beaver" name="beaver">
    <param name="GM1" ref="aircraft.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <param name="x0">35 0.2 0 0 0 0 0 0.2 0 0 0</param>
  </block>
  <block type="Constant" name="uaero"><param name="value">0 0 0 0</param></block>
  <block type="Constant" name="uprop"><param name="value">1800 20</param></block>
  <block type="Constant" name="uwind"><param name="value">0 0 0 0 0 0</param></block>
  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>
</diagram>
