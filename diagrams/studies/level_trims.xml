<?xml version="1.0" encoding="UTF-8"?>
<!--
  level_trims.xml: a grid of the Beaver's level trims over airspeed and
  height (FDC 1.4's ACTRIM for each point), no flight: one row per point
  with the elevator, aileron, rudder and manifold pressure it needs.
    fdcrun batch diagrams/studies/level_trims.xml -o level_trims.csv
-->
<batch xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" diagram="../beaver.xml" name="Beaver level trims">
  <grid>
    <range name="V" target="trim.V" from="35" to="55" count="5"/>
    <values name="H" target="trim.H" list="0 609.6 1500 3000"/>
  </grid>
  <trim kind="level" free="de,da,dr,pz" fly="false"/>
  <metric name="alpha" of="trim" var="alpha"/>
  <metric name="de" of="trim" var="de"/>
  <metric name="pz" of="trim" var="pz"/>
  <metric name="residual" of="trim" var="residual"/>
</batch>
