<?xml version="1.0" encoding="utf-8"?>
<!-- written by examples/deorbit_cosim.py (write-osp): the plant and the GNC coupled by name -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.1</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="plant" source="../../target/fmu/tethernet.fmu">
      <InitialValues>
        <InitialValue variable="scene"><String value="deorbit"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="gnc" source="../../target/fmu/tethernet_gnc.fmu">
      <InitialValues>
        <InitialValue variable="burn.start"><Real value="60.0"/></InitialValue>
        <InitialValue variable="burn.duration"><Real value="1300.0"/></InitialValue>
        <InitialValue variable="recovery"><Boolean value="true"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.q.x"/>
      <Variable simulator="gnc" name="chaser.q.x"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.q.y"/>
      <Variable simulator="gnc" name="chaser.q.y"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.q.z"/>
      <Variable simulator="gnc" name="chaser.q.z"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.q.w"/>
      <Variable simulator="gnc" name="chaser.q.w"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.omega_body[1]"/>
      <Variable simulator="gnc" name="chaser.omega_body[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.omega_body[2]"/>
      <Variable simulator="gnc" name="chaser.omega_body[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.omega_body[3]"/>
      <Variable simulator="gnc" name="chaser.omega_body[3]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.r_eci[1]"/>
      <Variable simulator="gnc" name="chaser.r_eci[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.r_eci[2]"/>
      <Variable simulator="gnc" name="chaser.r_eci[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.r_eci[3]"/>
      <Variable simulator="gnc" name="chaser.r_eci[3]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.v_eci[1]"/>
      <Variable simulator="gnc" name="chaser.v_eci[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.v_eci[2]"/>
      <Variable simulator="gnc" name="chaser.v_eci[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="chaser.v_eci[3]"/>
      <Variable simulator="gnc" name="chaser.v_eci[3]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rel.r_lvlh[1]"/>
      <Variable simulator="gnc" name="rel.r_lvlh[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rel.r_lvlh[2]"/>
      <Variable simulator="gnc" name="rel.r_lvlh[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rel.r_lvlh[3]"/>
      <Variable simulator="gnc" name="rel.r_lvlh[3]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rel.v_lvlh[1]"/>
      <Variable simulator="gnc" name="rel.v_lvlh[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rel.v_lvlh[2]"/>
      <Variable simulator="gnc" name="rel.v_lvlh[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rel.v_lvlh[3]"/>
      <Variable simulator="gnc" name="rel.v_lvlh[3]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="tether.tension"/>
      <Variable simulator="gnc" name="tether.tension"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="sun.direction_eci[1]"/>
      <Variable simulator="gnc" name="sun.direction_eci[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="sun.direction_eci[2]"/>
      <Variable simulator="gnc" name="sun.direction_eci[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="sun.direction_eci[3]"/>
      <Variable simulator="gnc" name="sun.direction_eci[3]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="thrust"/>
      <Variable simulator="gnc" name="thrust"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rcs.force[1]"/>
      <Variable simulator="gnc" name="rcs.force[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rcs.force[2]"/>
      <Variable simulator="gnc" name="rcs.force[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="rcs.force[3]"/>
      <Variable simulator="gnc" name="rcs.force[3]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="control.torque[1]"/>
      <Variable simulator="gnc" name="control.torque[1]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="control.torque[2]"/>
      <Variable simulator="gnc" name="control.torque[2]"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="control.torque[3]"/>
      <Variable simulator="gnc" name="control.torque[3]"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
