<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tethernet_gnc" guid="{8078f2f8-0e25-ce07-f430-a1f07a420e06}" description="The paper&apos;s de-orbit GNC (Benvenuto, Lavagna &amp; Salvi 2016, section 4.1) as an FMI 2.0 Co-Simulation FMU for the tethernet plant: attitude PD in absolute and relative modes, PWM RCS position PD, event-driven burn and post-burn recovery" version="0.1.0" generationTool="tethernet-gnc 0.1.0 (examples/gnc)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="tethernet_gnc" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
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
  <LogCategories>
    <Category name="logStatusError" description="errors: the function, the variable, the expected and the actual value"/>
    <Category name="logStatusWarning" description="warnings (e.g. an input without effect in this scene)"/>
    <Category name="logEvents" description="mode changes: initialization, scene built, reset, FMU state restored"/>
    <Category name="logSolver" description="per step: integrator, force evaluations, steps taken"/>
    <Category name="logAll" description="every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="100" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="gnc.period" valueReference="1" description="controller sample period; commands are held between samples" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="burn.start" valueReference="2" description="earliest ignition (assumption: a minute of stabilisation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="burn.duration" valueReference="3" description="burn length (Table 2: 1300 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="burn.thrust" valueReference="4" description="main thrust during the burn (Table 2: 2 x 400 N)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="800"/>
    </ScalarVariable>
    <ScalarVariable name="burn.ignite_error" valueReference="5" description="largest pointing error at ignition (assumption: 5 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.087266"/>
    </ScalarVariable>
    <ScalarVariable name="attitude.kp" valueReference="6" description="attitude proportional gain per radian of pointing error (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="attitude.kd" valueReference="7" description="attitude rate gain per rad/s of body rate off the orbit rate (the targets turn with the orbit; assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="600"/>
    </ScalarVariable>
    <ScalarVariable name="attitude.torque_max" valueReference="8" description="largest control torque, norm (assumption: reaction wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="range.target" valueReference="9" description="distance held between the centres of mass (deorbit: 100 m of tether and two 1.5 m half-sides)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="103"/>
    </ScalarVariable>
    <ScalarVariable name="range.kp" valueReference="10" description="range proportional gain (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="range.kd" valueReference="11" description="relative velocity gain (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.force_max" valueReference="12" description="RCS thrust per axis (paper section 4.1: 25 N)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.min_impulse" valueReference="13" description="RCS minimum impulse bit (assumption); the period times rcs.force_max must reach it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="slack.tension" valueReference="14" description="below this tether tension the tether counts as slack (gnc.slack)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="recovery" valueReference="15" description="after the burn the RCS holds the range so the bodies do not meet" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.thrust_axis_body[1]" valueReference="16" description="main thrust direction, chaser body x (deorbit preset: -y)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.thrust_axis_body[2]" valueReference="17" description="main thrust direction, chaser body y" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.thrust_axis_body[3]" valueReference="18" description="main thrust direction, chaser body z" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="panel.steering" valueReference="19" description="solar-panel steering: roll about the thrust axis to bring the panel normal nearest the Sun (paper section 4.1)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="panel.normal_body[1]" valueReference="20" description="solar-panel normal, chaser body x (across the thrust axis; assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="panel.normal_body[2]" valueReference="21" description="solar-panel normal, chaser body y" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="panel.normal_body[3]" valueReference="22" description="solar-panel normal, chaser body z" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.x" valueReference="100" description="chaser attitude quaternion ECI to body, x" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.y" valueReference="101" description="chaser attitude quaternion ECI to body, y" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.z" valueReference="102" description="chaser attitude quaternion ECI to body, z" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.q.w" valueReference="103" description="chaser attitude quaternion ECI to body, w (scalar)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.omega_body[1]" valueReference="104" description="chaser angular velocity, body x" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.omega_body[2]" valueReference="105" description="chaser angular velocity, body y" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.omega_body[3]" valueReference="106" description="chaser angular velocity, body z" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.r_eci[1]" valueReference="107" description="chaser position, ECI x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.r_eci[2]" valueReference="108" description="chaser position, ECI y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.r_eci[3]" valueReference="109" description="chaser position, ECI z" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.v_eci[1]" valueReference="110" description="chaser velocity, ECI x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.v_eci[2]" valueReference="111" description="chaser velocity, ECI y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="chaser.v_eci[3]" valueReference="112" description="chaser velocity, ECI z" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rel.r_lvlh[1]" valueReference="113" description="target position relative to the chaser, chaser LVLH x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rel.r_lvlh[2]" valueReference="114" description="target position relative to the chaser, chaser LVLH y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rel.r_lvlh[3]" valueReference="115" description="target position relative to the chaser, chaser LVLH z" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rel.v_lvlh[1]" valueReference="116" description="target velocity relative to the chaser in the rotating LVLH, x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rel.v_lvlh[2]" valueReference="117" description="target velocity relative to the chaser in the rotating LVLH, y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rel.v_lvlh[3]" valueReference="118" description="target velocity relative to the chaser in the rotating LVLH, z" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tether.tension" valueReference="119" description="tether tension at the chaser" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sun.direction_eci[1]" valueReference="120" description="unit vector from the chaser toward the Sun, ECI x (zero: no steering)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sun.direction_eci[2]" valueReference="121" description="unit vector from the chaser toward the Sun, ECI y" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sun.direction_eci[3]" valueReference="122" description="unit vector from the chaser toward the Sun, ECI z" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="200" description="main thrust command along the chaser thrust axis" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.force[1]" valueReference="201" description="RCS force command, chaser body x (0 or +-rcs.force_max)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.force[2]" valueReference="202" description="RCS force command, chaser body y" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rcs.force[3]" valueReference="203" description="RCS force command, chaser body z" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque[1]" valueReference="204" description="attitude control torque command, chaser body x" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque[2]" valueReference="205" description="attitude control torque command, chaser body y" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque[3]" valueReference="206" description="attitude control torque command, chaser body z" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gnc.mode" valueReference="207" description="phase: 1 stabilise, 2 burn, 3 recovery" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="gnc.pointing_error" valueReference="208" description="angle of the thrust axis from its target direction (anti-velocity in the burn, away from the target otherwise)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="gnc.thrust_loss" valueReference="209" description="thrust lost to the misalignment with the anti-velocity, T (1 - cos angle)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gnc.slack" valueReference="210" description="the tether tension is below slack.tension" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="gnc.rcs_duty" valueReference="211" description="share of axis-samples with an RCS pulse since t = 0" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="gnc.sun_incidence" valueReference="212" description="angle between the solar-panel normal and the Sun (0: facing it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
