<?xml version="1.0" encoding="UTF-8"?>
<!--
  f16.xml: the Stevens and Lewis F-16 (Aircraft Control and Simulation, 3rd ed.,
  Appendix A, after NASA TP-1538): geometry, mass, inertia, the aerodynamic
  and thrust tables with their breakpoints, and the constants of the engine
  and the atmosphere model. English units: ft, s, slug, lbf, deg R; the
  tables take their angles and surface deflections in degrees.

  Two mass and inertia sets:
    GM1, GM2                  the book's 2nd-edition rounded constants: 1/m =
                              RM = 1.57e-3 1/slug, and c1 .. c9 placed in FDC's
                              GM2 (pqrdot): the set the book's published check
                              case (Table 3.5-2) comes from.
    GM1_physical,             W = 20500 lbf with g = 32.17 ft/s^2 and the
    GM2_physical              inertias Jx Jy Jz Jxz, from which pqrdot works
                              out GM2 (GM2_physical is 0: "from GM1").
  The c's in GM2 (Gamma = Jx Jz - Jxz^2):
    c1 = ((Jy - Jz) Jz - Jxz^2)/Gamma = -0.770    c2 = (Jx - Jy + Jz) Jxz/Gamma = 0.02755
    c3 = Jz/Gamma = 1.055e-4   c4 = Jxz/Gamma = 1.642e-6   c5 = (Jz - Jx)/Jy = 0.9604
    c6 = Jxz/Jy = 1.759e-2     c7 = 1/Jy = 1.792e-5
    c8 = (Jx (Jx - Jy) + Jxz^2)/Gamma = -0.7336    c9 = Jx/Gamma = 1.587e-5
  placed as  pdot: Ppq = c2, Pqr = c1, Pl = c3, Pn = c4;
             qdot: Qpr = c5, Qpp = -c6, Qrr = c6, Qm = c7;
             rdot: Rpq = c8, Rqr = -c2, Rl = c4, Rn = c9.
  GM2's columns: l m n pp pq pr qq qr rr.

  Tables (read by Lookup, linearly interpolated and extrapolated as the
  book's code does): rows along the first breakpoint vector named, columns
  along alpha (or, for thrust, along the altitude).

  Use: <data lib="aircraft/f16.xml" as="f16data"/>, then ref="f16data.CX0" ...
  (lib/f16.xml's F16 block takes them all; diagrams/f16.xml shows how).
-->
<parameters xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="F-16, Stevens and Lewis (NASA TP-1538 data)">

  <param name="GM1" unit="ft, ft, ft^2, slug ft^2 (x6), slug"
         doc="geometry and mass, rounded set: cbar b S Ix Iy Iz Jxy Jxz Jyz m, m = 1/1.57e-3">
    11.32  30  300  9496  55814  63100  0  982  0  636.94267515923565
  </param>
  <param name="GM2" unit="1/(slug ft^2), -"
         doc="the book's rounded c1 .. c9 as pqrdot's coefficients, rows P Q R, columns l m n pp pq pr qq qr rr">
    1.055e-4  0         1.642e-6   0         0.02755  0       0  -0.770    0;
    0         1.792e-5  0         -1.759e-2  0        0.9604  0   0        1.759e-2;
    1.642e-6  0         1.587e-5   0        -0.7336   0       0  -0.02755  0
  </param>
  <param name="GM1_physical" unit="ft, ft, ft^2, slug ft^2 (x6), slug"
         doc="geometry and mass, physical set: m = 20500 lbf / 32.17 ft/s^2">
    11.32  30  300  9496  55814  63100  0  982  0  637.23966428349394
  </param>
  <param name="GM2_physical" unit="-" doc="0: pqrdot works GM2 out from GM1_physical's inertias">0</param>

  <param name="g0" unit="ft/s^2" doc="gravity (the book's GD = 32.17)">32.17</param>
  <param name="xcgr" unit="-" doc="reference c.g. position, fraction of cbar">0.35</param>
  <param name="he" unit="slug ft^2/s" doc="engine angular momentum, along +x body">160</param>

  <param name="alpha_bp" unit="deg" doc="angle of attack breakpoints">-10 -5 0 5 10 15 20 25 30 35 40 45</param>
  <param name="de_bp" unit="deg" doc="elevator breakpoints">-24 -12 0 12 24</param>
  <param name="absbeta_bp" unit="deg" doc="|sideslip| breakpoints (Cl0, Cn0)">0 5 10 15 20 25 30</param>
  <param name="beta_bp" unit="deg" doc="sideslip breakpoints (control derivatives)">-30 -20 -10 0 10 20 30</param>
  <param name="mach_bp" unit="-" doc="Mach number breakpoints (thrust)">0 0.2 0.4 0.6 0.8 1</param>
  <param name="h_bp" unit="ft" doc="altitude breakpoints (thrust)">0 10000 20000 30000 40000 50000</param>

  <param name="DAMP" unit="-" doc="damping derivatives over alpha, rows CXq CYr CYp CZq Clr Clp Cmq Cnr Cnp (book values, including CYp(45) = -2.27 and Cmq(-5) = -0.540)">
    -0.267  -0.11  0.308   1.34   2.08   2.91   2.76   2.05    1.5   1.49   1.83   1.21;
     0.882  0.852  0.876  0.958  0.962  0.974  0.819  0.483   0.59   1.21 -0.493  -1.04;
    -0.108 -0.108 -0.188   0.11  0.258  0.226  0.344  0.362  0.611  0.529  0.298  -2.27;
      -8.8  -25.8  -28.9  -31.4  -31.2  -30.7  -27.7  -28.2    -29  -29.8  -38.3  -35.3;
    -0.126 -0.026  0.063  0.113  0.208   0.23  0.319  0.437   0.68    0.1  0.447  -0.33;
     -0.36 -0.359 -0.443  -0.42 -0.383 -0.375 -0.329 -0.294  -0.23  -0.21  -0.12   -0.1;
     -7.21  -0.54  -5.23  -5.26  -6.11  -6.64  -5.69     -6   -6.2   -6.4   -6.6     -6;
     -0.38 -0.363 -0.378 -0.386  -0.37 -0.453  -0.55 -0.582 -0.595 -0.637  -1.02  -0.84;
     0.061  0.052  0.052 -0.012 -0.013 -0.024   0.05   0.15   0.13  0.158   0.24   0.15
  </param>

  <param name="CX0" unit="-" doc="CX(alpha, de), rows de = -24 -12 0 12 24">
    -0.099 -0.081 -0.081 -0.063 -0.025  0.044  0.097  0.113  0.145  0.167  0.174  0.166;
    -0.048 -0.038  -0.04 -0.021  0.016  0.083  0.127  0.137  0.162  0.177  0.179  0.167;
    -0.022  -0.02 -0.021 -0.004  0.032  0.094  0.128   0.13  0.154  0.161  0.155  0.138;
     -0.04 -0.038 -0.039 -0.025  0.006  0.062  0.087  0.085    0.1   0.11  0.104  0.091;
    -0.083 -0.073 -0.076 -0.072 -0.046  0.012  0.024  0.025  0.043  0.053  0.047   0.04
  </param>

  <param name="CZ0" unit="-" doc="CZ(alpha) at zero sideslip and elevator">
      0.77  0.241   -0.1 -0.416 -0.731 -1.053 -1.366 -1.646 -1.917  -2.12 -2.248 -2.229
  </param>

  <param name="Cm0" unit="-" doc="Cm(alpha, de), rows de = -24 -12 0 12 24">
     0.205  0.168  0.186  0.196  0.213  0.251  0.245  0.238  0.252  0.231  0.198  0.192;
     0.081  0.077  0.107   0.11   0.11  0.141  0.127  0.119  0.133  0.108  0.081  0.093;
    -0.046  -0.02 -0.009 -0.005 -0.006   0.01  0.006 -0.001  0.014      0 -0.013  0.032;
    -0.174 -0.145 -0.121 -0.127 -0.129 -0.102 -0.097 -0.113 -0.087 -0.084 -0.069 -0.006;
    -0.259 -0.202 -0.184 -0.193 -0.199  -0.15  -0.16 -0.167 -0.104 -0.076 -0.041 -0.005
  </param>

  <param name="Cl0" unit="-" doc="Cl(alpha, |beta|), rows |beta| = 0 .. 30 (odd in beta: times sign(beta))">
         0      0      0      0      0      0      0      0      0      0      0      0;
    -0.001 -0.004 -0.008 -0.012 -0.016 -0.019  -0.02  -0.02 -0.015 -0.008 -0.013 -0.015;
    -0.003 -0.009 -0.017 -0.024  -0.03 -0.034  -0.04 -0.037 -0.016 -0.002  -0.01 -0.019;
    -0.001  -0.01  -0.02  -0.03 -0.039 -0.044  -0.05 -0.049 -0.023 -0.006 -0.014 -0.027;
         0  -0.01 -0.022 -0.034 -0.047 -0.046 -0.059 -0.061 -0.033 -0.036 -0.035 -0.035;
     0.007  -0.01 -0.023 -0.034 -0.049 -0.046 -0.068 -0.071  -0.06 -0.058 -0.062 -0.059;
     0.009 -0.011 -0.023 -0.037  -0.05 -0.047 -0.074 -0.079 -0.091 -0.076 -0.077 -0.076
  </param>

  <param name="Cn0" unit="-" doc="Cn(alpha, |beta|), rows |beta| = 0 .. 30 (odd in beta: times sign(beta))">
         0      0      0      0      0      0      0      0      0      0      0      0;
     0.018  0.019  0.018  0.019  0.019  0.018  0.013  0.007  0.004 -0.014 -0.017 -0.033;
     0.038  0.042  0.042  0.042  0.043  0.039   0.03  0.017  0.004 -0.035 -0.047 -0.057;
     0.056  0.057  0.059  0.058  0.058  0.053  0.032  0.012  0.002 -0.046 -0.071 -0.073;
     0.064  0.077  0.076  0.074  0.073  0.057  0.029  0.007  0.012 -0.034 -0.065 -0.041;
     0.074  0.086  0.093  0.089   0.08  0.062  0.049  0.022  0.028 -0.012 -0.002 -0.013;
     0.079   0.09  0.106  0.106  0.096   0.08  0.068   0.03  0.064  0.015  0.011 -0.001
  </param>

  <param name="DLDA" unit="-" doc="dCl/d(da/20 deg)(alpha, beta), rows beta = -30 .. 30">
    -0.041 -0.052 -0.053 -0.056  -0.05 -0.056 -0.082 -0.059 -0.042 -0.038 -0.027 -0.017;
    -0.041 -0.053 -0.053 -0.053  -0.05 -0.051 -0.066 -0.043 -0.038 -0.027 -0.023 -0.016;
    -0.042 -0.053 -0.052 -0.051 -0.049 -0.049 -0.043 -0.035 -0.026 -0.016 -0.018 -0.014;
     -0.04 -0.052 -0.051 -0.052 -0.048 -0.048 -0.042 -0.037 -0.031 -0.026 -0.017 -0.012;
    -0.043 -0.049 -0.048 -0.049 -0.043 -0.042 -0.042 -0.036 -0.025 -0.021 -0.016 -0.011;
    -0.044 -0.048 -0.048 -0.047 -0.042 -0.041  -0.02 -0.028 -0.013 -0.014 -0.011  -0.01;
    -0.043 -0.049 -0.047 -0.045 -0.042 -0.037 -0.003 -0.013  -0.01 -0.003 -0.007 -0.008
  </param>

  <param name="DLDR" unit="-" doc="dCl/d(dr/30 deg)(alpha, beta), rows beta = -30 .. 30">
     0.005  0.017  0.014   0.01 -0.005  0.009  0.019  0.005      0 -0.005 -0.011  0.008;
     0.007  0.016  0.014  0.014  0.013  0.009  0.012  0.005      0  0.004  0.009  0.007;
     0.013  0.013  0.011  0.012  0.011  0.009  0.008  0.005 -0.002  0.005  0.003  0.005;
     0.018  0.015  0.015  0.014  0.014  0.014  0.014  0.015  0.013  0.011  0.006  0.001;
     0.015  0.014  0.013  0.013  0.012  0.011  0.011   0.01  0.008  0.008  0.007  0.003;
     0.021  0.011   0.01  0.011   0.01  0.009  0.008   0.01  0.006  0.005      0  0.001;
     0.023   0.01  0.011  0.011  0.011   0.01  0.008   0.01  0.006  0.014   0.02      0
  </param>

  <param name="DNDA" unit="-" doc="dCn/d(da/20 deg)(alpha, beta), rows beta = -30 .. 30">
     0.001 -0.027 -0.017 -0.013 -0.012 -0.016  0.001  0.017  0.011  0.017  0.008  0.016;
     0.002 -0.014 -0.016 -0.016 -0.014 -0.019 -0.021  0.002  0.012  0.015  0.015  0.011;
    -0.006 -0.008 -0.006 -0.006 -0.005 -0.008 -0.005  0.007  0.004  0.007  0.006  0.006;
    -0.011 -0.011  -0.01 -0.009 -0.008 -0.006      0  0.004  0.007   0.01  0.004   0.01;
    -0.015 -0.015 -0.014 -0.012 -0.011 -0.008 -0.002  0.002  0.006  0.012  0.011  0.011;
    -0.024  -0.01 -0.004 -0.002 -0.001  0.003  0.014  0.006 -0.001  0.004  0.004  0.006;
    -0.022  0.002 -0.003 -0.005 -0.003 -0.001 -0.009 -0.009 -0.001  0.003 -0.002  0.001
  </param>

  <param name="DNDR" unit="-" doc="dCn/d(dr/30 deg)(alpha, beta), rows beta = -30 .. 30">
    -0.018 -0.052 -0.052 -0.052 -0.054 -0.049 -0.059 -0.051  -0.03 -0.037 -0.026 -0.013;
    -0.028 -0.051 -0.043 -0.046 -0.045 -0.049 -0.057 -0.052  -0.03 -0.033  -0.03 -0.008;
    -0.037 -0.041 -0.038  -0.04  -0.04 -0.038 -0.037  -0.03 -0.027 -0.024 -0.019 -0.013;
    -0.048 -0.045 -0.045 -0.045 -0.044 -0.045 -0.047 -0.048 -0.049 -0.045 -0.033 -0.016;
    -0.043 -0.044 -0.041 -0.041  -0.04 -0.038 -0.034 -0.035 -0.035 -0.029 -0.022 -0.009;
    -0.052 -0.034 -0.036 -0.036 -0.035 -0.028 -0.024 -0.023  -0.02 -0.016  -0.01 -0.014;
    -0.062 -0.034 -0.027 -0.028 -0.027 -0.027 -0.023 -0.023 -0.019 -0.009 -0.025  -0.01
  </param>

  <param name="Tidle" unit="lbf" doc="idle thrust, rows Mach 0 .. 1, columns h = 0 .. 50000 ft">
     1060   670   880  1140  1500  1860;
      635   425   690  1010  1330  1700;
       60    25   345   755  1130  1525;
    -1020  -710  -300   350   910  1360;
    -2700 -1900 -1300  -247   600  1100;
    -3600 -1400  -595  -342  -200   700
  </param>

  <param name="Tmil" unit="lbf" doc="military thrust (POW = 50), rows Mach, columns h">
    12680  9150  6200  3950  2450  1400;
    12680  9150  6313  4040  2470  1400;
    12610  9312  6610  4290  2600  1560;
    12640  9839  7090  4660  2840  1660;
    12390 10176  7750  5320  3250  1930;
    11680  9848  8050  6100  3800  2310
  </param>

  <param name="Tmax" unit="lbf" doc="maximum afterburner thrust (POW = 100), rows Mach, columns h">
    20000 15000 10800  7000  4000  2500;
    21420 15700 11225  7323  4435  2600;
    22700 16860 12250  8154  5000  2835;
    24240 18910 13760  9285  5700  3215;
    26070 21075 15975 11115  6860  3950;
    28886 23319 18300 13484  8642  5057
  </param>
</parameters>
