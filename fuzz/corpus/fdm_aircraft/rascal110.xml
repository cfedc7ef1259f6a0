<?xml version="1.0"?>
<!--
  aerie's definition of the Sig Rascal 110 (110 in span, electric), in JSBSim's aircraft format.

  Written for aerie. The physical figures (dimensions, mass, inertia, gear, propulsion and
  aerodynamic coefficients) are those of the public FlightGear/ArduPilot Rascal110 JSBSim model,
  so that aerie and JSBSim fly the same aircraft; the layout and comments are our own.

  Frames: the structural frame used for every <location> has x aft, y right, z up, in inches.
  Signs: a positive aileron command rolls right, a positive elevator command pitches the nose
  down, a positive rudder command yaws the nose left. The propeller torque rolls the aircraft
  left as the power rises.
-->
<fdm_config name="rascal110" version="2.0" release="aerie">

  <fileheader>
    <author> aerie project </author>
    <description> Sig Rascal 110, electric, 14.5 lb </description>
  </fileheader>

  <metrics>
    <wingarea unit="FT2"> 10.57 </wingarea>
    <wingspan unit="FT"> 9.17 </wingspan>
    <chord unit="FT"> 1.15 </chord>
    <htailarea unit="FT2"> 1.69 </htailarea>
    <htailarm unit="FT"> 3.28 </htailarm>
    <vtailarea unit="FT2"> 1.06 </vtailarea>
    <vtailarm unit="FT"> 0 </vtailarm>
    <location name="AERORP" unit="IN"> <x> 37.4 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 20 </x> <y> 0 </y> <z> 5 </z> </location>
    <location name="VRP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <!-- 13 lb empty plus the 1.5 lb tank below (a point mass; the motor burns nothing) -->
  <mass_balance>
    <ixx unit="SLUG*FT2"> 1.95 </ixx>
    <iyy unit="SLUG*FT2"> 1.55 </iyy>
    <izz unit="SLUG*FT2"> 1.91 </izz>
    <ixy unit="SLUG*FT2"> 0 </ixy>
    <ixz unit="SLUG*FT2"> 0 </ixz>
    <iyz unit="SLUG*FT2"> 0 </iyz>
    <emptywt unit="LBS"> 13 </emptywt>
    <location name="CG" unit="IN"> <x> 36.4 </x> <y> 0 </y> <z> 4 </z> </location>
  </mass_balance>

  <!-- tail-dragger: two main wheels ahead of the CG and a steerable tail wheel -->
  <ground_reactions>
    <contact type="BOGEY" name="LEFT_MLG">
      <location unit="IN"> <x> 33.1 </x> <y> -9.9 </y> <z> -13.1 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 120 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 20 </damping_coeff>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> LEFT </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MLG">
      <location unit="IN"> <x> 33.1 </x> <y> 9.9 </y> <z> -13.1 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 120 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 20 </damping_coeff>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> RIGHT </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="TAIL_LG">
      <location unit="IN"> <x> 68.9 </x> <y> 0 </y> <z> -3 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 24 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 20 </damping_coeff>
      <max_steer unit="DEG"> 360.0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
  </ground_reactions>

  <!-- thrust acts at the thruster location; the engine location is not used -->
  <propulsion>
    <engine file="electric_2207w">
      <location unit="IN"> <x> 36 </x> <y> 0 </y> <z> 0 </z> </location>
      <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
      <feed> 0 </feed>
      <thruster file="prop_18x8">
        <location unit="IN"> <x> 1 </x> <y> 0 </y> <z> 0 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
        <p_factor> 1.0 </p_factor>
      </thruster>
    </engine>
    <tank type="FUEL">
      <location unit="IN"> <x> 36.36 </x> <y> 0 </y> <z> -1.89375 </z> </location>
      <capacity unit="LBS"> 1.5 </capacity>
      <contents unit="LBS"> 1.5 </contents>
    </tank>
  </propulsion>

  <flight_control name="rascal110 direct controls">
    <channel name="surfaces">
      <!-- pitch: command plus trim, mapped to -0.35..+0.30 rad of elevator -->
      <summer name="Pitch Trim Sum">
        <input>fcs/elevator-cmd-norm</input>
        <input>fcs/pitch-trim-cmd-norm</input>
        <clipto> <min>-1</min> <max>1</max> </clipto>
      </summer>
      <aerosurface_scale name="Elevator Control">
        <input>fcs/pitch-trim-sum</input>
        <range> <min>-0.35</min> <max>0.3</max> </range>
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Elevator Normalized">
        <input>fcs/elevator-pos-rad</input>
        <domain> <min>-0.3</min> <max>0.3</max> </domain>
        <range> <min>-1</min> <max>1</max> </range>
        <output>fcs/elevator-pos-norm</output>
      </aerosurface_scale>
      <!-- roll: the two ailerons move in opposition, +-0.35 rad -->
      <summer name="Roll Trim Sum">
        <input>fcs/aileron-cmd-norm</input>
        <input>fcs/roll-trim-cmd-norm</input>
        <clipto> <min>-1</min> <max>1</max> </clipto>
      </summer>
      <aerosurface_scale name="Left Aileron Control">
        <input>fcs/roll-trim-sum</input>
        <range> <min>-0.35</min> <max>0.35</max> </range>
        <output>fcs/left-aileron-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Right Aileron Control">
        <input>-fcs/roll-trim-sum</input>
        <range> <min>-0.35</min> <max>0.35</max> </range>
        <output>fcs/right-aileron-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Left aileron Normalized">
        <input>fcs/left-aileron-pos-rad</input>
        <domain> <min>-0.35</min> <max>0.35</max> </domain>
        <range> <min>-1</min> <max>1</max> </range>
        <output>fcs/left-aileron-pos-norm</output>
      </aerosurface_scale>
      <aerosurface_scale name="Right aileron Normalized">
        <input>fcs/right-aileron-pos-rad</input>
        <domain> <min>-0.35</min> <max>0.35</max> </domain>
        <range> <min>-1</min> <max>1</max> </range>
        <output>fcs/right-aileron-pos-norm</output>
      </aerosurface_scale>
      <!-- yaw: rudder +-0.35 rad -->
      <summer name="Rudder Command Sum">
        <input>fcs/rudder-cmd-norm</input>
        <input>fcs/yaw-trim-cmd-norm</input>
        <clipto> <min>-1</min> <max>1</max> </clipto>
      </summer>
      <aerosurface_scale name="Rudder Control">
        <input>fcs/rudder-command-sum</input>
        <range> <min>-0.35</min> <max>0.35</max> </range>
        <output>fcs/rudder-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Rudder Normalized">
        <input>fcs/rudder-pos-rad</input>
        <domain> <min>-0.35</min> <max>0.35</max> </domain>
        <range> <min>-1</min> <max>1</max> </range>
        <output>fcs/rudder-pos-norm</output>
      </aerosurface_scale>
    </channel>
  </flight_control>

  <!-- forces in wind axes (DRAG/SIDE/LIFT), moments in body axes about AERORP -->
  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/coefficient/CD0">
        <description>zero-lift drag against alpha</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar>aero/alpha-rad</independentVar>
            <tableData>
                 -1.57      1.5
                 -0.26    0.056
                   0.0    0.028
                  0.26    0.056
                  1.57      1.5
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/coefficient/CDi">
        <description>induced drag (from the lift coefficient of the previous frame)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/cl-squared</property>
          <value>0.04</value>
        </product>
      </function>
      <function name="aero/coefficient/CDbeta">
        <description>drag from sideslip</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar>aero/beta-rad</independentVar>
            <tableData>
                 -1.57     1.23
                 -0.26     0.05
                   0.0      0.0
                  0.26     0.05
                  1.57     1.23
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/coefficient/CDde">
        <description>drag from elevator deflection</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>fcs/elevator-pos-norm</property>
          <value>0.03</value>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/coefficient/CYb">
        <description>side force from sideslip</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/beta-rad</property>
          <value>-1</value>
        </product>
      </function>
    </axis>

    <axis name="LIFT">
      <function name="aero/coefficient/CLalpha">
        <description>lift against alpha (stalls past 0.23 rad)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar>aero/alpha-rad</independentVar>
            <tableData>
                  -0.2    -0.75
                   0.0     0.25
                  0.23      1.4
                   0.6     0.71
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/coefficient/CLde">
        <description>lift from elevator deflection</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>fcs/elevator-pos-rad</property>
          <value>0.2</value>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/coefficient/Clb">
        <description>dihedral effect</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <value>-0.1</value>
        </product>
      </function>
      <function name="aero/coefficient/Clp">
        <description>roll damping</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <value>-0.4</value>
        </product>
      </function>
      <function name="aero/coefficient/Clr">
        <description>roll from yaw rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <value>0.15</value>
        </product>
      </function>
      <function name="aero/coefficient/Clda">
        <description>aileron power against Mach</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/left-aileron-pos-rad</property>
          <table>
            <independentVar>velocities/mach</independentVar>
            <tableData>
                   0.0     0.13
                   2.0    0.057
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/coefficient/Cldr">
        <description>roll from rudder</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/rudder-pos-rad</property>
          <value>0.01</value>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/coefficient/Cmalpha">
        <description>static pitch stability</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/alpha-rad</property>
          <value>-0.5</value>
        </product>
      </function>
      <function name="aero/coefficient/Cmde">
        <description>elevator power against Mach</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>fcs/elevator-pos-rad</property>
          <table>
            <independentVar>velocities/mach</independentVar>
            <tableData>
                   0.0     -0.5
                   2.0   -0.275
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/coefficient/Cmq">
        <description>pitch damping</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
          <value>-12</value>
        </product>
      </function>
      <function name="aero/coefficient/Cmadot">
        <description>pitch from alpha rate (alphadot of the previous frame)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property>
          <property>aero/alphadot-rad_sec</property>
          <value>-7</value>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/coefficient/Cnb">
        <description>weathercock stability</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <value>0.12</value>
        </product>
      </function>
      <function name="aero/coefficient/Cnr">
        <description>yaw damping</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <value>-0.15</value>
        </product>
      </function>
      <function name="aero/coefficient/Cndr">
        <description>rudder power (positive command yaws the nose left)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/rudder-pos-rad</property>
          <value>-0.05</value>
        </product>
      </function>
      <function name="aero/coefficient/Cnda">
        <description>adverse yaw</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/left-aileron-pos-rad</property>
          <value>-0.03</value>
        </product>
      </function>
      <function name="aero/coefficient/Cndi">
        <description>yaw from tail incidence</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <value>0.0007</value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
