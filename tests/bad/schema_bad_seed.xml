<!-- expect: 3: attribute 'seed': '-4' is not a valid value -->
<diagram name="a negative seed">
  <experiment start="0" stop="1" seed="-4"/>
  <block type="Constant" name="c"><param name="value">1</param></block>
  <block type="Integrator" name="i"/>
  <connect from="c.y" to="i.u"/>
</diagram>
