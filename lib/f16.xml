<?xml version="1.0" encoding="UTF-8"?>
<!--
  f16.xml: the Stevens and Lewis F-16 (Aircraft Control and Simulation,
  Appendix A; data from NASA TP-1538) in FDC's structure, built only from
  aircraft-independent blocks: table look-ups (Lookup), expressions (Fcn), sums of products (Polynomial),
  and FDC's Hlpfcn, uvw, 12 ODEs, Gravity, FMsort, Dimless, FMdims, Accel
  and Flpath. No block knows it is an F-16: every number is a parameter
  from lib/aircraft/f16.xml or a formula of the book written below.

  Level 1, type F16: inputs u = thtl el ail rdr (throttle 0..1, elevator,
  aileron, rudder in degrees); outputs the state x (V alpha beta p q r psi
  theta phi xe ye H, English units, angles in rad), the engine power POW
  (the 13th state, percent), and FDC's output vectors.

  Level 2 (one subsystem type each, as FDC groups them):
    F16Airdata        the book's ADC: atmosphere (yatm), a, Mach, qbar (yad1)
    F16Aerodynamics   angles in degrees, ten table look-ups, damping, the
                      coefficient build-up with the c.g. transfer (xcg a
                      parameter), FMdims
    F16Engine         throttle gearing TGEAR, the power lag PDOT/RTAU with
                      its integrator (POW), the three thrust tables blended
                      by power, and the engine's gyroscopic moment
    F16EquationsOfMotion  the integrator of x, uvw, FDC's 12 ODEs (with the
                      inertia coefficients GM2 given or worked out from GM1)
  At Level 1 itself, as in FDC: Hlpfcn, Gravity, FMsort and the additional
  outputs (Accel, Flpath, load factors).

  Use:
    <include lib="f16.xml"/>
    <data lib="aircraft/f16.xml" as="f16data"/>
    <block type="F16" name="f16"> <param name="GM1" ref="f16data.GM1"/> ... </block>
  (diagrams/f16.xml passes every parameter.)

  In the expressions '<' is written '&lt;'.
-->
<library xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../docs/fdc.xsd" name="Stevens and Lewis F-16">
  <include href="beaver_level2.xml"/>

  <!-- ==================================================================== -->
  <subsystem type="F16Airdata"
             doc="the book's air data computer: atmosphere, speed of sound, Mach number, dynamic pressure">
    <parameter name="g0" doc="gravity" unit="ft/s^2"/>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <outport name="yatm" width="5" elements="rho ps T mu g"
             doc="[slug/ft^3, lbf/ft^2, deg R, slug/(ft s), ft/s^2]"/>
    <outport name="yad1" width="3" elements="a M qdyn" doc="[ft/s, -, lbf/ft^2]"/>
    <outport name="yMH" width="2" elements="M H" doc="Mach and altitude, the thrust tables' point"/>
    <!-- mu (Sutherland's law in English units) is not in the book: only
         for the log. -->
    <block type="Fcn" name="adc">
      <param name="inputs">V alpha beta p q r psi theta phi xe ye H</param>
      <param name="params">g0</param>
      <param name="p1" ref="g0"/>
      <param name="y">
        tfac = 1 - 0.703e-5*H;
        T = H >= 35000 ? 390 : 519*tfac;
        rho = 2.377e-3*tfac^4.14;
        ps = 1715*rho*T;
        mu = 2.270e-8*T*sqrt(T)/(T + 198.6);
        g = g0;
        a = sqrt(1.4*1716.3*T);
        M = V/a;
        qdyn = 0.5*rho*V^2
      </param>
      <param name="outputs">rho ps T mu g; a M qdyn; M H</param>
    </block>
    <connect from="x" to="adc.u1"/>
    <connect from="adc.y1" to="yatm"/>
    <connect from="adc.y2" to="yad1"/>
    <connect from="adc.y3" to="yMH"/>
  </subsystem>

  <!-- ==================================================================== -->
  <subsystem type="F16Aerodynamics"
             doc="FDC's Aerodynamics Group for a table model: look-ups, damping, build-up, c.g. transfer, FMdims">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m"/>
    <parameter name="xcg" doc="c.g. position, fraction of cbar" unit="-">0.35</parameter>
    <parameter name="xcgr" doc="reference c.g. position of the data" unit="-"/>
    <parameter name="alpha_bp" unit="deg"/>
    <parameter name="de_bp" unit="deg"/>
    <parameter name="absbeta_bp" unit="deg"/>
    <parameter name="beta_bp" unit="deg"/>
    <parameter name="DAMP"/> <parameter name="CX0"/> <parameter name="CZ0"/>
    <parameter name="Cm0"/> <parameter name="Cl0"/> <parameter name="Cn0"/>
    <parameter name="DLDA"/> <parameter name="DLDR"/> <parameter name="DNDA"/>
    <parameter name="DNDR"/>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <inport name="yad1" width="3" elements="a M qdyn"/>
    <inport name="u" width="4" elements="thtl el ail rdr"/>
    <outport name="ydl" width="3" elements="pb2V qcV rb2V"/>
    <outport name="yang" width="6" elements="alpha beta absbeta el ail rdr"
             doc="the tables' arguments [deg]"/>
    <outport name="C0" width="10" elements="CX CY CZ Cl Cm Cn DLDA DLDR DNDA DNDR"
             doc="the book's look-up functions before damping: CX0(alpha, el), the CY formula, CZ0 with its beta and el terms, Cl0 and Cn0 times sign(beta), Cm0(alpha, el) and the control derivatives"/>
    <outport name="DAMP" width="9" elements="CXq CYr CYp CZq Clr Clp Cmq Cnr Cnp"/>
    <outport name="Caero" width="6" elements="CX CY CZ Cl Cm Cn"/>
    <outport name="FMaero" width="6" elements="X Y Z L M N"/>

    <block type="Dimless" name="dimless"><param name="GM1" ref="GM1"/></block>
    <block type="Constant" name="gm1"><param name="value" ref="GM1"/></block>
    <block type="Fcn" name="angles" doc="the tables' arguments in degrees, and the sign of beta">
      <param name="inputs">V alpha beta p q r psi theta phi xe ye H; thtl el ail rdr</param>
      <param name="y">ad = alpha*(180/_pi); bd = beta*(180/_pi); abd = abs(bd); sb = bd >= 0 ? 1 : -1</param>
      <param name="outputs">ad bd abd el ail rdr; sb</param>
    </block>
    <connect from="x" to="angles.u1"/>
    <connect from="u" to="angles.u2"/>
    <!-- Element numbers of angles.y1 for the axes: 1 alpha, 2 beta,
         3 |beta|, 4 el. -->
    <block type="Lookup" name="damp">
      <param name="bp1" ref="alpha_bp"/><param name="table" ref="DAMP"/>
      <param name="outputs">9</param><param name="axes">1</param>
    </block>
    <block type="Lookup" name="cx">
      <param name="bp1" ref="de_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="CX0"/><param name="axes">4 1</param>
    </block>
    <block type="Lookup" name="cz">
      <param name="bp1" ref="alpha_bp"/><param name="table" ref="CZ0"/>
      <param name="axes">1</param>
    </block>
    <block type="Lookup" name="cm">
      <param name="bp1" ref="de_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="Cm0"/><param name="axes">4 1</param>
    </block>
    <block type="Lookup" name="cl">
      <param name="bp1" ref="absbeta_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="Cl0"/><param name="axes">3 1</param>
    </block>
    <block type="Lookup" name="cn">
      <param name="bp1" ref="absbeta_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="Cn0"/><param name="axes">3 1</param>
    </block>
    <block type="Lookup" name="dlda">
      <param name="bp1" ref="beta_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="DLDA"/><param name="axes">2 1</param>
    </block>
    <block type="Lookup" name="dldr">
      <param name="bp1" ref="beta_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="DLDR"/><param name="axes">2 1</param>
    </block>
    <block type="Lookup" name="dnda">
      <param name="bp1" ref="beta_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="DNDA"/><param name="axes">2 1</param>
    </block>
    <block type="Lookup" name="dndr">
      <param name="bp1" ref="beta_bp"/><param name="bp2" ref="alpha_bp"/>
      <param name="table" ref="DNDR"/><param name="axes">2 1</param>
    </block>
    <!-- The build-up (book section 2.8 of the model; damping first, then the
         c.g. transfer with the totals CZ and CY), a sum of products of the
         look-ups, the angles and the rates: the book's da = ail/20,
         dr = rdr/30, c Q/2V = qcV/2, (beta/57.3)^2 = bd^2/3283.29 and
         xcgr - xcg written out term by term. -->
    <block type="Polynomial" name="buildup">
      <param name="inputs">
        ad bd abd el ail rdr; pb2V qcV rb2V; CX0; CZ0; Cm0; Cl0; Cn0; DLDA; DLDR; DNDA; DNDR;
        CXq CYr CYp CZq Clr Clp Cmq Cnr Cnp; cbar b S Ix Iy Iz Jxy Jxz Jyz m; sb
      </param>
      <param name="params">xcg xcgr</param>
      <param name="p1" ref="xcg"/>
      <param name="p2" ref="xcgr"/>
      <param name="terms">
        CYs: -0.02 bd, 0.021/20 ail, 0.086/30 rdr;
        CZs: CZ0, -1/3283.29 CZ0 bd^2, -0.19/25 el;
        Cls: sb Cl0;
        Cns: sb Cn0;
        CX: CX0, 0.5 qcV CXq;
        CY: CYs, CYr rb2V, CYp pb2V;
        CZ: CZs, 0.5 qcV CZq;
        Cl: Cls, 1/20 DLDA ail, 1/30 DLDR rdr, Clr rb2V, Clp pb2V;
        Cm: Cm0, 0.5 qcV Cmq, xcgr CZ, -xcg CZ;
        Cn: Cns, 1/20 DNDA ail, 1/30 DNDR rdr, Cnr rb2V, Cnp pb2V, -xcgr CY cbar b^-1, xcg CY cbar b^-1
      </param>
      <param name="outputs">CX CY CZ Cl Cm Cn; CX0 CYs CZs Cls Cm0 Cns DLDA DLDR DNDA DNDR</param>
    </block>
    <block type="FMdims" name="fmdims"><param name="GM1" ref="GM1"/></block>

    <connect from="x" to="dimless.x"/>
    <connect from="angles.y1" to="damp.u"/>
    <connect from="angles.y1" to="cx.u"/>
    <connect from="angles.y1" to="cz.u"/>
    <connect from="angles.y1" to="cm.u"/>
    <connect from="angles.y1" to="cl.u"/>
    <connect from="angles.y1" to="cn.u"/>
    <connect from="angles.y1" to="dlda.u"/>
    <connect from="angles.y1" to="dldr.u"/>
    <connect from="angles.y1" to="dnda.u"/>
    <connect from="angles.y1" to="dndr.u"/>
    <connect from="angles.y1" to="buildup.u1"/>
    <connect from="dimless.ydl" to="buildup.u2"/>
    <connect from="cx.y" to="buildup.u3"/>
    <connect from="cz.y" to="buildup.u4"/>
    <connect from="cm.y" to="buildup.u5"/>
    <connect from="cl.y" to="buildup.u6"/>
    <connect from="cn.y" to="buildup.u7"/>
    <connect from="dlda.y" to="buildup.u8"/>
    <connect from="dldr.y" to="buildup.u9"/>
    <connect from="dnda.y" to="buildup.u10"/>
    <connect from="dndr.y" to="buildup.u11"/>
    <connect from="damp.y" to="buildup.u12"/>
    <connect from="gm1.y" to="buildup.u13"/>
    <connect from="angles.y2" to="buildup.u14"/>
    <connect from="yad1" to="fmdims.yad1"/>
    <connect from="buildup.y1" to="fmdims.C"/>

    <connect from="dimless.ydl" to="ydl"/>
    <connect from="angles.y1" to="yang"/>
    <connect from="buildup.y2" to="C0"/>
    <connect from="damp.y" to="DAMP"/>
    <connect from="buildup.y1" to="Caero"/>
    <connect from="fmdims.FM" to="FMaero"/>
  </subsystem>

  <!-- ==================================================================== -->
  <subsystem type="F16Engine"
             doc="FDC's Engine Group for a jet: throttle gearing, power lag (a state), thrust tables blended by power, gyroscopic moment">
    <parameter name="he" doc="engine angular momentum along +x body" unit="slug ft^2/s"/>
    <parameter name="POW0" doc="initial engine power" unit="percent"/>
    <parameter name="mach_bp" unit="-"/>
    <parameter name="h_bp" unit="ft"/>
    <parameter name="Tidle" unit="lbf"/> <parameter name="Tmil" unit="lbf"/>
    <parameter name="Tmax" unit="lbf"/>
    <inport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <inport name="u" width="4" elements="thtl el ail rdr"/>
    <inport name="yMH" width="2" elements="M H"/>
    <outport name="POW" width="1" doc="engine power [percent]: the 13th state"/>
    <outport name="ypow" width="3" elements="cpow powdot T"
             doc="commanded power [percent], its rate [percent/s], thrust [lbf]"/>
    <outport name="FMprop" width="6" elements="X Y Z L M N" doc="[lbf, lbf ft]"/>

    <!-- TGEAR, then PDOT with RTAU (the book's A.7). -->
    <block type="Fcn" name="lag">
      <param name="inputs">thtl el ail rdr; POW</param>
      <param name="y">
        cpow = thtl &lt;= 0.77 ? 64.94*thtl : 217.38*thtl - 117.38;
        p2 = cpow >= 50 ? (POW >= 50 ? cpow : 60) : (POW >= 50 ? 40 : cpow);
        dp = p2 - POW;
        rtau = dp &lt;= 25 ? 1 : (dp >= 50 ? 0.1 : 1.9 - 0.036*dp);
        powdot = (POW >= 50 ? 5 : rtau)*(p2 - POW)
      </param>
      <param name="outputs">powdot; cpow</param>
    </block>
    <block type="Integrator" name="power"><param name="x0" ref="POW0"/></block>
    <block type="Lookup" name="tidle">
      <param name="bp1" ref="mach_bp"/><param name="bp2" ref="h_bp"/>
      <param name="table" ref="Tidle"/>
    </block>
    <block type="Lookup" name="tmil">
      <param name="bp1" ref="mach_bp"/><param name="bp2" ref="h_bp"/>
      <param name="table" ref="Tmil"/>
    </block>
    <block type="Lookup" name="tmax">
      <param name="bp1" ref="mach_bp"/><param name="bp2" ref="h_bp"/>
      <param name="table" ref="Tmax"/>
    </block>
    <!-- Thrust along +x body through the c.g.; the rotor's angular momentum
         he along +x gives the moment -omega x h = (0, -r he, q he). -->
    <block type="Fcn" name="thrust">
      <param name="inputs">V alpha beta p q r psi theta phi xe ye H; POW; Tidle; Tmil; Tmax</param>
      <param name="params">he</param>
      <param name="p1" ref="he"/>
      <param name="y">
        T = POW &lt; 50 ? Tidle + (Tmil - Tidle)*POW*0.02 : Tmil + (Tmax - Tmil)*(POW - 50)*0.02;
        zero = 0;
        Mg = -r*he;
        Ng = q*he
      </param>
      <param name="outputs">T zero zero zero Mg Ng; T</param>
    </block>
    <block type="Mux" name="ypow"><param name="widths">1 1 1</param></block>

    <connect from="u" to="lag.u1"/>
    <connect from="power.y" to="lag.u2"/>
    <connect from="lag.y1" to="power.u"/>
    <connect from="yMH" to="tidle.u"/>
    <connect from="yMH" to="tmil.u"/>
    <connect from="yMH" to="tmax.u"/>
    <connect from="x" to="thrust.u1"/>
    <connect from="power.y" to="thrust.u2"/>
    <connect from="tidle.y" to="thrust.u3"/>
    <connect from="tmil.y" to="thrust.u4"/>
    <connect from="tmax.y" to="thrust.u5"/>
    <connect from="lag.y2" to="ypow.u1"/>
    <connect from="lag.y1" to="ypow.u2"/>
    <connect from="thrust.y2" to="ypow.u3"/>

    <connect from="power.y" to="POW"/>
    <connect from="ypow.y" to="ypow"/>
    <connect from="thrust.y1" to="FMprop"/>
  </subsystem>

  <!-- ==================================================================== -->
  <subsystem type="F16EquationsOfMotion"
             doc="the integrator of the state, uvw and FDC's 12 ODEs (still air: no wind, no xdotcorr term)">
    <parameter name="GM1" doc="cbar b S Ix Iy Iz Jxy Jxz Jyz m"/>
    <parameter name="GM2" doc="inertia coefficients, or 0 to work them out from GM1">0</parameter>
    <parameter name="x0" doc="initial state V alpha beta p q r psi theta phi xe ye H"/>
    <inport name="Ftot" width="3" elements="Fx Fy Fz"/>
    <inport name="Mtot" width="3" elements="L M N"/>
    <inport name="yhlp" width="11"
            elements="cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi"/>
    <outport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"/>
    <outport name="xdot" width="12"
             elements="Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot xedot yedot Hdot"/>
    <outport name="yuvw" width="3" elements="u v w"/>
    <block type="Integrator" name="integrator"><param name="x0" ref="x0"/></block>
    <block type="Constant" name="still" doc="no wind"><param name="value">0 0 0 0 0 0</param></block>
    <block type="uvw" name="uvw"/>
    <block type="TwelveODEs" name="odes">
      <param name="GM1" ref="GM1"/>
      <param name="GM2" ref="GM2"/>
    </block>
    <connect from="integrator.y" to="uvw.x"/>
    <connect from="yhlp" to="uvw.yhlp"/>
    <connect from="still.y" to="uvw.uwind"/>
    <connect from="integrator.y" to="odes.x"/>
    <connect from="yhlp" to="odes.yhlp"/>
    <connect from="Ftot" to="odes.Ftot"/>
    <connect from="Mtot" to="odes.Mtot"/>
    <connect from="uvw.ybvel" to="odes.ybvel"/>
    <connect from="odes.xdot" to="integrator.u"/>
    <connect from="integrator.y" to="x"/>
    <connect from="odes.xdot" to="xdot"/>
    <connect from="uvw.yuvw" to="yuvw"/>
  </subsystem>

  <!-- ==================================================================== -->
  <subsystem type="F16" doc="Stevens and Lewis F-16, nonlinear model (Level 1)">
    <parameter name="GM1" doc="geometry and mass: cbar b S Ix Iy Iz Jxy Jxz Jyz m"
               unit="ft, ft, ft^2, slug ft^2 (x6), slug"/>
    <parameter name="GM2" doc="inertia coefficients (3x9, pqrdot), or 0 to work them out from GM1">0</parameter>
    <parameter name="g0" doc="gravity" unit="ft/s^2"/>
    <parameter name="xcg" doc="c.g. position, fraction of cbar" unit="-">0.35</parameter>
    <parameter name="xcgr" doc="reference c.g. of the data" unit="-"/>
    <parameter name="he" doc="engine angular momentum" unit="slug ft^2/s"/>
    <parameter name="alpha_bp"/> <parameter name="de_bp"/> <parameter name="absbeta_bp"/>
    <parameter name="beta_bp"/> <parameter name="mach_bp"/> <parameter name="h_bp"/>
    <parameter name="DAMP"/> <parameter name="CX0"/> <parameter name="CZ0"/>
    <parameter name="Cm0"/> <parameter name="Cl0"/> <parameter name="Cn0"/>
    <parameter name="DLDA"/> <parameter name="DLDR"/> <parameter name="DNDA"/>
    <parameter name="DNDR"/> <parameter name="Tidle"/> <parameter name="Tmil"/>
    <parameter name="Tmax"/>
    <parameter name="x0" doc="initial state V alpha beta p q r psi theta phi xe ye H"
               unit="ft/s, rad (x2), rad/s (x3), rad (x3), ft (x3)"/>
    <parameter name="POW0" doc="initial engine power" unit="percent"/>
    <parameter name="alpha0" doc="initial angle of attack, for Flpath's bank angle" unit="rad">0</parameter>

    <inport name="u" width="4" elements="thtl el ail rdr" units="-, deg (x3)"
            doc="throttle [0..1], elevator, aileron, rudder [deg]"/>

    <outport name="x" width="12" elements="V alpha beta p q r psi theta phi xe ye H"
             units="ft/s, rad (x2), rad/s (x3), rad (x3), ft (x3)" doc="state"/>
    <!-- units= gives the unit of each element (the model's English units):
         plots, MAT files and fdcrun signals label the values with them. -->
    <outport name="POW" width="1" units="percent" doc="engine power, the 13th state"/>
    <outport name="xdot" width="12"
             elements="Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot xedot yedot Hdot"
             units="ft/s^2, rad/s (x2), rad/s^2 (x3), rad/s (x3), ft/s (x3)"/>
    <outport name="yatm" width="5" elements="rho ps T mu g"
             units="slug/ft^3, lbf/ft^2, deg R, slug/(ft s), ft/s^2"/>
    <outport name="yad1" width="3" elements="a M qdyn" units="ft/s, -, lbf/ft^2"
             doc="speed of sound, Mach, qbar"/>
    <outport name="ydl" width="3" elements="pb2V qcV rb2V" units="-"/>
    <outport name="yang" width="6" elements="alpha beta absbeta el ail rdr" units="deg"/>
    <outport name="yhlp" width="11"
             elements="cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi"
             units="-"/>
    <outport name="yuvw" width="3" elements="u v w" units="ft/s"/>
    <outport name="C0" width="10" elements="CX CY CZ Cl Cm Cn DLDA DLDR DNDA DNDR" units="-"
             doc="the look-up functions before damping (see F16Aerodynamics)"/>
    <outport name="DAMP" width="9" elements="CXq CYr CYp CZq Clr Clp Cmq Cnr Cnp" units="-"/>
    <outport name="Caero" width="6" elements="CX CY CZ Cl Cm Cn" units="-"/>
    <outport name="ypow" width="3" elements="cpow powdot T" units="percent, percent/s, lbf"/>
    <outport name="FMaero" width="6" elements="X Y Z L M N" units="lbf (x3), lbf ft (x3)"/>
    <outport name="FMprop" width="6" elements="X Y Z L M N" units="lbf (x3), lbf ft (x3)"/>
    <outport name="Fgr" width="3" elements="Xgr Ygr Zgr" units="lbf"/>
    <outport name="Ftot" width="3" elements="Fx Fy Fz" units="lbf"/>
    <outport name="Mtot" width="3" elements="L M N" units="lbf ft"/>
    <outport name="yacc" width="6" elements="Ax Ay Az axk ayk azk" units="g"/>
    <outport name="yload" width="2" elements="an alat" units="g"
             doc="normal and lateral load factor of the aerodynamic force, an = -Az, alat = Ay"/>
    <outport name="yfp" width="4" elements="gamma fpa chi Phi" units="rad, g, rad, rad"/>
    <outport name="g0" width="1"
             doc="the gravity of the model's units [ft/s^2]: fdcrun trim's turn coordination takes it from here"/>

    <block type="Hlpfcn" name="hlpfcn"/>
    <block type="Constant" name="gravity0"><param name="value" ref="g0"/></block>
    <block type="F16Airdata" name="airdata"><param name="g0" ref="g0"/></block>
    <block type="F16Aerodynamics" name="aero">
      <param name="GM1" ref="GM1"/> <param name="xcg" ref="xcg"/> <param name="xcgr" ref="xcgr"/>
      <param name="alpha_bp" ref="alpha_bp"/> <param name="de_bp" ref="de_bp"/>
      <param name="absbeta_bp" ref="absbeta_bp"/> <param name="beta_bp" ref="beta_bp"/>
      <param name="DAMP" ref="DAMP"/> <param name="CX0" ref="CX0"/> <param name="CZ0" ref="CZ0"/>
      <param name="Cm0" ref="Cm0"/> <param name="Cl0" ref="Cl0"/> <param name="Cn0" ref="Cn0"/>
      <param name="DLDA" ref="DLDA"/> <param name="DLDR" ref="DLDR"/>
      <param name="DNDA" ref="DNDA"/> <param name="DNDR" ref="DNDR"/>
    </block>
    <block type="F16Engine" name="engine">
      <param name="he" ref="he"/> <param name="POW0" ref="POW0"/>
      <param name="mach_bp" ref="mach_bp"/> <param name="h_bp" ref="h_bp"/>
      <param name="Tidle" ref="Tidle"/> <param name="Tmil" ref="Tmil"/> <param name="Tmax" ref="Tmax"/>
    </block>
    <block type="Gravity" name="gravity"><param name="GM1" ref="GM1"/></block>
    <block type="Constant" name="nowind" doc="no wind force"><param name="value">0 0 0</param></block>
    <block type="FMsort" name="fmsort"/>
    <block type="F16EquationsOfMotion" name="eom">
      <param name="GM1" ref="GM1"/> <param name="GM2" ref="GM2"/> <param name="x0" ref="x0"/>
    </block>
    <block type="Accel" name="accel">
      <param name="GM1" ref="GM1"/> <param name="g0" ref="g0"/>
    </block>
    <block type="Fcn" name="load">
      <param name="inputs">Ax Ay Az axk ayk azk</param>
      <param name="y">an = -Az; alat = Ay</param>
    </block>
    <block type="Flpath" name="flpath">
      <param name="alpha0" ref="alpha0"/> <param name="g0" ref="g0"/>
    </block>

    <connect from="eom.x" to="hlpfcn.x"/>
    <connect from="eom.x" to="airdata.x"/>
    <connect from="eom.x" to="aero.x"/>
    <connect from="airdata.yad1" to="aero.yad1"/>
    <connect from="u" to="aero.u"/>
    <connect from="eom.x" to="engine.x"/>
    <connect from="u" to="engine.u"/>
    <connect from="airdata.yMH" to="engine.yMH"/>
    <connect from="airdata.yatm" to="gravity.yatm"/>
    <connect from="eom.x" to="gravity.x"/>
    <connect from="hlpfcn.yhlp" to="gravity.yhlp"/>
    <connect from="aero.FMaero" to="fmsort.FMaero"/>
    <connect from="engine.FMprop" to="fmsort.FMprop"/>
    <connect from="gravity.Fgr" to="fmsort.Fgr"/>
    <connect from="nowind.y" to="fmsort.Fw"/>
    <connect from="fmsort.Ftot" to="eom.Ftot"/>
    <connect from="fmsort.Mtot" to="eom.Mtot"/>
    <connect from="hlpfcn.yhlp" to="eom.yhlp"/>
    <connect from="fmsort.Ftot" to="accel.Ftot"/>
    <connect from="gravity.Fgr" to="accel.Fgr"/>
    <connect from="accel.yacc" to="load.u1"/>
    <connect from="eom.x" to="flpath.x"/>
    <connect from="eom.xdot" to="flpath.xdot"/>

    <connect from="eom.x" to="x"/>
    <connect from="engine.POW" to="POW"/>
    <connect from="eom.xdot" to="xdot"/>
    <connect from="airdata.yatm" to="yatm"/>
    <connect from="airdata.yad1" to="yad1"/>
    <connect from="aero.ydl" to="ydl"/>
    <connect from="aero.yang" to="yang"/>
    <connect from="hlpfcn.yhlp" to="yhlp"/>
    <connect from="eom.yuvw" to="yuvw"/>
    <connect from="aero.C0" to="C0"/>
    <connect from="aero.DAMP" to="DAMP"/>
    <connect from="aero.Caero" to="Caero"/>
    <connect from="engine.ypow" to="ypow"/>
    <connect from="aero.FMaero" to="FMaero"/>
    <connect from="engine.FMprop" to="FMprop"/>
    <connect from="gravity.Fgr" to="Fgr"/>
    <connect from="fmsort.Ftot" to="Ftot"/>
    <connect from="fmsort.Mtot" to="Mtot"/>
    <connect from="accel.yacc" to="yacc"/>
    <connect from="load.y1" to="yload"/>
    <connect from="flpath.yfp" to="yfp"/>
    <connect from="gravity0.y" to="g0"/>
  </subsystem>
</library>
