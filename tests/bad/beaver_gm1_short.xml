<!-- expect once: inc/gm1_nine_values.xml:4: parameter 'GM1' must be a vector of 10 values, got 1x9 -->
<diagram name="the Beaver with a GM1 of 9 numbers in its data file">
  <include lib="beaver.xml"/>
  <data lib="aircraft/beaver.xml" as="aircraft"/>
  <data href="inc/gm1_nine_values.xml" as="short"/>
  <block type="Beaver" name="beaver">
    <param name="GM1" ref="short.GM1"/>
    <param name="AM" ref="aircraft.AM"/>
    <param name="EM" ref="aircraft.EM"/>
    <param name="Pcoef" ref="aircraft.Pcoef"/>
    <param name="dptcoef" ref="aircraft.dptcoef"/>
    <param name="x0">35 0.2 0 0 0 0 0 0.2 0 0 0 1000</param>
  </block>
  <block type="Constant" name="uaero"><param name="value">0 0 0 0</param></block>
  <block type="Constant" name="uprop"><param name="value">1800 20</param></block>
  <block type="Constant" name="uwind"><param name="value">0 0 0 0 0 0</param></block>
  <connect from="uaero.y" to="beaver.uaero"/>
  <connect from="uprop.y" to="beaver.uprop"/>
  <connect from="uwind.y" to="beaver.uwind"/>
</diagram>
