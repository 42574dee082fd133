<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HypersonicVehicle" guid="{a59901f5-e3d1-ec3b-8a46-1431a215e686}" description="Flexible air-breathing hypersonic vehicle (AFRL generic scramjet vehicle): first-principles longitudinal flight dynamics with shock-expansion and piston-theory aerodynamics, a quasi-1D scramjet, an assumed-modes beam and three-layer TPS heat transfer. Two-dimensional: forces, masses and inertias are per metre of span." author="HypersonicVehicle developers" version="0.1.0" generationTool="hand-maintained modelDescription.xml" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HypersonicVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="ft" factor="3.28083989501"/>
      <DisplayUnit name="kft" factor="0.00328083989501"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="ft/s" factor="3.28083989501"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.2957795131"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.2957795131"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="min" factor="0.0166666666666667"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="psf" factor="0.0208854342332"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degR" factor="1.8"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="lbf/ft" factor="0.0685217658568"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg/(s.m)">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg.m2/m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="W/m2">
      <BaseUnit kg="1" s="-3"/>
      <DisplayUnit name="BTU/(ft2.s)" factor="8.80550918412e-05"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit rad="1" m="-1"/>
    </Unit>
    <Unit name="rad/(m.s)">
      <BaseUnit rad="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit s="1" m="-1"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, trim, mode re-solutions and envelope events"/>
    <Category name="logWarning" description="Physical limits reached (thermal choking, saturated controls)"/>
    <Category name="logStatusError" description="Errors: illegal calls, invalid arguments, model errors"/>
    <Category name="logStatusFatal" description="Fatal errors (internal faults caught at the boundary)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="trim_mach" valueReference="0" description="Flight Mach number of the initial condition (trim target)" causality="parameter" variability="fixed">
      <Real start="8.0"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="trim_altitude" valueReference="1" description="Geometric altitude of the initial condition (85 000 ft)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="kft" start="25908.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="trim_flight_path_angle" valueReference="2" description="Flight-path angle of the initial condition" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="trim_enabled" valueReference="0" description="Solve the trim (alpha, elevator, equivalence ratio, static modal deflections) at initialization; if false, start from the reference controls below with alpha = initial_alpha" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="initial_alpha" valueReference="3" description="Angle of attack when trim_enabled = false" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0264"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="reference_elevator" valueReference="4" description="Elevator deflection (trailing edge down) when trim_enabled = false" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="reference_equivalence_ratio" valueReference="5" description="Equivalence ratio when trim_enabled = false" causality="parameter" variability="fixed">
      <Real start="0.25"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="reference_diffuser_area_ratio" valueReference="6" description="Diffuser area ratio A2/A1 (reference value and trim value)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="initial_fuel_fraction" valueReference="7" description="Fuel on board at start as a fraction of tank capacity" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="integrator_step" valueReference="8" description="Internal fixed step of the Runge-Kutta integrator (upper bound: sub-steps land on every communication point)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="integrator_method" valueReference="0" description="Integrator: 2 = explicit midpoint, 4 = classical Runge-Kutta (both fixed step), 5 = error-controlled Dormand-Prince 5(4) with steps no longer than integrator_step, 6 = exponential (third-order exponential Adams: the stiff linear part of a Jacobian integrated exactly; fixed step; runs dynamic_propulsion at the default step), 7 = the exponential method with error control: steps of integrator_step times 2^k up to integrator_max_step, chosen from the estimated local error against integrator_tolerance, never shorter than method 6's" causality="parameter" variability="fixed">
      <Integer start="7"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="integrator_tolerance" valueReference="9" description="Tolerance of the error-controlled integrators: relative (and, in SI units, absolute) for integrator_method = 5; for 7, the local error per step relative to each state's scale (manual, 'Integrators')" causality="parameter" variability="fixed">
      <Real start="1e-6"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="thermal_update_interval" valueReference="10" description="Interval at which the TPS conduction model is advanced (it sub-steps at its own stable step)" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="structure_update_interval" valueReference="11" description="Interval at which the need to re-solve the assumed-modes eigenproblem is checked; it is re-solved when fuel or structure temperature changed by the thresholds of the vehicle configuration" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="piston_theory_order" valueReference="1" description="Unsteady pressure model: 0 = quasi-steady only, 1 = linear piston theory (Bolender 2009, eq. 15), 3 = third-order local piston theory (Rigid-elastic coupling study, eq. 1)" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="dynamic_propulsion" valueReference="1" description="Lumped-volume duct dynamics between inlet and combustor (NASA APSE study, eqs. 1-3) instead of the quasi-steady engine" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="hold_flight_condition" valueReference="2" description="Analysis option: hold the rigid-body state at the initial condition (thermal-soak studies); the structure, the heat transfer and the fuel burn still evolve" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="constant_mass" valueReference="3" description="Analysis option: neglect the mass change of the fuel burn (as Doman 2007 does for its two-hour heating study); the fuel flow is still computed and reported, fuel_remaining stays" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="accelerometer_station" valueReference="12" description="Body station of the accelerometer, aft of the nose" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="ft" start="9.144"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="sas_enabled" valueReference="4" description="Built-in pitch stability augmentation and autopilot (on by default so the open-loop-unstable vehicle holds trim; switch off for open-loop analysis or your own controller); inputs are added to its commands" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="sas_k_q" valueReference="13" description="Pitch-rate feedback gain to elevator (rad per rad/s)" causality="parameter" variability="tunable">
      <Real unit="s" start="1.6"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="sas_k_alpha" valueReference="14" description="Angle-of-attack feedback gain to elevator (rad/rad)" causality="parameter" variability="tunable">
      <Real start="3.2"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="sas_k_gamma" valueReference="15" description="Flight-path-angle command gain of the altitude hold (rad/rad, outer loop)" causality="parameter" variability="tunable">
      <Real start="3.0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="sas_k_h" valueReference="16" description="Altitude error to flight-path-angle command (rad/m)" causality="parameter" variability="tunable">
      <Real unit="rad/m" start="2.0e-5"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="sas_k_h_integral" valueReference="17" description="Integral of altitude error to flight-path-angle command (rad per m s): removes the altitude offset a changing trim (heating, fuel burn) leaves" causality="parameter" variability="tunable">
      <Real unit="rad/(m.s)" start="3.0e-7"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="sas_k_v" valueReference="18" description="Airspeed error to equivalence ratio (1 per m/s)" causality="parameter" variability="tunable">
      <Real unit="s/m" start="0.013"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="sas_k_v_integral" valueReference="19" description="Integral of airspeed error to equivalence ratio (1 per m)" causality="parameter" variability="tunable">
      <Real unit="1/m" start="6.5e-4"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="vehicle_config" valueReference="0" description="Vehicle configuration file in the FMU resources folder" causality="parameter" variability="fixed">
      <String start="vehicle.json"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="delta_elevator" valueReference="20" description="Elevator deflection increment on the reference (trim) value, trailing edge down positive" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="delta_canard" valueReference="21" description="Canard deflection increment on the reference value (ignored when the configuration has no canard)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="delta_equivalence_ratio" valueReference="22" description="Equivalence-ratio increment on the reference (trim) value" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="delta_diffuser_area_ratio" valueReference="23" description="Diffuser area-ratio increment on the reference value" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="gust_vertical_velocity" valueReference="24" description="Vertical velocity of the air mass, positive upward (raises the angle of attack)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="command_delta_altitude" valueReference="25" description="Autopilot altitude set-point change from the initial altitude (used when sas_enabled)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="ft" start="0.0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="command_delta_velocity" valueReference="26" description="Autopilot airspeed set-point change from the initial airspeed (used when sas_enabled)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="velocity" valueReference="27" description="True airspeed V" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="flight_path_angle" valueReference="28" description="Flight-path angle gamma" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="altitude" valueReference="29" description="Geometric altitude h" causality="output" variability="continuous">
      <Real unit="m" displayUnit="kft"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="alpha" valueReference="30" description="Angle of attack" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="pitch_rate" valueReference="31" description="Pitch rate Q" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="pitch_attitude" valueReference="32" description="Pitch attitude theta = alpha + gamma" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="downrange" valueReference="33" description="Ground distance flown over the spherical earth" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="eta_1" valueReference="34" description="Modal coordinate of flexible mode 1 (its nose deflection, positive down)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="eta_2" valueReference="35" description="Modal coordinate of flexible mode 2 (its nose deflection, positive down)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="eta_3" valueReference="36" description="Modal coordinate of flexible mode 3 (its nose deflection, positive down)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="eta_dot_1" valueReference="37" description="Rate of modal coordinate 1" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="eta_dot_2" valueReference="38" description="Rate of modal coordinate 2" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="eta_dot_3" valueReference="39" description="Rate of modal coordinate 3" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="der_velocity" valueReference="40" description="dV/dt" causality="output" variability="continuous">
      <Real unit="m/s2" derivative="36"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="der_flight_path_angle" valueReference="41" description="d gamma/dt" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="37"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="der_altitude" valueReference="42" description="dh/dt" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s" derivative="38"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="der_alpha" valueReference="43" description="d alpha/dt" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="39"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="der_pitch_rate" valueReference="44" description="dQ/dt" causality="output" variability="continuous">
      <Real unit="rad/s2" derivative="40"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="mach" valueReference="45" description="Flight Mach number" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="dynamic_pressure" valueReference="46" description="Freestream dynamic pressure" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="ambient_pressure" valueReference="47" description="US76 static pressure" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="ambient_temperature" valueReference="48" description="US76 static temperature" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="ambient_density" valueReference="49" description="US76 density" causality="output" variability="continuous">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="gravity" valueReference="50" description="Local gravity mu/r^2" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="load_factor" valueReference="51" description="Normal load factor n_z = (L + T sin alpha)/(m g)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="lift" valueReference="52" description="Total lift per unit span" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="drag" valueReference="53" description="Total drag per unit span" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="lift_steady" valueReference="54" description="Lift from quasi-steady shock-expansion pressures" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="lift_unsteady" valueReference="55" description="Lift from piston-theory pressures" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="lift_viscous" valueReference="56" description="Lift from skin friction" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="drag_steady" valueReference="57" description="Drag from quasi-steady pressures" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="drag_unsteady" valueReference="58" description="Drag from piston-theory pressures" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="drag_viscous" valueReference="59" description="Skin-friction drag" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="pitching_moment" valueReference="60" description="Total aerodynamic pitching moment about the cg per unit span, nose-up positive" causality="output" variability="continuous">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="moment_steady" valueReference="61" description="Pitching moment from quasi-steady pressures" causality="output" variability="continuous">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="moment_unsteady" valueReference="62" description="Pitching moment from piston-theory pressures" causality="output" variability="continuous">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="moment_viscous" valueReference="63" description="Pitching moment from skin friction" causality="output" variability="continuous">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="p_upper_forebody" valueReference="64" description="Mean pressure on the upper forebody" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="p_upper_aftbody" valueReference="65" description="Mean pressure on the upper aftbody" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="p_lower_forebody" valueReference="66" description="Mean pressure on the lower forebody (at the inlet)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="p_nacelle" valueReference="67" description="Pressure on the engine nacelle underside" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="p_aftbody" valueReference="68" description="Mean plume pressure on the aftbody ramp" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="p_elevator_lower" valueReference="69" description="Pressure on the elevator lower face" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="p_elevator_upper" valueReference="70" description="Pressure on the elevator upper face" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="thrust" valueReference="71" description="Engine thrust per unit span along the engine axis" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="engine_moment" valueReference="72" description="Pitching moment of the engine (thrust, inlet turning) about the cg, nose-up positive" causality="output" variability="continuous">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="captured_mass_flow" valueReference="73" description="Air mass flow captured by the inlet per unit span" causality="output" variability="continuous">
      <Real unit="kg/(s.m)"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="fuel_mass_flow" valueReference="74" description="Hydrogen mass flow per unit span" causality="output" variability="continuous">
      <Real unit="kg/(s.m)"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="combustor_inlet_mach" valueReference="75" description="Mach number at the combustor entrance" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="combustor_exit_mach" valueReference="76" description="Mach number at the combustor exit" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="combustor_inlet_total_temperature" valueReference="77" description="Total temperature at the combustor entrance" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="combustor_exit_total_temperature" valueReference="78" description="Total temperature at the combustor exit" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="nozzle_exit_pressure" valueReference="79" description="Static pressure at the internal-nozzle exit" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="psf"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="inlet_regime" valueReference="2" description="Bow shock relative to the cowl lip: 1 = forward of the lip (spillage), 2 = on the lip, 3 = inside the inlet (reflected shock)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="combustor_choked" valueReference="5" description="True when the requested heat addition would thermally choke the combustor and was limited at the choking point" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="mass" valueReference="80" description="Vehicle mass per unit span" causality="output" variability="continuous">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="fuel_remaining" valueReference="81" description="Fuel on board per unit span" causality="output" variability="continuous">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="cg_station" valueReference="82" description="Centre-of-gravity station aft of the nose" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="pitch_inertia" valueReference="83" description="Pitch moment of inertia about the cg per unit span" causality="output" variability="continuous">
      <Real unit="kg.m2/m"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="omega_1" valueReference="84" description="Natural frequency of flexible mode 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="omega_2" valueReference="85" description="Natural frequency of flexible mode 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="omega_3" valueReference="86" description="Natural frequency of flexible mode 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="nose_deflection" valueReference="87" description="Elastic deflection at the nose, positive down" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="tail_deflection" valueReference="88" description="Elastic deflection at the tail, positive down" causality="output" variability="continuous">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="nose_slope" valueReference="89" description="Elastic slope dw/ds at the nose" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="elevator_slope" valueReference="90" description="Elastic slope dw/ds at the elevator hinge station" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="accelerometer_nz" valueReference="91" description="Normal acceleration at accelerometer_station in g (positive up, rigid + elastic)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="elevator" valueReference="92" description="Applied elevator deflection (reference + SAS + input)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="canard" valueReference="93" description="Applied canard deflection" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="equivalence_ratio" valueReference="94" description="Applied equivalence ratio" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="diffuser_area_ratio" valueReference="95" description="Applied diffuser area ratio" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="surface_temperature_1" valueReference="96" description="Outer TPS surface temperature at thermal station 1" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="surface_temperature_2" valueReference="97" description="Outer TPS surface temperature at thermal station 2" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="surface_temperature_3" valueReference="98" description="Outer TPS surface temperature at thermal station 3" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="surface_temperature_4" valueReference="99" description="Outer TPS surface temperature at thermal station 4" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="surface_temperature_5" valueReference="100" description="Outer TPS surface temperature at thermal station 5" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 112 --><ScalarVariable name="surface_temperature_6" valueReference="101" description="Outer TPS surface temperature at thermal station 6" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 113 --><ScalarVariable name="surface_temperature_7" valueReference="102" description="Outer TPS surface temperature at thermal station 7" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 114 --><ScalarVariable name="surface_temperature_8" valueReference="103" description="Outer TPS surface temperature at thermal station 8" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 115 --><ScalarVariable name="surface_temperature_9" valueReference="104" description="Outer TPS surface temperature at thermal station 9" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 116 --><ScalarVariable name="surface_temperature_10" valueReference="105" description="Outer TPS surface temperature at thermal station 10" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 117 --><ScalarVariable name="structure_temperature_1" valueReference="106" description="Mean titanium structure temperature at thermal station 1" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 118 --><ScalarVariable name="structure_temperature_2" valueReference="107" description="Mean titanium structure temperature at thermal station 2" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 119 --><ScalarVariable name="structure_temperature_3" valueReference="108" description="Mean titanium structure temperature at thermal station 3" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 120 --><ScalarVariable name="structure_temperature_4" valueReference="109" description="Mean titanium structure temperature at thermal station 4" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 121 --><ScalarVariable name="structure_temperature_5" valueReference="110" description="Mean titanium structure temperature at thermal station 5" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 122 --><ScalarVariable name="structure_temperature_6" valueReference="111" description="Mean titanium structure temperature at thermal station 6" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 123 --><ScalarVariable name="structure_temperature_7" valueReference="112" description="Mean titanium structure temperature at thermal station 7" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 124 --><ScalarVariable name="structure_temperature_8" valueReference="113" description="Mean titanium structure temperature at thermal station 8" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 125 --><ScalarVariable name="structure_temperature_9" valueReference="114" description="Mean titanium structure temperature at thermal station 9" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 126 --><ScalarVariable name="structure_temperature_10" valueReference="115" description="Mean titanium structure temperature at thermal station 10" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degR"/>
    </ScalarVariable>
    <!-- 127 --><ScalarVariable name="net_heat_flux_1" valueReference="116" description="Net heat flux into the TPS surface at thermal station 1 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 128 --><ScalarVariable name="net_heat_flux_2" valueReference="117" description="Net heat flux into the TPS surface at thermal station 2 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 129 --><ScalarVariable name="net_heat_flux_3" valueReference="118" description="Net heat flux into the TPS surface at thermal station 3 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 130 --><ScalarVariable name="net_heat_flux_4" valueReference="119" description="Net heat flux into the TPS surface at thermal station 4 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 131 --><ScalarVariable name="net_heat_flux_5" valueReference="120" description="Net heat flux into the TPS surface at thermal station 5 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 132 --><ScalarVariable name="net_heat_flux_6" valueReference="121" description="Net heat flux into the TPS surface at thermal station 6 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 133 --><ScalarVariable name="net_heat_flux_7" valueReference="122" description="Net heat flux into the TPS surface at thermal station 7 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 134 --><ScalarVariable name="net_heat_flux_8" valueReference="123" description="Net heat flux into the TPS surface at thermal station 8 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 135 --><ScalarVariable name="net_heat_flux_9" valueReference="124" description="Net heat flux into the TPS surface at thermal station 9 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 136 --><ScalarVariable name="net_heat_flux_10" valueReference="125" description="Net heat flux into the TPS surface at thermal station 10 (convection minus radiation)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="BTU/(ft2.s)"/>
    </ScalarVariable>
    <!-- 137 --><ScalarVariable name="trim_velocity" valueReference="126" description="Airspeed of the initial condition" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 138 --><ScalarVariable name="trim_alpha" valueReference="127" description="Trimmed angle of attack" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 139 --><ScalarVariable name="trim_elevator" valueReference="128" description="Trimmed elevator deflection" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 140 --><ScalarVariable name="trim_equivalence_ratio" valueReference="129" description="Trimmed equivalence ratio" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 141 --><ScalarVariable name="trim_residual" valueReference="130" description="Largest scaled state-derivative residual of the trim solution" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 142 --><ScalarVariable name="thermal_station_1" valueReference="131" description="Body station of thermal station 1, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 143 --><ScalarVariable name="thermal_station_2" valueReference="132" description="Body station of thermal station 2, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 144 --><ScalarVariable name="thermal_station_3" valueReference="133" description="Body station of thermal station 3, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 145 --><ScalarVariable name="thermal_station_4" valueReference="134" description="Body station of thermal station 4, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 146 --><ScalarVariable name="thermal_station_5" valueReference="135" description="Body station of thermal station 5, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 147 --><ScalarVariable name="thermal_station_6" valueReference="136" description="Body station of thermal station 6, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 148 --><ScalarVariable name="thermal_station_7" valueReference="137" description="Body station of thermal station 7, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 149 --><ScalarVariable name="thermal_station_8" valueReference="138" description="Body station of thermal station 8, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 150 --><ScalarVariable name="thermal_station_9" valueReference="139" description="Body station of thermal station 9, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 151 --><ScalarVariable name="thermal_station_10" valueReference="140" description="Body station of thermal station 10, aft of the nose" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- 152 --><ScalarVariable name="thermal_station_upper_mask" valueReference="3" description="Bit n-1 set when thermal station n is on the upper surface" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 153 --><ScalarVariable name="inlet_force_x" valueReference="141" description="Inlet turning force per unit span, body x (forward) component: the force the engine inlet exerts on the vehicle in turning the captured stream onto the engine axis (part of the engine force)" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 154 --><ScalarVariable name="inlet_force_z" valueReference="142" description="Inlet turning force per unit span, body z (down) component (part of the engine force)" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 155 --><ScalarVariable name="net_force_x" valueReference="143" description="Net aerodynamic plus engine force per unit span, body x (forward): with gravity it gives the translational acceleration" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 156 --><ScalarVariable name="net_force_z" valueReference="144" description="Net aerodynamic plus engine force per unit span, body z (down)" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="lbf/ft"/>
    </ScalarVariable>
    <!-- 157 --><ScalarVariable name="elevator_regime" valueReference="4" description="Flow reaching the elevator: 0 = both faces in the freestream (aero.control_surface_inflow = freestream), 1 = both faces in the flow under the nacelle, 2 = lower face under the nacelle and upper face in the plume (leading edge above the shear layer)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- 158 --><ScalarVariable name="integrator_max_step" valueReference="145" description="Longest step of the error-controlled exponential integrator (integrator_method = 7); its steps are also broken at the communication points and the slow-model updates" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- 159 --><ScalarVariable name="initial_thermal_state" valueReference="1" description="Thermal state of the wall at initialization: surface_equilibrium (default) = at every station the TPS in steady conduction under the heating of the trimmed flight, its inner face at the initial structure temperature, the outer face in balance between convective heating, radiation and conduction, solved together with the trim; soaked = that state integrated at the trimmed flight condition for initial_soak_time, the modes solved at the resulting structure temperatures and the vehicle re-trimmed, iterated to convergence (the hot-structure plant of a long cruise); cold = every layer at the configuration's initial wall temperature" causality="parameter" variability="fixed">
      <String start="surface_equilibrium"/>
    </ScalarVariable>
    <!-- 160 --><ScalarVariable name="initial_soak_time" valueReference="146" description="Time the TPS is soaked at the trimmed flight condition before t = 0 when initial_thermal_state = soaked (ignored otherwise)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="min" start="7200" min="0"/>
    </ScalarVariable>
    <!-- 161 --><ScalarVariable name="turbulence_intensity" valueReference="147" description="Dryden turbulence inside the FMU (MIL-F-8785C, Flying Qualities of Piloted Airplanes, 1980, and MIL-HDBK-1797, Flying Qualities of Piloted Aircraft, 1997): rms sigma_w of the vertical turbulence velocity; 0 (the default) is off; at or above the initial airspeed it is refused (Taylor's frozen-turbulence hypothesis needs turbulence far slower than the flight). The trim and the initial wall are those of calm air. Frozen turbulence at the initial airspeed, sampled every 0.005 s on a fixed grid from the start time by exactly discretized shaping filters and interpolated linearly between samples: the same turbulence whatever the communication step; added to gust_vertical_velocity. Tunable: a change of it or of turbulence_seed between steps starts the turbulence afresh at that communication point, as an initialization there would (stationary, the grid from that time, a function of the seed and the time since the change alone; the scale lengths and the airspeed stay those of the initial flight condition): a calm soak, then turbulence from a saved state, each branch with its own seed" causality="parameter" variability="tunable">
      <Real unit="m/s" displayUnit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- 162 --><ScalarVariable name="turbulence_seed" valueReference="5" description="Seed of the turbulence's counter-based random generator (SplitMix64 hash of seed and sample index, Box-Muller normal deviates): the same seed gives the same turbulence bit for bit. Tunable, as turbulence_intensity is" causality="parameter" variability="tunable">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 163 --><ScalarVariable name="turbulence_longitudinal_intensity" valueReference="148" description="rms sigma_u of the longitudinal turbulence velocity; negative (the default) is the specification's rule at the initial altitude: sigma_u = sigma_w above 2000 ft, sigma_w / (0.177 + 0.000823 h)^0.4 below 1000 ft (h in ft), linear between (MIL-F-8785C, Flying Qualities of Piloted Airplanes, 1980, and MIL-HDBK-1797, Flying Qualities of Piloted Aircraft, 1997); 0 is no longitudinal turbulence" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="ft/s" start="-1.0"/>
    </ScalarVariable>
    <!-- 164 --><ScalarVariable name="turbulence_scale_length_vertical" valueReference="149" description="Dryden vertical scale length L_w; 0 or negative (the default) is the specification's rule at the initial altitude: 1750 ft above 2000 ft, L_w = h below 1000 ft, linear between (MIL-F-8785C, Flying Qualities of Piloted Airplanes, 1980, and MIL-HDBK-1797, Flying Qualities of Piloted Aircraft, 1997)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="ft" start="0.0"/>
    </ScalarVariable>
    <!-- 165 --><ScalarVariable name="turbulence_scale_length_longitudinal" valueReference="150" description="Dryden longitudinal scale length L_u; 0 or negative (the default) is the specification's rule at the initial altitude: 1750 ft above 2000 ft, h / (0.177 + 0.000823 h)^1.2 below 1000 ft (h in ft), linear between (MIL-F-8785C, Flying Qualities of Piloted Airplanes, 1980, and MIL-HDBK-1797, Flying Qualities of Piloted Aircraft, 1997)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="ft" start="0.0"/>
    </ScalarVariable>
    <!-- 166 --><ScalarVariable name="discrete_gust_amplitude" valueReference="151" description="Amplitude v_m of the discrete vertical gust, positive upward; 0 (the default) is off. The specification's 1-cosine shape: v = v_m / 2 (1 - cos(pi x / d_m)) over the gust length d_m, v_m beyond, x the distance flown at the initial airspeed since discrete_gust_start_time (MIL-F-8785C, Flying Qualities of Piloted Airplanes, 1980, and MIL-HDBK-1797, Flying Qualities of Piloted Aircraft, 1997); added to gust_vertical_velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="ft/s" start="0.0"/>
    </ScalarVariable>
    <!-- 167 --><ScalarVariable name="discrete_gust_start_time" valueReference="152" description="Time at which the vehicle enters the discrete gust" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- 168 --><ScalarVariable name="discrete_gust_length" valueReference="153" description="Gust length d_m of the discrete gust, the distance over which it rises to its amplitude (default ours: 1750 ft, the high-altitude Dryden scale length)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="ft" start="533.4"/>
    </ScalarVariable>
    <!-- 169 --><ScalarVariable name="turbulence_vertical_velocity" valueReference="154" description="Vertical Dryden turbulence velocity of the air mass, positive upward (0 when turbulence_intensity = 0)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 170 --><ScalarVariable name="turbulence_longitudinal_velocity" valueReference="155" description="Longitudinal Dryden turbulence velocity of the air mass along the flight direction, positive forward (a tailwind: it lowers the airspeed the aerodynamics and the engine see)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 171 --><ScalarVariable name="discrete_gust_velocity" valueReference="156" description="Vertical velocity of the discrete 1-cosine gust, positive upward" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="ft/s"/>
    </ScalarVariable>
    <!-- 172 --><ScalarVariable name="actuator_dynamics" valueReference="6" description="Actuator dynamics: the elevator and canard as second-order actuators with rate and position limits, the fuel valve as a first-order lag on the equivalence ratio; their states are integrated, saved with the FMU state and part of the linear model, started at rest at the trimmed controls. True, the default: the plant a controller is designed against. False is the ideal actuators: the commanded controls act at once, as in the papers' model" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 173 --><ScalarVariable name="actuator_natural_frequency" valueReference="157" description="Natural frequency of the elevator and canard actuators (actuator_dynamics): 20 rad/s, the actuator bandwidth of Doman, Modeling and Control Challenges for Airbreathing Hypersonic Vehicles, slides, SAE Aerospace Guidance and Control Committee meeting, Air Force Research Laboratory, 2007, above the first bending mode" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="20.0"/>
    </ScalarVariable>
    <!-- 174 --><ScalarVariable name="actuator_damping_ratio" valueReference="158" description="Damping ratio of the elevator and canard actuators (actuator_dynamics; the default 0.7 is ours)" causality="parameter" variability="fixed">
      <Real start="0.7"/>
    </ScalarVariable>
    <!-- 175 --><ScalarVariable name="actuator_rate_limit" valueReference="159" description="Deflection rate limit of the elevator and canard actuators, an exact saturation of the rate loop's commanded rate (actuator_dynamics; the default 1 rad/s, 57.3 deg/s, is ours)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="1.0"/>
    </ScalarVariable>
    <!-- 176 --><ScalarVariable name="actuator_position_limit" valueReference="160" description="Deflection limit of the elevator and canard actuators, both directions: their commands are held within it (actuator_dynamics); 0 or negative (the default) is the vehicle configuration's control-surface limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 177 --><ScalarVariable name="fuel_valve_time_constant" valueReference="161" description="Time constant of the fuel valve's first-order lag on the equivalence ratio (actuator_dynamics; the default is ours)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <!-- 178 --><ScalarVariable name="elevator_rate" valueReference="162" description="Elevator deflection rate (the actuator's state; 0 with ideal actuators)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 179 --><ScalarVariable name="canard_rate" valueReference="163" description="Canard deflection rate (the actuator's state; 0 with ideal actuators)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 180 --><ScalarVariable name="actuator_limit_active" valueReference="7" description="True when the rate limit or the position limit of the elevator or canard actuator acts (actuator_dynamics)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="31 32 33 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="29 33 34" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="79" dependencies="29 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="31 32 33 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="31 32 33 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="31 33 35" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="84" dependencies="32 33" dependenciesKind="dependent dependent"/>
      <Unknown index="85" dependencies="31 32 33 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="31 32 33 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="31 32 33 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="31 32 33 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="29 34" dependenciesKind="dependent dependent"/>
      <Unknown index="104" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="105" dependencies="31 35" dependenciesKind="dependent dependent"/>
      <Unknown index="106" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="" dependenciesKind=""/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="" dependenciesKind=""/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="" dependenciesKind=""/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="" dependenciesKind=""/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="" dependenciesKind=""/>
      <Unknown index="126" dependencies="" dependenciesKind=""/>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="" dependenciesKind=""/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="154" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="155" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="29 33 34" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="169" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="29 30 34" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="49" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 32 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 32 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 32 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 32 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 32 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 32 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 32 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 32 33 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 34 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 30 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 31 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 32 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 33 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 34 158 159 160 161 162 163 164 165 166 167 168 172 173 174 175 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
