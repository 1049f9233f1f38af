<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver.xml: FDC 1.4's nonlinear DHC-2 Beaver model as one block, "Beaver
  Level 1": inputs uaero, uprop, uwind; the state x and every output vector
  of FDC's model as outports.

  FDC's Level 1 is only an input/output level over Level 2 (Simulink once
  could not carry vectors through top-level ports); fdc's ports carry
  vectors, so the Level 1 type holds Level 2 directly: the groups from
  beaver_level2.xml plus Gravity, Fwind, FMsort and Hlpfcn, which FDC also
  keeps at Level 2.

  Use:
    <include lib="beaver.xml"/>
    <data lib="aircraft/beaver.xml" as="aircraft"/>
    <block type="Beaver" name="beaver">
      <param name="GM1" ref="aircraft.GM1"/>  ... AM, EM, Pcoef, dptcoef
      <param name="x0">35 0.2189 ...</param>
    </block>

  Evaluation follows the data flow (fdcrun check shows it): the integrator
  first (it has no direct feedthrough), then atmosphere and air data,
  Hlpfcn (the sines and cosines of the angles, worked out once for Gravity
  and the equations of motion), aerodynamics and engine, gravity and wind
  forces, FMsort, the 12 ODEs, xdotcorr, xfix, and the additional outputs.
-->
<library xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../docs/fdc.xsd" name="FDC 1.4 Beaver, Level 1">
  <include href="beaver_level2.xml"/>

  <subsystem type="Beaver" doc="FDC 1.4 DHC-2 Beaver, nonlinear model (Level 1)">
    <parameter name="GM1" doc="geometry and mass: cbar b S Ix Iy Iz Jxy Jxz Jyz m"
               unit="m, m, m^2, kg m^2 (x6), kg"/>
    <parameter name="AM" doc="6x19 aerodynamic model, rows CX CY CZ Cl Cm Cn over FDC's regressor"
               unit="-"/>
    <parameter name="EM" doc="6x4 engine model, rows CXp .. Cnp over [dpt, dpt^3, a dpt^2, a^2 dpt]"
               unit="-"/>
    <parameter name="Pcoef" doc="engine power fit c1 .. c7 (P in kW)"/>
    <parameter name="dptcoef" doc="C1 C2 of dpt = C1 + C2 P / (0.5 rho V^3)"/>
    <parameter name="x0" doc="initial state V alpha beta p q r psi theta phi xe ye H"
               unit="m/s, rad (x2), rad/s (x3), rad (x3), m (x3)"/>
    <parameter name="xfix" doc="per state: 1 = free, 0 = held at its initial value (FDC's FIXSTATE)"
               unit="-">1 1 1 1 1 1 1 1 1 1 1 1</parameter>
    <parameter name="alpha0" doc="initial angle of attack, for Flpath's bank angle Phi"
               unit="rad">0</parameter>

    <inport name="uaero" width="4" elements="de da dr df"
            doc="elevator, aileron, rudder, flap deflection [rad]"/>
    <inport name="uprop" width="2" elements="n pz" units="RPM, inches Hg"
            doc="engine speed [RPM], manifold pressure [inches Hg]"/>
    <inport name="uwind" width="6" elements="uw vw ww uwdot vwdot wwdot"
            units="m/s (x3), m/s^2 (x3)"
            doc="wind velocity along the body axes [m/s] and its time derivative [m/s^2]"/>

    <outport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"
             doc="state [m/s, rad, rad, rad/s (x3), rad (x3), m (x3)]"/>
    <outport name="xdot" width="12"
             elements="Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot xedot yedot Hdot"
             doc="time derivative of the state (after xdotcorr and xfix)"/>
    <outport name="yatm" width="5" elements="rho ps T mu g"
             doc="[kg/m^3, Pa, K, kg/(m s), m/s^2]"/>
    <outport name="yad1" width="3" elements="a M qdyn" doc="[m/s, -, Pa]"/>
    <outport name="yad2" width="3" elements="qc Ve Vc" doc="[Pa, m/s, m/s]"/>
    <outport name="yad3" width="3" elements="Tt Re Rc" doc="[K, 1/m, -]"/>
    <outport name="ydl" width="3" elements="pb2V qcV rb2V" doc="dimensionless rates [-]"/>
    <outport name="yhlp" width="11"
             elements="cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi"
             doc="sines and cosines of the angles [-]"/>
    <outport name="yuvw" width="3" elements="u v w" doc="body velocity w.r.t. the air [m/s]"/>
    <outport name="ybvel" width="3" elements="ug vg wg"
             doc="body velocity w.r.t. the ground [m/s]"/>
    <outport name="ypow" width="2" elements="dpt P" doc="[-, kW]"/>
    <outport name="Caero" width="6" elements="CX CY CZ Cl Cm Cn" doc="[-]"/>
    <outport name="Cprop" width="6" elements="CXp CYp CZp Clp Cmp Cnp" doc="[-]"/>
    <outport name="FMaero" width="6" elements="X Y Z L M N" units="N (x3), N m (x3)"/>
    <outport name="FMprop" width="6" elements="X Y Z L M N" units="N (x3), N m (x3)"/>
    <outport name="Fgr" width="3" elements="Xgr Ygr Zgr" doc="gravity force [N]"/>
    <outport name="Fw" width="3" elements="Xw Yw Zw" doc="wind force [N]"/>
    <outport name="Ftot" width="3" elements="Fx Fy Fz" doc="[N]"/>
    <outport name="Mtot" width="3" elements="L M N" doc="[N m]"/>
    <outport name="yacc" width="6" elements="Ax Ay Az axk ayk azk" doc="[g]"/>
    <outport name="yfp" width="4" elements="gamma fpa chi Phi" doc="[rad, g, rad, rad]"/>
    <outport name="ygnd" width="3" elements="gammag chig Vg"
             doc="flight path over the ground [rad, rad, m/s] (not in FDC)"/>

    <!-- Hlpfcn first: it reads only x, and the runtime keeps this order
         among blocks the data flow leaves free. glibc's sin and cos save and
         restore the SSE control word, which waits for the floating-point
         work before it; ahead of the atmosphere's pow they wait for nothing,
         after it they waited for all of it (the derivatives took 158 ns
         instead of 136). -->
    <block type="Hlpfcn" name="hlpfcn"/>
    <block type="AtmosphereAirdata" name="airdata"><param name="GM1" ref="GM1"/></block>
    <block type="AerodynamicsBeaver" name="aero">
      <param name="GM1" ref="GM1"/>
      <param name="AM" ref="AM"/>
    </block>
    <block type="EngineBeaver" name="engine">
      <param name="GM1" ref="GM1"/>
      <param name="EM" ref="EM"/>
      <param name="Pcoef" ref="Pcoef"/>
      <param name="dptcoef" ref="dptcoef"/>
    </block>
    <block type="Gravity" name="gravity"><param name="GM1" ref="GM1"/></block>
    <block type="Fwind" name="fwind"><param name="GM1" ref="GM1"/></block>
    <block type="FMsort" name="fmsort"/>
    <block type="EquationsOfMotionBeaver" name="eom">
      <param name="GM1" ref="GM1"/>
      <param name="AM" ref="AM"/>
      <param name="x0" ref="x0"/>
      <param name="xfix" ref="xfix"/>
    </block>
    <block type="AdditionalOutputs" name="addout">
      <param name="GM1" ref="GM1"/>
      <param name="alpha0" ref="alpha0"/>
    </block>

    <!-- x, from the integrator inside eom, feeds everything. -->
    <connect from="eom.x" to="airdata.x"/>
    <connect from="eom.x" to="hlpfcn.x"/>
    <connect from="eom.x" to="aero.x"/>
    <connect from="airdata.yad1" to="aero.yad1"/>
    <connect from="uaero" to="aero.uaero"/>
    <connect from="eom.x" to="engine.x"/>
    <connect from="airdata.yatm" to="engine.yatm"/>
    <connect from="airdata.yad1" to="engine.yad1"/>
    <connect from="uprop" to="engine.uprop"/>
    <connect from="airdata.yatm" to="gravity.yatm"/>
    <connect from="eom.x" to="gravity.x"/>
    <connect from="hlpfcn.yhlp" to="gravity.yhlp"/>
    <connect from="eom.x" to="fwind.x"/>
    <connect from="uwind" to="fwind.uwind"/>
    <connect from="aero.FMaero" to="fmsort.FMaero"/>
    <connect from="engine.FMprop" to="fmsort.FMprop"/>
    <connect from="gravity.Fgr" to="fmsort.Fgr"/>
    <connect from="fwind.Fw" to="fmsort.Fw"/>
    <connect from="fmsort.Ftot" to="eom.Ftot"/>
    <connect from="fmsort.Mtot" to="eom.Mtot"/>
    <connect from="airdata.yatm" to="eom.yatm"/>
    <connect from="uwind" to="eom.uwind"/>
    <connect from="hlpfcn.yhlp" to="eom.yhlp"/>
    <connect from="eom.x" to="addout.x"/>
    <connect from="eom.xdot" to="addout.xdot"/>
    <connect from="fmsort.Ftot" to="addout.Ftot"/>
    <connect from="gravity.Fgr" to="addout.Fgr"/>

    <connect from="eom.x" to="x"/>
    <connect from="eom.xdot" to="xdot"/>
    <connect from="airdata.yatm" to="yatm"/>
    <connect from="airdata.yad1" to="yad1"/>
    <connect from="airdata.yad2" to="yad2"/>
    <connect from="airdata.yad3" to="yad3"/>
    <connect from="aero.ydl" to="ydl"/>
    <connect from="hlpfcn.yhlp" to="yhlp"/>
    <connect from="eom.yuvw" to="yuvw"/>
    <connect from="eom.ybvel" to="ybvel"/>
    <connect from="engine.ypow" to="ypow"/>
    <connect from="aero.Caero" to="Caero"/>
    <connect from="engine.Cprop" to="Cprop"/>
    <connect from="aero.FMaero" to="FMaero"/>
    <connect from="engine.FMprop" to="FMprop"/>
    <connect from="gravity.Fgr" to="Fgr"/>
    <connect from="fwind.Fw" to="Fw"/>
    <connect from="fmsort.Ftot" to="Ftot"/>
    <connect from="fmsort.Mtot" to="Mtot"/>
    <connect from="addout.yacc" to="yacc"/>
    <connect from="addout.yfp" to="yfp"/>
    <connect from="addout.ygnd" to="ygnd"/>
  </subsystem>
</library>
