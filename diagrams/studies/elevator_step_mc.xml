<?xml version="1.0" encoding="UTF-8"?>
<!--
  elevator_step_mc.xml: a Monte-Carlo of the Beaver's response to a -1 deg
  elevator step (../examples/elevator_step.xml) over the take-off mass and
  the c.g. position, each case trimmed level at 35 m/s, 2000 ft first.

  mass: GM1's 10th element, normal about the data sheet's 2288.231 kg
  (sd 100 kg, kept to 1900 .. 2650 kg); the inertias are left as they are.
  dxcg: the c.g. aft of the point the aerodynamic data are referred to [m],
  normal, sd 5 cm, kept to +-15 cm. Moving the c.g. aft by dx moves the
  pitching moment by -CZ dx / cbar, so each coefficient of Cm (AM row 5)
  gets -CZ_j / cbar (AM row 3, cbar = 1.5875 m) times dxcg added: that is
  what the list of targets below says, coefficient by coefficient.

    fdcrun batch diagrams/studies/elevator_step_mc.xml -o mc.csv
-->
<batch xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../../docs/fdc.xsd" diagram="../examples/elevator_step.xml" seed="20261216" stop="30" dt-out="0.05"
       name="Beaver elevator step: mass and c.g. Monte-Carlo">
  <random draws="200">
    <normal name="mass" target="aircraft.GM1[10]" mean="2288.231" sd="100" lo="1900" hi="2650"/>
    <normal name="dxcg" mean="0" sd="0.05" lo="-0.15" hi="0.15"
            target="aircraft.AM[5,1]+=0.0346709 aircraft.AM[5,2]+=3.5137
                    aircraft.AM[5,4]+=-2.16819 aircraft.AM[5,9]+=1.8822
                    aircraft.AM[5,11]+=0.250709 aircraft.AM[5,12]+=0.867402
                    aircraft.AM[5,15]+=0.794331 aircraft.AM[5,18]+=10.0346"/>
  </random>
  <!-- uaero feeds a Sum here, so its elements go by number: de da dr, and pz -->
  <trim kind="level" V="35" H="609.6" free="uaero.y[1] uaero.y[2] uaero.y[3] uprop.y[2]"/>
  <metric name="de_trim" of="trim" var="uaero.y[1]"/>
  <metric name="alpha_trim" of="trim" var="alpha"/>
  <metric name="q_max" of="max" signal="beaver.x.q"/>
  <metric name="q_min" of="min" signal="beaver.x.q"/>
  <metric name="q_rms" of="rms" signal="beaver.x.q"/>
  <metric name="theta_max" of="max" signal="beaver.x.theta"/>
  <metric name="V_min" of="min" signal="beaver.x.V"/>
  <metric name="H_final" of="final" signal="beaver.x.H"/>
</batch>
