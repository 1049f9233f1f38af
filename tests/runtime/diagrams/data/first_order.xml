<?xml version="1.0" encoding="UTF-8"?>
<!-- Read with as="plant" by first_order.xml: plant.K = -1/tau. -->
<parameters name="first-order plant">
  <param name="K" doc="-1/tau [1/s]">-0.5</param>
</parameters>
