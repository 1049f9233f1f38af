<?xml version="1.0" encoding="UTF-8"?>
<!--
  turbulence.xml: FDC's WINDLIB turbulence groups. Each gives the vector
  [ug vg wg ugdot vgdot wgdot] (gusts along the body axes and their rates)
  that adds to the Beaver's uwind (Sum with BodyWind's output, say).

  DrydenGroup1 / DrydenGroup2: the three Dryden filters (UDRYD1, VDRYD1,
  WDRYD1 at a constant airspeed V; UDRYD2, VDRYD2, WDRYD2 with V an
  input), driven by the inport w, three elements of white noise of unit
  two-sided PSD.

  Use:
    <include lib="turbulence.xml"/>
    <block type="DrydenGroup2" name="gusts">
      <param name="L">533.4 533.4 533.4</param>
      <param name="sigma">3.18 3.18 3.18</param>
    </block>
    <connect from="noise.y" to="gusts.w"/>   (a WhiteNoise of width 3, PSD 1)
    (DrydenGroup2: its inport V from the airspeed, a Selector of beaver.x)
  The scale lengths and intensities of MIL-F-8785C come from the block
  MIL8785C (fdcrun help MIL8785C), or use the block Dryden, which takes
  them as inputs.
-->
<library xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../docs/fdc.xsd" name="FDC 1.4 WINDLIB turbulence">
  <subsystem type="DrydenGroup1"
             doc="Dryden gusts at a constant airspeed (FDC's Turbulence Group 1, filters only)">
    <parameter name="V" doc="airspeed the filters are made for" unit="m/s">45</parameter>
    <parameter name="Lu" doc="scale length L_u" unit="m">300</parameter>
    <parameter name="Lv" doc="scale length L_v" unit="m">300</parameter>
    <parameter name="Lw" doc="scale length L_w" unit="m">300</parameter>
    <parameter name="sigma_u" doc="RMS intensity sigma_u" unit="m/s">1</parameter>
    <parameter name="sigma_v" doc="RMS intensity sigma_v" unit="m/s">1</parameter>
    <parameter name="sigma_w" doc="RMS intensity sigma_w" unit="m/s">1</parameter>
    <inport name="w" width="3" doc="white noise of unit two-sided PSD, one element per axis"/>
    <outport name="gust" width="6" elements="ug vg wg ugdot vgdot wgdot"
             units="m/s (x3), m/s^2 (x3)"
             doc="gusts along the body axes [m/s] and their rates [m/s^2]"/>

    <block type="Demux" name="split"><param name="widths">1 1 1</param></block>
    <block type="UDRYD1" name="u">
      <param name="V" ref="V"/><param name="L" ref="Lu"/><param name="sigma" ref="sigma_u"/>
    </block>
    <block type="VDRYD1" name="v">
      <param name="V" ref="V"/><param name="L" ref="Lv"/><param name="sigma" ref="sigma_v"/>
    </block>
    <block type="WDRYD1" name="w">
      <param name="V" ref="V"/><param name="L" ref="Lw"/><param name="sigma" ref="sigma_w"/>
    </block>
    <block type="Mux" name="join"><param name="widths">1 1 1 1 1 1</param></block>

    <connect from="w" to="split.u"/>
    <connect from="split.y1" to="u.w"/>
    <connect from="split.y2" to="v.w"/>
    <connect from="split.y3" to="w.w"/>
    <connect from="u.ug" to="join.u1"/>
    <connect from="v.vg" to="join.u2"/>
    <connect from="w.wg" to="join.u3"/>
    <connect from="u.ugdot" to="join.u4"/>
    <connect from="v.vgdot" to="join.u5"/>
    <connect from="w.wgdot" to="join.u6"/>
    <connect from="join.y" to="gust"/>
  </subsystem>

  <subsystem type="DrydenGroup2"
             doc="Dryden gusts, airspeed as an input (FDC's Turbulence Group 2, filters only)">
    <parameter name="Lu" doc="scale length L_u" unit="m">300</parameter>
    <parameter name="Lv" doc="scale length L_v" unit="m">300</parameter>
    <parameter name="Lw" doc="scale length L_w" unit="m">300</parameter>
    <parameter name="sigma_u" doc="RMS intensity sigma_u" unit="m/s">1</parameter>
    <parameter name="sigma_v" doc="RMS intensity sigma_v" unit="m/s">1</parameter>
    <parameter name="sigma_w" doc="RMS intensity sigma_w" unit="m/s">1</parameter>
    <inport name="w" width="3" doc="white noise of unit two-sided PSD, one element per axis"/>
    <inport name="V" width="1" doc="airspeed [m/s]"/>
    <outport name="gust" width="6" elements="ug vg wg ugdot vgdot wgdot"
             units="m/s (x3), m/s^2 (x3)"
             doc="gusts along the body axes [m/s] and their rates [m/s^2]"/>

    <block type="Demux" name="split"><param name="widths">1 1 1</param></block>
    <block type="UDRYD2" name="u"><param name="L" ref="Lu"/><param name="sigma" ref="sigma_u"/></block>
    <block type="VDRYD2" name="v"><param name="L" ref="Lv"/><param name="sigma" ref="sigma_v"/></block>
    <block type="WDRYD2" name="w"><param name="L" ref="Lw"/><param name="sigma" ref="sigma_w"/></block>
    <block type="Mux" name="join"><param name="widths">1 1 1 1 1 1</param></block>

    <connect from="w" to="split.u"/>
    <connect from="split.y1" to="u.w"/>
    <connect from="split.y2" to="v.w"/>
    <connect from="split.y3" to="w.w"/>
    <connect from="V" to="u.V"/>
    <connect from="V" to="v.V"/>
    <connect from="V" to="w.V"/>
    <connect from="u.ug" to="join.u1"/>
    <connect from="v.vg" to="join.u2"/>
    <connect from="w.wg" to="join.u3"/>
    <connect from="u.ugdot" to="join.u4"/>
    <connect from="v.vgdot" to="join.u5"/>
    <connect from="w.wgdot" to="join.u6"/>
    <connect from="join.y" to="gust"/>
  </subsystem>
</library>
