<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver_level2.xml: the groups of FDC 1.4's Beaver model (Level 2, "Beaver
  dynamics and output equations"), one subsystem type each, built from the
  C blocks in blocks/. Beaver Level 1 (lib/beaver.xml) wires them together.

  Where FDC puts a block (FDC 1.4 manual, chapter 8, and the block help):
    Airdata Group                    Atmosph, Airdata1, Airdata2, Airdata3
    Aerodynamics Group (Beaver)      Dimless, Aeromod, FMdims
    Engine Group (Beaver)            Power, Engmod, FMdims
    Aircraft Equations of Motion     uvw, 12 ODEs, xdotcorr, xfix, Integrator
      12 ODEs                        Vabdot, pqrdot, Eulerdot, xyHdot, Mux
    Additional Outputs               Accel, Flpath
  Gravity, Fwind, FMsort and Hlpfcn are single blocks at Level 2 itself
  (lib/beaver.xml). Hlpfcn works out the sines and cosines of the angles
  once per evaluation; Gravity and the blocks of the equations of motion (uvw,
  Vabdot, Eulerdot, xyHdot, xdotcorr) read them from its output yhlp, which
  enters the groups below through an inport.

  No group holds an aircraft number: GM1, AM, EM, Pcoef and dptcoef are
  parameters, passed down from the Beaver block, which gets them from a data
  file such as lib/aircraft/beaver.xml.
-->
<library xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../docs/fdc.xsd" name="FDC 1.4 Beaver, Level 2 groups">

  <subsystem type="AtmosphereAirdata"
             doc="FDC's Airdata Group: ISA atmosphere, then air data 1, 2 and 3">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m (Airdata3 uses cbar)"/>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <outport name="yatm" width="5" elements="rho ps T mu g"/>
    <outport name="yad1" width="3" elements="a M qdyn"/>
    <outport name="yad2" width="3" elements="qc Ve Vc"/>
    <outport name="yad3" width="3" elements="Tt Re Rc"/>

    <block type="Atmosph" name="atmosph"/>
    <block type="Airdata1" name="airdata1"/>
    <block type="Airdata2" name="airdata2"/>
    <block type="Airdata3" name="airdata3"><param name="GM1" ref="GM1"/></block>

    <connect from="x" to="atmosph.x"/>
    <connect from="atmosph.yatm" to="airdata1.yatm"/>
    <connect from="x" to="airdata1.x"/>
    <connect from="atmosph.yatm" to="airdata2.yatm"/>
    <connect from="airdata1.yad1" to="airdata2.yad1"/>
    <connect from="x" to="airdata2.x"/>
    <connect from="atmosph.yatm" to="airdata3.yatm"/>
    <connect from="airdata1.yad1" to="airdata3.yad1"/>
    <connect from="x" to="airdata3.x"/>

    <connect from="atmosph.yatm" to="yatm"/>
    <connect from="airdata1.yad1" to="yad1"/>
    <connect from="airdata2.yad2" to="yad2"/>
    <connect from="airdata3.yad3" to="yad3"/>
  </subsystem>

  <subsystem type="AerodynamicsBeaver"
             doc="FDC's Aerodynamics Group (Beaver): dimensionless rates, Aeromod, FMdims">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m"/>
    <parameter name="AM" doc="6x19 aerodynamic model (rows CX CY CZ Cl Cm Cn)"/>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <inport name="yad1" width="3" elements="a M qdyn"/>
    <inport name="uaero" width="4" elements="de da dr df"/>
    <outport name="ydl" width="3" elements="pb2V qcV rb2V"/>
    <outport name="Caero" width="6" elements="CX CY CZ Cl Cm Cn"/>
    <outport name="FMaero" width="6" elements="X Y Z L M N"/>

    <block type="Dimless" name="dimless"><param name="GM1" ref="GM1"/></block>
    <block type="Aeromod" name="aeromod"><param name="AM" ref="AM"/></block>
    <block type="FMdims" name="fmdims"><param name="GM1" ref="GM1"/></block>

    <connect from="x" to="dimless.x"/>
    <connect from="x" to="aeromod.x"/>
    <connect from="dimless.ydl" to="aeromod.ydl"/>
    <connect from="uaero" to="aeromod.uaero"/>
    <connect from="yad1" to="fmdims.yad1"/>
    <connect from="aeromod.Caero" to="fmdims.C"/>

    <connect from="dimless.ydl" to="ydl"/>
    <connect from="aeromod.Caero" to="Caero"/>
    <connect from="fmdims.FM" to="FMaero"/>
  </subsystem>

  <subsystem type="EngineBeaver"
             doc="FDC's Engine Group (Beaver): engine power, Engmod, FMdims">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m"/>
    <parameter name="EM" doc="6x4 engine model over [dpt, dpt^3, a dpt^2, a^2 dpt]"/>
    <parameter name="Pcoef" doc="engine power fit c1 .. c7 (P in kW)"/>
    <parameter name="dptcoef" doc="C1 C2 of dpt = C1 + C2 P / (0.5 rho V^3)"/>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <inport name="yatm" width="5" elements="rho ps T mu g"/>
    <inport name="yad1" width="3" elements="a M qdyn"/>
    <inport name="uprop" width="2" elements="n pz"/>
    <outport name="ypow" width="2" elements="dpt P"/>
    <outport name="Cprop" width="6" elements="CXp CYp CZp Clp Cmp Cnp"/>
    <outport name="FMprop" width="6" elements="X Y Z L M N"/>

    <block type="Power" name="power">
      <param name="Pcoef" ref="Pcoef"/>
      <param name="dptcoef" ref="dptcoef"/>
    </block>
    <block type="Engmod" name="engmod"><param name="EM" ref="EM"/></block>
    <block type="FMdims" name="fmdims"><param name="GM1" ref="GM1"/></block>

    <connect from="yatm" to="power.yatm"/>
    <connect from="x" to="power.x"/>
    <connect from="uprop" to="power.uprop"/>
    <connect from="x" to="engmod.x"/>
    <connect from="power.ypow" to="engmod.ypow"/>
    <connect from="yad1" to="fmdims.yad1"/>
    <connect from="engmod.Cprop" to="fmdims.C"/>

    <connect from="power.ypow" to="ypow"/>
    <connect from="engmod.Cprop" to="Cprop"/>
    <connect from="fmdims.FM" to="FMprop"/>
  </subsystem>

  <subsystem type="TwelveODEs"
             doc="FDC's 12 ODEs: the aircraft-independent state equations of a rigid aircraft">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m (mass and inertias)"/>
    <parameter name="GM2"
               doc="pqrdot's inertia coefficients (3x9, rows P Q R) given directly, or 0 (the default) to work them out from GM1">0</parameter>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <inport name="yhlp" width="11"
            elements="cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi"
            doc="sines and cosines of the angles, from Hlpfcn"/>
    <inport name="Ftot" width="3" elements="Fx Fy Fz"/>
    <inport name="Mtot" width="3" elements="L M N"/>
    <inport name="ybvel" width="3" elements="ug vg wg"/>
    <outport name="xdot" width="12"
             elements="Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot xedot yedot Hdot"/>

    <block type="Vabdot" name="vabdot"><param name="GM1" ref="GM1"/></block>
    <block type="pqrdot" name="pqrdot">
      <param name="GM1" ref="GM1"/>
      <param name="GM2" ref="GM2"/>
    </block>
    <block type="Eulerdot" name="eulerdot"/>
    <block type="xyHdot" name="xyhdot"/>
    <block type="Mux" name="mux"><param name="widths">3 3 3 3</param></block>

    <connect from="x" to="vabdot.x"/>
    <connect from="yhlp" to="vabdot.yhlp"/>
    <connect from="Ftot" to="vabdot.Ftot"/>
    <connect from="x" to="pqrdot.x"/>
    <connect from="Mtot" to="pqrdot.Mtot"/>
    <connect from="x" to="eulerdot.x"/>
    <connect from="yhlp" to="eulerdot.yhlp"/>
    <connect from="x" to="xyhdot.x"/>
    <connect from="yhlp" to="xyhdot.yhlp"/>
    <connect from="ybvel" to="xyhdot.ybvel"/>
    <connect from="vabdot.Vabdot" to="mux.u1"/>
    <connect from="pqrdot.pqrdot" to="mux.u2"/>
    <connect from="eulerdot.Eulerdot" to="mux.u3"/>
    <connect from="xyhdot.xyHdot" to="mux.u4"/>

    <connect from="mux.y" to="xdot"/>
  </subsystem>

  <subsystem type="EquationsOfMotionBeaver"
             doc="FDC's Aircraft Equations of Motion (Beaver): uvw, 12 ODEs, xdotcorr, xfix and the integrator holding the state">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m"/>
    <parameter name="AM" doc="6x19 aerodynamic model; xdotcorr uses CYbdot = AM(2,19)"/>
    <parameter name="x0" doc="initial state V alpha beta p q r psi theta phi xe ye H"/>
    <parameter name="xfix" doc="1 = state free, 0 = state held at its initial value">1 1 1 1 1 1 1 1 1 1 1 1</parameter>
    <inport name="Ftot" width="3" elements="Fx Fy Fz"/>
    <inport name="Mtot" width="3" elements="L M N"/>
    <inport name="yatm" width="5" elements="rho ps T mu g"/>
    <inport name="uwind" width="6" elements="uw vw ww uwdot vwdot wwdot"/>
    <inport name="yhlp" width="11"
            elements="cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi"
            doc="sines and cosines of the angles, from Hlpfcn"/>
    <outport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <outport name="xdot" width="12"
             elements="Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot xedot yedot Hdot"/>
    <outport name="yuvw" width="3" elements="u v w"/>
    <outport name="ybvel" width="3" elements="ug vg wg"/>

    <!-- The integrator has no direct feedthrough: every block of the
         model reads x from it, so the model has no algebraic loop. -->
    <block type="Integrator" name="integrator"><param name="x0" ref="x0"/></block>
    <block type="uvw" name="uvw"/>
    <block type="TwelveODEs" name="odes"><param name="GM1" ref="GM1"/></block>
    <block type="xdotcorr" name="xdotcorr">
      <param name="GM1" ref="GM1"/>
      <param name="AM" ref="AM"/>
    </block>
    <block type="xfix" name="xfix"><param name="xfix" ref="xfix"/></block>

    <connect from="integrator.y" to="uvw.x"/>
    <connect from="yhlp" to="uvw.yhlp"/>
    <connect from="uwind" to="uvw.uwind"/>
    <connect from="integrator.y" to="odes.x"/>
    <connect from="yhlp" to="odes.yhlp"/>
    <connect from="Ftot" to="odes.Ftot"/>
    <connect from="Mtot" to="odes.Mtot"/>
    <connect from="uvw.ybvel" to="odes.ybvel"/>
    <connect from="odes.xdot" to="xdotcorr.xdot"/>
    <connect from="yatm" to="xdotcorr.yatm"/>
    <connect from="integrator.y" to="xdotcorr.x"/>
    <connect from="yhlp" to="xdotcorr.yhlp"/>
    <connect from="xdotcorr.xdot" to="xfix.xdot"/>
    <connect from="xfix.xdot" to="integrator.u"/>

    <connect from="integrator.y" to="x"/>
    <connect from="xfix.xdot" to="xdot"/>
    <connect from="uvw.yuvw" to="yuvw"/>
    <connect from="uvw.ybvel" to="ybvel"/>
  </subsystem>

  <subsystem type="AdditionalOutputs"
             doc="FDC's Additional Outputs: accelerations and flight-path variables">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m (Accel uses m)"/>
    <parameter name="alpha0" doc="initial angle of attack, for Flpath's bank angle approximation"
               unit="rad">0</parameter>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <inport name="xdot" width="12"
            elements="Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot xedot yedot Hdot"/>
    <inport name="Ftot" width="3" elements="Fx Fy Fz"/>
    <inport name="Fgr" width="3" elements="Xgr Ygr Zgr"/>
    <outport name="yacc" width="6" elements="Ax Ay Az axk ayk azk"/>
    <outport name="yfp" width="4" elements="gamma fpa chi Phi"/>
    <outport name="ygnd" width="3" elements="gammag chig Vg"/>

    <block type="Accel" name="accel"><param name="GM1" ref="GM1"/></block>
    <block type="Flpath" name="flpath"><param name="alpha0" ref="alpha0"/></block>

    <connect from="Ftot" to="accel.Ftot"/>
    <connect from="Fgr" to="accel.Fgr"/>
    <connect from="x" to="flpath.x"/>
    <connect from="xdot" to="flpath.xdot"/>

    <connect from="accel.yacc" to="yacc"/>
    <connect from="flpath.yfp" to="yfp"/>
    <connect from="flpath.ygnd" to="ygnd"/>
  </subsystem>

</library>
