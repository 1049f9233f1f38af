<?xml version="1.0" encoding="UTF-8"?>
<!--
  turbulence.xml: FDC's WINDLIB turbulence groups. Each gives the vector
  [ug vg wg ugdot vgdot wgdot] (gusts along the body axes and their rates)
  that adds to the Beaver's uwind (Sum with BodyWind's output, say).

  TurbulenceGroup1 / TurbulenceGroup2: FDC's Turbulence Group 1 and 2,
  noise included: a WhiteNoise of unit two-sided PSD per axis, sampled
  every Ts, drives the three Dryden filters (UDRYD1, VDRYD1, WDRYD1 at a
  constant airspeed V; UDRYD2, VDRYD2, WDRYD2 with V an input). The
  noise's stream comes from the experiment's seed (<experiment seed>,
  -\-seed), the group's seed parameter and the noise block's own path
  (<group name>.noise), so two groups in one diagram are independent and
  adding a block changes neither.

  DrydenGroup1 / DrydenGroup2: the same filters without the noise, for
  noise of one's own: the inport w, three elements of white noise of unit
  two-sided PSD.

  Use:
    <include lib="turbulence.xml"/>
    <block type="TurbulenceGroup2" name="gusts">
      <param name="Lu">533.4</param> ... <param name="sigma_w">3.18</param>
    </block>
    <connect from="V.y" to="gusts.V"/>   (the airspeed, a Selector of beaver.x)
    <connect from="gusts.gust" to="beaver.uwind"/>
  or, with one's own noise:
    <block type="DrydenGroup2" name="gusts"> ... </block>
    <connect from="noise.y" to="gusts.w"/>   (a WhiteNoise of width 3, PSD 1)
  The scale lengths and intensities of MIL-F-8785C come from the block
  MIL8785C (fdcrun help MIL8785C), or use the block Dryden, which takes
  them as inputs.
-->
<library name="FDC 1.4 WINDLIB turbulence">
  <subsystem type="DrydenGroup1"
             doc="Dryden gusts at a constant airspeed (FDC's Turbulence Group 1 without its noise: w in)">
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
             doc="Dryden gusts, airspeed as an input (FDC's Turbulence Group 2 without its noise: w in)">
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
  <subsystem type="TurbulenceGroup1"
             doc="Dryden gusts at a constant airspeed, white noise included (FDC's Turbulence Group 1)">
    <parameter name="V" doc="airspeed the filters are made for" unit="m/s">45</parameter>
    <parameter name="Lu" doc="scale length L_u" unit="m">300</parameter>
    <parameter name="Lv" doc="scale length L_v" unit="m">300</parameter>
    <parameter name="Lw" doc="scale length L_w" unit="m">300</parameter>
    <parameter name="sigma_u" doc="RMS intensity sigma_u" unit="m/s">1</parameter>
    <parameter name="sigma_v" doc="RMS intensity sigma_v" unit="m/s">1</parameter>
    <parameter name="sigma_w" doc="RMS intensity sigma_w" unit="m/s">1</parameter>
    <parameter name="Ts" doc="sample period of the white noise" unit="s">0.01</parameter>
    <parameter name="seed" doc="the group's own seed (with the experiment's and the path)">0</parameter>
    <outport name="gust" width="6" elements="ug vg wg ugdot vgdot wgdot"
             doc="gusts along the body axes [m/s] and their rates [m/s^2]"/>

    <block type="WhiteNoise" name="noise" doc="unit two-sided PSD, one stream per axis">
      <param name="PSD">1 1 1</param>
      <param name="Ts" ref="Ts"/>
      <param name="seed" ref="seed"/>
    </block>
    <block type="DrydenGroup1" name="filters">
      <param name="V" ref="V"/>
      <param name="Lu" ref="Lu"/><param name="Lv" ref="Lv"/><param name="Lw" ref="Lw"/>
      <param name="sigma_u" ref="sigma_u"/><param name="sigma_v" ref="sigma_v"/>
      <param name="sigma_w" ref="sigma_w"/>
    </block>
    <connect from="noise.y" to="filters.w"/>
    <connect from="filters.gust" to="gust"/>
  </subsystem>

  <subsystem type="TurbulenceGroup2"
             doc="Dryden gusts, airspeed as an input, white noise included (FDC's Turbulence Group 2)">
    <parameter name="Lu" doc="scale length L_u" unit="m">300</parameter>
    <parameter name="Lv" doc="scale length L_v" unit="m">300</parameter>
    <parameter name="Lw" doc="scale length L_w" unit="m">300</parameter>
    <parameter name="sigma_u" doc="RMS intensity sigma_u" unit="m/s">1</parameter>
    <parameter name="sigma_v" doc="RMS intensity sigma_v" unit="m/s">1</parameter>
    <parameter name="sigma_w" doc="RMS intensity sigma_w" unit="m/s">1</parameter>
    <parameter name="Ts" doc="sample period of the white noise" unit="s">0.01</parameter>
    <parameter name="seed" doc="the group's own seed (with the experiment's and the path)">0</parameter>
    <inport name="V" width="1" doc="airspeed [m/s]"/>
    <outport name="gust" width="6" elements="ug vg wg ugdot vgdot wgdot"
             doc="gusts along the body axes [m/s] and their rates [m/s^2]"/>

    <block type="WhiteNoise" name="noise" doc="unit two-sided PSD, one stream per axis">
      <param name="PSD">1 1 1</param>
      <param name="Ts" ref="Ts"/>
      <param name="seed" ref="seed"/>
    </block>
    <block type="DrydenGroup2" name="filters">
      <param name="Lu" ref="Lu"/><param name="Lv" ref="Lv"/><param name="Lw" ref="Lw"/>
      <param name="sigma_u" ref="sigma_u"/><param name="sigma_v" ref="sigma_v"/>
      <param name="sigma_w" ref="sigma_w"/>
    </block>
    <connect from="noise.y" to="filters.w"/>
    <connect from="V" to="filters.V"/>
    <connect from="filters.gust" to="gust"/>
  </subsystem>
</library>
