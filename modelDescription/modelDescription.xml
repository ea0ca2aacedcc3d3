<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tethernet" guid="{8116e401-31e5-8f85-5b37-179685a27466}" description="Tethered-net capture of space debris (Benvenuto, Lavagna &amp; Salvi 2016) as an FMI 2.0 Co-Simulation FMU" version="0.1.0" generationTool="tethernet 0.1.0 (examples/gen_model_description.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="tethernet" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="SolverMethod" description="integration scheme">
      <Enumeration>
        <Item name="scene" value="1" description="the scene&apos;s own integrator"/>
        <Item name="verlet" value="2" description="kick-drift-kick leapfrog, substeps from a stiffness bound"/>
        <Item name="rk4" value="3" description="classical Runge-Kutta, fixed step"/>
        <Item name="dopri5" value="4" description="Dormand-Prince 5(4), adaptive"/>
        <Item name="implicit" value="5" description="linearly implicit backward Euler"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: the function, the variable, the expected and the actual value"/>
    <Category name="logStatusWarning" description="warnings (e.g. an input without effect in this scene)"/>
    <Category name="logEvents" description="mode changes: initialization, scene built, reset, FMU state restored"/>
    <Category name="logSolver" description="per step: integrator, force evaluations, steps taken"/>
    <Category name="logAll" description="every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="scene" valueReference="1" description="scene: a preset (deploy, tug, iod, iod_fixed_point, deorbit, envisat, envisat_conical) or a .toml path, relative paths resolved in the FMU resources" causality="parameter" variability="fixed" initial="exact">
      <String start="iod"/>
    </ScalarVariable>
    <ScalarVariable name="scene.set" valueReference="11" description="assignments to any scene key, applied before the scene is checked: `key.path=VALUE` items separated by ; or new lines, VALUE in TOML (net.mesh_m=0.25; bullet[0].speed_m_s=2.5; target.initial.omega_body_deg_s=[0,5,0]), array entries 0-based; empty = none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="output.vtk_dir" valueReference="12" description="directory of a ParaView time series (tethernet.pvd, and net_, bodies_ and contacts_ .vtu files per frame; positions relative to the chaser, LVLH axes), written at the communication points; created if absent, an earlier series there replaced; empty = none. A write failure is a warning and stops the series" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="output.vtk_interval" valueReference="13" description="time between ParaView frames: a frame at the first communication point at or after each multiple; 0 = every communication point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="2" description="integrator (1 = the scene&apos;s own); tunable: set between steps, the integrator switches from the current state" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="SolverMethod" min="1" max="5" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="3" description="dopri5 relative tolerance: 0 (the scene&apos;s) or in [1e-14, 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol" valueReference="4" description="dopri5 absolute tolerance: 0 (the scene&apos;s) or in [1e-15, 1e6]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="5" description="integrator step or step bound: 0 (the scene&apos;s or automatic) or in [1e-9, 1000]; tunable, as solver.method" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tether.youngs_modulus" valueReference="6" description="tether Young&apos;s modulus (0 = the scene&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tether.damping_ratio" valueReference="7" description="damping ratio of the tether&apos;s first axial mode: -1 (the scene&apos;s damping) or &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="tether.segments" valueReference="8" description="tether segment count (0 = the scene&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.youngs_modulus" valueReference="9" description="net thread Young&apos;s modulus (0 = the scene&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.damping_ratio" valueReference="10" description="net thread damping ratio xi: -1 (the scene&apos;s) or &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="100" description="main thrust along the chaser thrust axis" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.force[1]" valueReference="101" description="RCS force, chaser body x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.force[2]" valueReference="102" description="RCS force, chaser body y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.force[3]" valueReference="103" description="RCS force, chaser body z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque[1]" valueReference="104" description="attitude control torque, chaser body x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque[2]" valueReference="105" description="attitude control torque, chaser body y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque[3]" valueReference="106" description="attitude control torque, chaser body z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].reeled" valueReference="107" description="length reeled in by closing winch 1, in bullet[1]: the ring span from bullet 1&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].reeled" valueReference="108" description="length reeled in by closing winch 2, in bullet[2]: the ring span from bullet 2&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].reeled" valueReference="109" description="length reeled in by closing winch 3, in bullet[3]: the ring span from bullet 3&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].reeled" valueReference="110" description="length reeled in by closing winch 4, in bullet[4]: the ring span from bullet 4&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].reeled" valueReference="111" description="length reeled in by closing winch 5, in bullet[5]: the ring span from bullet 5&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].reeled" valueReference="112" description="length reeled in by closing winch 6, in bullet[6]: the ring span from bullet 6&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].reeled" valueReference="113" description="length reeled in by closing winch 7, in bullet[7]: the ring span from bullet 7&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].reeled" valueReference="114" description="length reeled in by closing winch 8, in bullet[8]: the ring span from bullet 8&apos;s knot to the next bullet&apos;s, its setpoint: reached at the end of the communication step at constant speed, or followed at the limits of [net.closing.winch]; clamped with a warning beyond its stored length" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tether.tension" valueReference="200" description="tension of the tether segment at its first end (the chaser)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tether.tension_max" valueReference="201" description="largest tether segment tension" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="net.tension_max" valueReference="202" description="largest net thread tension" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="net.closing_tension_max" valueReference="271" description="largest closing-ring segment tension (the winch controller&apos;s stall signal; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rel.r_lvlh[1]" valueReference="203" description="target position relative to the chaser, chaser LVLH x (R-bar)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rel.r_lvlh[2]" valueReference="204" description="target position relative to the chaser, chaser LVLH y (V-bar)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rel.r_lvlh[3]" valueReference="205" description="target position relative to the chaser, chaser LVLH z (H-bar)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rel.v_lvlh[1]" valueReference="206" description="target velocity relative to the chaser, seen in the rotating LVLH, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rel.v_lvlh[2]" valueReference="207" description="target velocity relative to the chaser, seen in the rotating LVLH, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rel.v_lvlh[3]" valueReference="208" description="target velocity relative to the chaser, seen in the rotating LVLH, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rel.distance" valueReference="209" description="distance between the chaser and target centres of mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.r_eci[1]" valueReference="210" description="chaser position, ECI x (scene axes in free space)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.r_eci[2]" valueReference="211" description="chaser position, ECI y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.r_eci[3]" valueReference="212" description="chaser position, ECI z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.v_eci[1]" valueReference="213" description="chaser velocity, ECI x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.v_eci[2]" valueReference="214" description="chaser velocity, ECI y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.v_eci[3]" valueReference="215" description="chaser velocity, ECI z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.x" valueReference="216" description="chaser attitude quaternion ECI to body, x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.y" valueReference="217" description="chaser attitude quaternion ECI to body, y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.z" valueReference="218" description="chaser attitude quaternion ECI to body, z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.w" valueReference="219" description="chaser attitude quaternion ECI to body, w (scalar)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="chaser.omega_body[1]" valueReference="220" description="chaser angular velocity, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.omega_body[2]" valueReference="221" description="chaser angular velocity, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.omega_body[3]" valueReference="222" description="chaser angular velocity, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.q.x" valueReference="223" description="target attitude quaternion ECI to body, x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="target.q.y" valueReference="224" description="target attitude quaternion ECI to body, y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="target.q.z" valueReference="225" description="target attitude quaternion ECI to body, z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="target.q.w" valueReference="226" description="target attitude quaternion ECI to body, w (scalar)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="target.omega_body[1]" valueReference="227" description="target angular velocity, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.omega_body[2]" valueReference="228" description="target angular velocity, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.omega_body[3]" valueReference="229" description="target angular velocity, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="target.h_body[1]" valueReference="230" description="target angular momentum I w, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="target.h_body[2]" valueReference="231" description="target angular momentum I w, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="target.h_body[3]" valueReference="232" description="target angular momentum I w, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[1].r_lvlh[1]" valueReference="233" description="bullet 1 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[1].r_lvlh[2]" valueReference="234" description="bullet 1 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[1].r_lvlh[3]" valueReference="235" description="bullet 1 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[2].r_lvlh[1]" valueReference="236" description="bullet 2 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[2].r_lvlh[2]" valueReference="237" description="bullet 2 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[2].r_lvlh[3]" valueReference="238" description="bullet 2 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[3].r_lvlh[1]" valueReference="239" description="bullet 3 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[3].r_lvlh[2]" valueReference="240" description="bullet 3 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[3].r_lvlh[3]" valueReference="241" description="bullet 3 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[4].r_lvlh[1]" valueReference="242" description="bullet 4 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[4].r_lvlh[2]" valueReference="243" description="bullet 4 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[4].r_lvlh[3]" valueReference="244" description="bullet 4 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[5].r_lvlh[1]" valueReference="245" description="bullet 5 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[5].r_lvlh[2]" valueReference="246" description="bullet 5 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[5].r_lvlh[3]" valueReference="247" description="bullet 5 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[6].r_lvlh[1]" valueReference="248" description="bullet 6 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[6].r_lvlh[2]" valueReference="249" description="bullet 6 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[6].r_lvlh[3]" valueReference="250" description="bullet 6 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[7].r_lvlh[1]" valueReference="251" description="bullet 7 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[7].r_lvlh[2]" valueReference="252" description="bullet 7 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[7].r_lvlh[3]" valueReference="253" description="bullet 7 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[8].r_lvlh[1]" valueReference="254" description="bullet 8 relative to the chaser, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[8].r_lvlh[2]" valueReference="255" description="bullet 8 relative to the chaser, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bullet[8].r_lvlh[3]" valueReference="256" description="bullet 8 relative to the chaser, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.force[1]" valueReference="257" description="net-on-target contact force, chaser LVLH x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.force[2]" valueReference="258" description="net-on-target contact force, chaser LVLH y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.force[3]" valueReference="259" description="net-on-target contact force, chaser LVLH z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.torque[1]" valueReference="260" description="net-on-target contact torque about the target centre of mass, target body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.torque[2]" valueReference="261" description="net-on-target contact torque about the target centre of mass, target body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.torque[3]" valueReference="262" description="net-on-target contact torque about the target centre of mass, target body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.count" valueReference="263" description="number of active net-target contacts" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contact.impact" valueReference="264" description="latched true at the first net-target contact (the host&apos;s trigger for closing)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="265" description="kinetic energy, absolute velocities" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.elastic" valueReference="266" description="elastic energy of tether and net threads and of contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="267" description="gravitational potential energy (0 without gravity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="268" description="energy dissipated since t = 0 (thread damping, contact hysteresis, friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.external_work" valueReference="269" description="work done by the host inputs since t = 0 (with propulsion, less the energy its exhaust carries away)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="work.rhs_evals" valueReference="270" description="force (right-hand-side) evaluations so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="work.factorizations" valueReference="302" description="system matrix factorizations of the implicit scheme so far (about one a step when threads do not snap taut and slack)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="target.h_tow_axial" valueReference="272" description="target angular momentum along the tow line (target to chaser centre of mass); no tether or net torque acts about it" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="target.h_tow_cross" valueReference="273" description="magnitude of the target angular momentum across the tow line (tumble, tail wagging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="energy.environment_work" valueReference="274" description="work done by drag and solar pressure since t = 0 (0 without them)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.mass" valueReference="275" description="chaser mass with its lumped share of the tether, falling as its thrusters burn propellant" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.propellant_used" valueReference="276" description="propellant the chaser has burnt since t = 0 (0 without propulsion)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="environment.density" valueReference="277" description="atmospheric density at the chaser (0 without drag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="environment.sunlight" valueReference="278" description="fraction of the Sun&apos;s disc in view at the reference point (1 without srp)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="contact.body_distance" valueReference="279" description="closest distance between the chaser&apos;s and the target&apos;s boxes, minus the deepest penetration when they overlap (0 without both bodies)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact.body_force" valueReference="280" description="magnitude of the chaser-target contact force (0 without effect body_contact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.altitude" valueReference="281" description="chaser altitude above the WGS-84 ellipsoid (0 in free space)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.flight_path_angle" valueReference="282" description="chaser inertial flight path angle: ECI velocity above the local horizontal, negative descending (0 in free space)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sun.direction_eci[1]" valueReference="283" description="unit vector from the chaser toward the Sun, ECI x (0 without orbit.epoch)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sun.direction_eci[2]" valueReference="284" description="unit vector from the chaser toward the Sun, ECI y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sun.direction_eci[3]" valueReference="285" description="unit vector from the chaser toward the Sun, ECI z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].reeled_actual" valueReference="286" description="length closing winch 1 has reeled in (its setpoint winch[1].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].reeled_actual" valueReference="287" description="length closing winch 2 has reeled in (its setpoint winch[2].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].reeled_actual" valueReference="288" description="length closing winch 3 has reeled in (its setpoint winch[3].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].reeled_actual" valueReference="289" description="length closing winch 4 has reeled in (its setpoint winch[4].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].reeled_actual" valueReference="290" description="length closing winch 5 has reeled in (its setpoint winch[5].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].reeled_actual" valueReference="291" description="length closing winch 6 has reeled in (its setpoint winch[6].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].reeled_actual" valueReference="292" description="length closing winch 7 has reeled in (its setpoint winch[7].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].reeled_actual" valueReference="293" description="length closing winch 8 has reeled in (its setpoint winch[8].reeled as the winch followed it; 0 without a ring)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="winch[1].stalled" valueReference="294" description="closing winch 1 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[2].stalled" valueReference="295" description="closing winch 2 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[3].stalled" valueReference="296" description="closing winch 3 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[4].stalled" valueReference="297" description="closing winch 4 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[5].stalled" valueReference="298" description="closing winch 5 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[6].stalled" valueReference="299" description="closing winch 6 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[7].stalled" valueReference="300" description="closing winch 7 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="winch[8].stalled" valueReference="301" description="closing winch 8 stopped reeling in during the last step: the thread at its drum pulled at its max_tension_n" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
