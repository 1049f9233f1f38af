<?xml version="1.0" encoding="UTF-8"?>
<!--
  beaver_heavy.xml: a heavier Beaver, to show that a second aircraft is a
  data file: the same airframe, engine and aerodynamic model as
  beaver.xml, loaded to m = 2600 kg (instead of 2288.231 kg) with every
  moment and product of inertia scaled by the same mass ratio
  k = 2600 / 2288.231 = 1.136248919 (the extra load spread like the
  aircraft's own mass, so the radii of gyration stay the same):
    Ix = 5368.39 k, Iy = 6928.93 k, Iz = 11158.75 k, Jxz = 117.64 k.
  Only GM1 differs from beaver.xml; diagrams/beaver_heavy.xml flies it.
-->
<parameters xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" name="DHC-2 Beaver, heavy variant (m = 2600 kg)">

  <param name="GM1" unit="m, m, m^2, kg m^2, kg m^2, kg m^2, kg m^2, kg m^2, kg m^2, kg"
         doc="geometry and mass: cbar b S Ix Iy Iz Jxy Jxz Jyz m">
    1.5875  14.63  23.23  6099.827334  7872.989222  12679.11762  0  133.6683228  0  2600
  </param>

  <!-- Regressor (columns):
        1: 1      2: a      3: a^2    4: a^3    5: b      6: b^2    7: b^3
        8: p^     9: q^    10: r^    11: de    12: df    13: da    14: dr
       15: a df  16: a dr  17: a da  18: de b^2  19: bdot^
       with a = alpha, b = beta, p^ = pb/2V, q^ = q cbar/V, r^ = rb/2V,
       bdot^ = betadot b/2V. Aeromod multiplies column 19 by zero (it would
       close an algebraic loop); xdotcorr takes CYbdot from AM(2,19). -->
  <param name="AM" unit="-"
         doc="aerodynamic model, rows CX CY CZ Cl Cm Cn over the 19-element regressor">
    -0.03554   0.002920  5.459  -5.162  0         0       0       0        -0.6748  0        0       -0.09447  0          0.03412   1.106   0       0        0       0;
    -0.002226  0         0       0      -0.7678   0       0      -0.1240    0       0.3666   0        0       -0.02956    0.1158    0       0.5238  0        0      -0.1600;
    -0.05504  -5.578     0       3.442   0        0       0       0        -2.988   0       -0.3980  -1.377    0          0        -1.261   0       0      -15.93    0;
     0.0005910 0         0       0      -0.06180  0       0      -0.5045    0       0.1695   0        0       -0.09917    0.006934  0       0      -0.08269  0       0;
     0.09448  -0.6028   -2.140   0       0        0.6921  0       0       -15.56   -0.3118  -1.921    0.4072   0          0         0       0       0        0       0;
    -0.003117  0         0       0       0.006719 0       0.1373 -0.1585    0.1595 -0.1112   0        0       -0.003872  -0.08265   0       0       0        0       0
  </param>

  <!-- Columns: dpt, dpt^3, a dpt^2, a^2 dpt.
       CXdpt 0.1161, CXadpt2 0.1453, CZdpt -0.1563, Cla2dpt -0.01406,
       Cmdpt -0.07895, Cndpt3 -0.003026. -->
  <param name="EM" unit="-"
         doc="engine model, rows CXp CYp CZp Clp Cmp Cnp over [dpt, dpt^3, a dpt^2, a^2 dpt]">
     0.1161    0         0.1453  0;
     0         0         0       0;
    -0.1563    0         0       0;
     0         0         0      -0.01406;
    -0.07895   0         0       0;
     0        -0.003026  0       0
  </param>

  <!-- P = c1 (c2 + (c3 (pz + c4)(n + c5) + (c6 + c7 n)(1 - rho/rho0)))  [kW]
       n in RPM, pz in inches Hg; c1 = 0.7355 turns metric horsepower into kW. -->
  <param name="Pcoef" unit="kW/hp, hp, hp/(inHg RPM), inHg, RPM, hp, hp/RPM"
         doc="engine power fit c1 .. c7">
    0.7355  -326.5  0.00412  7.4  2010  408  -0.0965
  </param>

  <!-- dpt = C1 + C2 P / (0.5 rho V^3), P in kW. -->
  <param name="dptcoef" unit="-, W/kW"
         doc="C1 C2 of the dimensionless pressure increase across the propeller">
    0.08696  191.18
  </param>

</parameters>
