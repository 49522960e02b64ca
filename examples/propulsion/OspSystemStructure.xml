<?xml version="1.0" encoding="UTF-8"?>
<!--
  The propulsion chain for libcosim (Open Simulation Platform): engine -> gearbox -> propeller -> hull.
  The FMUs sit next to this file (written by `edgt package` with its partners option, this file copied beside them; build/propulsion does both), with the
  *_OspModelDescription.xml files whose ports the VariableGroupConnections below join:
    engine.shaft (torque out, speed in)          <-> gearbox.input_shaft (input_torque in, input_speed_mean out)
    gearbox.output_shaft (load_torque in, output_speed_mean out) <-> propeller.shaft (torque out, shaft_speed in)
    propeller.thrust (hull_thrust out, ship_speed in) <-> hull.propulsion (thrust in, ship_speed out)
  The gearbox runs free (speed_mode = 1) and carries the shaft-line inertias (engine and flywheel on
  the input, propeller with entrained water and shafting on the output), so every partner is algebraic
  or first-order and the explicit coupling is stable at the 1 ms communication step.
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.001</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="engine" source="Engine.fmu"/>
        <Simulator name="gearbox" source="EncasedDifferentialGearbox.fmu">
            <InitialValues>
                <InitialValue variable="speed_mode">
                    <Integer value="1"/>
                </InitialValue>
                <InitialValue variable="input_inertia">
                    <Real value="20"/>
                </InitialValue>
                <InitialValue variable="output_inertia">
                    <Real value="400"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="propeller" source="Propeller.fmu"/>
        <Simulator name="hull" source="Hull.fmu"/>
    </Simulators>
    <Connections>
        <VariableGroupConnection>
            <VariableGroup simulator="engine" name="shaft"/>
            <VariableGroup simulator="gearbox" name="input_shaft"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="gearbox" name="output_shaft"/>
            <VariableGroup simulator="propeller" name="shaft"/>
        </VariableGroupConnection>
        <VariableGroupConnection>
            <VariableGroup simulator="propeller" name="thrust"/>
            <VariableGroup simulator="hull" name="propulsion"/>
        </VariableGroupConnection>
    </Connections>
</OspSystemStructure>
