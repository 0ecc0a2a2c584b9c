<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of heavy_haul_train (src/variables.rs) for one formation; do not edit by hand -->
<fmiModelDescription fmiVersion="2.0" modelName="HeavyHaulBrake" guid="{453b3002-c470-a8de-8279-7185fe7f2eed}" description="The air brake alone (brake pipe, 120 valves, locomotive brake valves, radio, EOT) of: Combined 2x10^4 t train: HXD1 + 105 C80 (loaded) + HXD1 + 105 C80 (loaded)" version="0.1.0" license="MIT" generationTool="heavy_haul_train 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HeavyHaulBrake" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
      <DisplayUnit name="MN" factor="0.000001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/mm" factor="0.000001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="‰" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes: initialization, steps that end the simulation, resets, restored states"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error (refused calls and values)"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal (internal faults)"/>
    <Category name="logCalls" description="Every FMI function call with its main arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="air.regulated_pressure" valueReference="0" description="Air brake: regulated brake-pipe pressure (gauge) the train is charged to and the brake valves recharge to" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="kPa" min="300000" max="800000" start="600000"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="air.radio_delay" valueReference="1" description="Air brake: delay of the radio from the lead&apos;s handle to the remote locomotives acting on it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="air.radio_lost" valueReference="2" description="Air brake fault: the remote locomotives never receive the lead&apos;s commands (they act only on their own handle and on an emergency they sense in the brake pipe)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="air.eot_delay" valueReference="3" description="Air brake: delay from the EOT vent command brake.eot_vent to the vent opening" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="air.switch_pressure" valueReference="4" description="Air brake: middle of the BC pressures at which the wagons&apos; 120 valves switch from the fast to the slow (choked) rise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="kPa" min="80000" max="200000" start="135000"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="air.switch_scatter" valueReference="5" description="Air brake: half-width of the valve-to-valve scatter of the switch pressure (uniform, reproducible from air.scatter_seed; 0: every valve switches at air.switch_pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="kPa" min="0" max="50000" start="15000"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="air.scatter_seed" valueReference="6" description="Air brake: seed of the switch pressures&apos; scatter" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="20170120"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="loco[1].brake_handle" valueReference="7" description="Brake handle of locomotive 1 (vehicle 1): 1 = release, 2 = running, 3 = service (reduction loco[1].service_reduction), 4 = emergency (the start value); a change acts at the next step, and goes by radio to the remotes after air.radio_delay" causality="input" variability="discrete">
      <Integer min="1" max="4" start="4"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="loco[1].service_reduction" valueReference="8" description="Brake-pipe reduction of locomotive 1&apos;s service position (acts while loco[1].brake_handle = 3)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="kPa" min="50000" max="170000" start="50000"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="loco[2].brake_handle" valueReference="9" description="Brake handle of locomotive 2 (vehicle 107): 0 = follow the lead by radio (the start value), 1 = release, 2 = running, 3 = service (reduction loco[2].service_reduction), 4 = emergency; a change acts at the next step; a later radio command from the lead overrides it" causality="input" variability="discrete">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="loco[2].service_reduction" valueReference="10" description="Brake-pipe reduction of locomotive 2&apos;s service position (acts while loco[2].brake_handle = 3)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="kPa" min="50000" max="170000" start="50000"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="brake.eot_vent" valueReference="11" description="Command to the end-of-train device to vent the brake pipe at the rear (opens after air.eot_delay)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="vehicle[1].air.bp" valueReference="12" description="Air brake: vehicle 1&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="vehicle[1].air.ar" valueReference="13" description="Air brake: vehicle 1&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="vehicle[1].air.bc" valueReference="14" description="Air brake: vehicle 1&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="vehicle[1].air.bc_step_mean" valueReference="15" description="Air brake: vehicle 1&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="vehicle[1].air.application_time" valueReference="16" description="Air brake: vehicle 1&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="vehicle[2].air.bp" valueReference="17" description="Air brake: vehicle 2&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="vehicle[2].air.ar" valueReference="18" description="Air brake: vehicle 2&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vehicle[2].air.bc" valueReference="19" description="Air brake: vehicle 2&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="vehicle[2].air.bc_step_mean" valueReference="20" description="Air brake: vehicle 2&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="vehicle[2].air.application_time" valueReference="21" description="Air brake: vehicle 2&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="vehicle[3].air.bp" valueReference="22" description="Air brake: vehicle 3&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="vehicle[3].air.ar" valueReference="23" description="Air brake: vehicle 3&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="vehicle[3].air.bc" valueReference="24" description="Air brake: vehicle 3&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="vehicle[3].air.bc_step_mean" valueReference="25" description="Air brake: vehicle 3&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="vehicle[3].air.application_time" valueReference="26" description="Air brake: vehicle 3&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="vehicle[4].air.bp" valueReference="27" description="Air brake: vehicle 4&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="vehicle[4].air.ar" valueReference="28" description="Air brake: vehicle 4&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="vehicle[4].air.bc" valueReference="29" description="Air brake: vehicle 4&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="vehicle[4].air.bc_step_mean" valueReference="30" description="Air brake: vehicle 4&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="vehicle[4].air.application_time" valueReference="31" description="Air brake: vehicle 4&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vehicle[5].air.bp" valueReference="32" description="Air brake: vehicle 5&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="vehicle[5].air.ar" valueReference="33" description="Air brake: vehicle 5&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vehicle[5].air.bc" valueReference="34" description="Air brake: vehicle 5&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="vehicle[5].air.bc_step_mean" valueReference="35" description="Air brake: vehicle 5&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="vehicle[5].air.application_time" valueReference="36" description="Air brake: vehicle 5&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="vehicle[6].air.bp" valueReference="37" description="Air brake: vehicle 6&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="vehicle[6].air.ar" valueReference="38" description="Air brake: vehicle 6&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="vehicle[6].air.bc" valueReference="39" description="Air brake: vehicle 6&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="vehicle[6].air.bc_step_mean" valueReference="40" description="Air brake: vehicle 6&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vehicle[6].air.application_time" valueReference="41" description="Air brake: vehicle 6&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vehicle[7].air.bp" valueReference="42" description="Air brake: vehicle 7&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="vehicle[7].air.ar" valueReference="43" description="Air brake: vehicle 7&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="vehicle[7].air.bc" valueReference="44" description="Air brake: vehicle 7&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="vehicle[7].air.bc_step_mean" valueReference="45" description="Air brake: vehicle 7&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vehicle[7].air.application_time" valueReference="46" description="Air brake: vehicle 7&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vehicle[8].air.bp" valueReference="47" description="Air brake: vehicle 8&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="vehicle[8].air.ar" valueReference="48" description="Air brake: vehicle 8&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vehicle[8].air.bc" valueReference="49" description="Air brake: vehicle 8&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="vehicle[8].air.bc_step_mean" valueReference="50" description="Air brake: vehicle 8&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="vehicle[8].air.application_time" valueReference="51" description="Air brake: vehicle 8&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="vehicle[9].air.bp" valueReference="52" description="Air brake: vehicle 9&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="vehicle[9].air.ar" valueReference="53" description="Air brake: vehicle 9&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="vehicle[9].air.bc" valueReference="54" description="Air brake: vehicle 9&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="vehicle[9].air.bc_step_mean" valueReference="55" description="Air brake: vehicle 9&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="vehicle[9].air.application_time" valueReference="56" description="Air brake: vehicle 9&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="vehicle[10].air.bp" valueReference="57" description="Air brake: vehicle 10&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="vehicle[10].air.ar" valueReference="58" description="Air brake: vehicle 10&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="vehicle[10].air.bc" valueReference="59" description="Air brake: vehicle 10&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="vehicle[10].air.bc_step_mean" valueReference="60" description="Air brake: vehicle 10&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="vehicle[10].air.application_time" valueReference="61" description="Air brake: vehicle 10&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="vehicle[11].air.bp" valueReference="62" description="Air brake: vehicle 11&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="vehicle[11].air.ar" valueReference="63" description="Air brake: vehicle 11&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="vehicle[11].air.bc" valueReference="64" description="Air brake: vehicle 11&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="vehicle[11].air.bc_step_mean" valueReference="65" description="Air brake: vehicle 11&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="vehicle[11].air.application_time" valueReference="66" description="Air brake: vehicle 11&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="vehicle[12].air.bp" valueReference="67" description="Air brake: vehicle 12&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="vehicle[12].air.ar" valueReference="68" description="Air brake: vehicle 12&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="vehicle[12].air.bc" valueReference="69" description="Air brake: vehicle 12&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="vehicle[12].air.bc_step_mean" valueReference="70" description="Air brake: vehicle 12&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="vehicle[12].air.application_time" valueReference="71" description="Air brake: vehicle 12&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="vehicle[13].air.bp" valueReference="72" description="Air brake: vehicle 13&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="vehicle[13].air.ar" valueReference="73" description="Air brake: vehicle 13&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="vehicle[13].air.bc" valueReference="74" description="Air brake: vehicle 13&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="vehicle[13].air.bc_step_mean" valueReference="75" description="Air brake: vehicle 13&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="vehicle[13].air.application_time" valueReference="76" description="Air brake: vehicle 13&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="vehicle[14].air.bp" valueReference="77" description="Air brake: vehicle 14&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="vehicle[14].air.ar" valueReference="78" description="Air brake: vehicle 14&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="vehicle[14].air.bc" valueReference="79" description="Air brake: vehicle 14&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="vehicle[14].air.bc_step_mean" valueReference="80" description="Air brake: vehicle 14&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="vehicle[14].air.application_time" valueReference="81" description="Air brake: vehicle 14&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="vehicle[15].air.bp" valueReference="82" description="Air brake: vehicle 15&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="vehicle[15].air.ar" valueReference="83" description="Air brake: vehicle 15&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="vehicle[15].air.bc" valueReference="84" description="Air brake: vehicle 15&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="vehicle[15].air.bc_step_mean" valueReference="85" description="Air brake: vehicle 15&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="vehicle[15].air.application_time" valueReference="86" description="Air brake: vehicle 15&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="vehicle[16].air.bp" valueReference="87" description="Air brake: vehicle 16&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="vehicle[16].air.ar" valueReference="88" description="Air brake: vehicle 16&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="vehicle[16].air.bc" valueReference="89" description="Air brake: vehicle 16&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="vehicle[16].air.bc_step_mean" valueReference="90" description="Air brake: vehicle 16&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="vehicle[16].air.application_time" valueReference="91" description="Air brake: vehicle 16&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="vehicle[17].air.bp" valueReference="92" description="Air brake: vehicle 17&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="vehicle[17].air.ar" valueReference="93" description="Air brake: vehicle 17&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="vehicle[17].air.bc" valueReference="94" description="Air brake: vehicle 17&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="vehicle[17].air.bc_step_mean" valueReference="95" description="Air brake: vehicle 17&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="vehicle[17].air.application_time" valueReference="96" description="Air brake: vehicle 17&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="vehicle[18].air.bp" valueReference="97" description="Air brake: vehicle 18&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="vehicle[18].air.ar" valueReference="98" description="Air brake: vehicle 18&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="vehicle[18].air.bc" valueReference="99" description="Air brake: vehicle 18&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="vehicle[18].air.bc_step_mean" valueReference="100" description="Air brake: vehicle 18&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="vehicle[18].air.application_time" valueReference="101" description="Air brake: vehicle 18&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="vehicle[19].air.bp" valueReference="102" description="Air brake: vehicle 19&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="vehicle[19].air.ar" valueReference="103" description="Air brake: vehicle 19&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="vehicle[19].air.bc" valueReference="104" description="Air brake: vehicle 19&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="vehicle[19].air.bc_step_mean" valueReference="105" description="Air brake: vehicle 19&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="vehicle[19].air.application_time" valueReference="106" description="Air brake: vehicle 19&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="vehicle[20].air.bp" valueReference="107" description="Air brake: vehicle 20&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="vehicle[20].air.ar" valueReference="108" description="Air brake: vehicle 20&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="vehicle[20].air.bc" valueReference="109" description="Air brake: vehicle 20&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="vehicle[20].air.bc_step_mean" valueReference="110" description="Air brake: vehicle 20&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="vehicle[20].air.application_time" valueReference="111" description="Air brake: vehicle 20&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="vehicle[21].air.bp" valueReference="112" description="Air brake: vehicle 21&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="vehicle[21].air.ar" valueReference="113" description="Air brake: vehicle 21&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="vehicle[21].air.bc" valueReference="114" description="Air brake: vehicle 21&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="vehicle[21].air.bc_step_mean" valueReference="115" description="Air brake: vehicle 21&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="vehicle[21].air.application_time" valueReference="116" description="Air brake: vehicle 21&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="vehicle[22].air.bp" valueReference="117" description="Air brake: vehicle 22&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="vehicle[22].air.ar" valueReference="118" description="Air brake: vehicle 22&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="vehicle[22].air.bc" valueReference="119" description="Air brake: vehicle 22&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="vehicle[22].air.bc_step_mean" valueReference="120" description="Air brake: vehicle 22&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="vehicle[22].air.application_time" valueReference="121" description="Air brake: vehicle 22&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="vehicle[23].air.bp" valueReference="122" description="Air brake: vehicle 23&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="vehicle[23].air.ar" valueReference="123" description="Air brake: vehicle 23&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="vehicle[23].air.bc" valueReference="124" description="Air brake: vehicle 23&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="vehicle[23].air.bc_step_mean" valueReference="125" description="Air brake: vehicle 23&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="vehicle[23].air.application_time" valueReference="126" description="Air brake: vehicle 23&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="vehicle[24].air.bp" valueReference="127" description="Air brake: vehicle 24&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="vehicle[24].air.ar" valueReference="128" description="Air brake: vehicle 24&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="vehicle[24].air.bc" valueReference="129" description="Air brake: vehicle 24&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="vehicle[24].air.bc_step_mean" valueReference="130" description="Air brake: vehicle 24&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="vehicle[24].air.application_time" valueReference="131" description="Air brake: vehicle 24&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="vehicle[25].air.bp" valueReference="132" description="Air brake: vehicle 25&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="vehicle[25].air.ar" valueReference="133" description="Air brake: vehicle 25&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="vehicle[25].air.bc" valueReference="134" description="Air brake: vehicle 25&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="vehicle[25].air.bc_step_mean" valueReference="135" description="Air brake: vehicle 25&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="vehicle[25].air.application_time" valueReference="136" description="Air brake: vehicle 25&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="vehicle[26].air.bp" valueReference="137" description="Air brake: vehicle 26&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="vehicle[26].air.ar" valueReference="138" description="Air brake: vehicle 26&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="vehicle[26].air.bc" valueReference="139" description="Air brake: vehicle 26&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="vehicle[26].air.bc_step_mean" valueReference="140" description="Air brake: vehicle 26&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="vehicle[26].air.application_time" valueReference="141" description="Air brake: vehicle 26&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="vehicle[27].air.bp" valueReference="142" description="Air brake: vehicle 27&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="vehicle[27].air.ar" valueReference="143" description="Air brake: vehicle 27&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="vehicle[27].air.bc" valueReference="144" description="Air brake: vehicle 27&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="vehicle[27].air.bc_step_mean" valueReference="145" description="Air brake: vehicle 27&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="vehicle[27].air.application_time" valueReference="146" description="Air brake: vehicle 27&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="vehicle[28].air.bp" valueReference="147" description="Air brake: vehicle 28&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="vehicle[28].air.ar" valueReference="148" description="Air brake: vehicle 28&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="vehicle[28].air.bc" valueReference="149" description="Air brake: vehicle 28&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="vehicle[28].air.bc_step_mean" valueReference="150" description="Air brake: vehicle 28&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="vehicle[28].air.application_time" valueReference="151" description="Air brake: vehicle 28&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="vehicle[29].air.bp" valueReference="152" description="Air brake: vehicle 29&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="vehicle[29].air.ar" valueReference="153" description="Air brake: vehicle 29&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="vehicle[29].air.bc" valueReference="154" description="Air brake: vehicle 29&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="vehicle[29].air.bc_step_mean" valueReference="155" description="Air brake: vehicle 29&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="vehicle[29].air.application_time" valueReference="156" description="Air brake: vehicle 29&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="vehicle[30].air.bp" valueReference="157" description="Air brake: vehicle 30&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="vehicle[30].air.ar" valueReference="158" description="Air brake: vehicle 30&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="vehicle[30].air.bc" valueReference="159" description="Air brake: vehicle 30&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="vehicle[30].air.bc_step_mean" valueReference="160" description="Air brake: vehicle 30&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="vehicle[30].air.application_time" valueReference="161" description="Air brake: vehicle 30&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="vehicle[31].air.bp" valueReference="162" description="Air brake: vehicle 31&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="vehicle[31].air.ar" valueReference="163" description="Air brake: vehicle 31&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="vehicle[31].air.bc" valueReference="164" description="Air brake: vehicle 31&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="vehicle[31].air.bc_step_mean" valueReference="165" description="Air brake: vehicle 31&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="vehicle[31].air.application_time" valueReference="166" description="Air brake: vehicle 31&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="vehicle[32].air.bp" valueReference="167" description="Air brake: vehicle 32&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="vehicle[32].air.ar" valueReference="168" description="Air brake: vehicle 32&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="vehicle[32].air.bc" valueReference="169" description="Air brake: vehicle 32&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="vehicle[32].air.bc_step_mean" valueReference="170" description="Air brake: vehicle 32&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="vehicle[32].air.application_time" valueReference="171" description="Air brake: vehicle 32&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="vehicle[33].air.bp" valueReference="172" description="Air brake: vehicle 33&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="vehicle[33].air.ar" valueReference="173" description="Air brake: vehicle 33&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="vehicle[33].air.bc" valueReference="174" description="Air brake: vehicle 33&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="vehicle[33].air.bc_step_mean" valueReference="175" description="Air brake: vehicle 33&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="vehicle[33].air.application_time" valueReference="176" description="Air brake: vehicle 33&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="vehicle[34].air.bp" valueReference="177" description="Air brake: vehicle 34&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="vehicle[34].air.ar" valueReference="178" description="Air brake: vehicle 34&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="vehicle[34].air.bc" valueReference="179" description="Air brake: vehicle 34&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="vehicle[34].air.bc_step_mean" valueReference="180" description="Air brake: vehicle 34&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="vehicle[34].air.application_time" valueReference="181" description="Air brake: vehicle 34&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="vehicle[35].air.bp" valueReference="182" description="Air brake: vehicle 35&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="vehicle[35].air.ar" valueReference="183" description="Air brake: vehicle 35&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="vehicle[35].air.bc" valueReference="184" description="Air brake: vehicle 35&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="vehicle[35].air.bc_step_mean" valueReference="185" description="Air brake: vehicle 35&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="vehicle[35].air.application_time" valueReference="186" description="Air brake: vehicle 35&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="vehicle[36].air.bp" valueReference="187" description="Air brake: vehicle 36&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="vehicle[36].air.ar" valueReference="188" description="Air brake: vehicle 36&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="vehicle[36].air.bc" valueReference="189" description="Air brake: vehicle 36&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="vehicle[36].air.bc_step_mean" valueReference="190" description="Air brake: vehicle 36&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="vehicle[36].air.application_time" valueReference="191" description="Air brake: vehicle 36&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="vehicle[37].air.bp" valueReference="192" description="Air brake: vehicle 37&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="vehicle[37].air.ar" valueReference="193" description="Air brake: vehicle 37&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="vehicle[37].air.bc" valueReference="194" description="Air brake: vehicle 37&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="vehicle[37].air.bc_step_mean" valueReference="195" description="Air brake: vehicle 37&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="vehicle[37].air.application_time" valueReference="196" description="Air brake: vehicle 37&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="vehicle[38].air.bp" valueReference="197" description="Air brake: vehicle 38&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="vehicle[38].air.ar" valueReference="198" description="Air brake: vehicle 38&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="vehicle[38].air.bc" valueReference="199" description="Air brake: vehicle 38&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="vehicle[38].air.bc_step_mean" valueReference="200" description="Air brake: vehicle 38&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="vehicle[38].air.application_time" valueReference="201" description="Air brake: vehicle 38&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="vehicle[39].air.bp" valueReference="202" description="Air brake: vehicle 39&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="vehicle[39].air.ar" valueReference="203" description="Air brake: vehicle 39&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="vehicle[39].air.bc" valueReference="204" description="Air brake: vehicle 39&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="vehicle[39].air.bc_step_mean" valueReference="205" description="Air brake: vehicle 39&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="vehicle[39].air.application_time" valueReference="206" description="Air brake: vehicle 39&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="vehicle[40].air.bp" valueReference="207" description="Air brake: vehicle 40&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="vehicle[40].air.ar" valueReference="208" description="Air brake: vehicle 40&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="vehicle[40].air.bc" valueReference="209" description="Air brake: vehicle 40&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="vehicle[40].air.bc_step_mean" valueReference="210" description="Air brake: vehicle 40&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="vehicle[40].air.application_time" valueReference="211" description="Air brake: vehicle 40&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="vehicle[41].air.bp" valueReference="212" description="Air brake: vehicle 41&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="vehicle[41].air.ar" valueReference="213" description="Air brake: vehicle 41&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="vehicle[41].air.bc" valueReference="214" description="Air brake: vehicle 41&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="vehicle[41].air.bc_step_mean" valueReference="215" description="Air brake: vehicle 41&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="vehicle[41].air.application_time" valueReference="216" description="Air brake: vehicle 41&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="vehicle[42].air.bp" valueReference="217" description="Air brake: vehicle 42&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="vehicle[42].air.ar" valueReference="218" description="Air brake: vehicle 42&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="vehicle[42].air.bc" valueReference="219" description="Air brake: vehicle 42&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="vehicle[42].air.bc_step_mean" valueReference="220" description="Air brake: vehicle 42&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="vehicle[42].air.application_time" valueReference="221" description="Air brake: vehicle 42&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="vehicle[43].air.bp" valueReference="222" description="Air brake: vehicle 43&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="vehicle[43].air.ar" valueReference="223" description="Air brake: vehicle 43&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="vehicle[43].air.bc" valueReference="224" description="Air brake: vehicle 43&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="vehicle[43].air.bc_step_mean" valueReference="225" description="Air brake: vehicle 43&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="vehicle[43].air.application_time" valueReference="226" description="Air brake: vehicle 43&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="vehicle[44].air.bp" valueReference="227" description="Air brake: vehicle 44&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="vehicle[44].air.ar" valueReference="228" description="Air brake: vehicle 44&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="vehicle[44].air.bc" valueReference="229" description="Air brake: vehicle 44&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="vehicle[44].air.bc_step_mean" valueReference="230" description="Air brake: vehicle 44&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="vehicle[44].air.application_time" valueReference="231" description="Air brake: vehicle 44&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="vehicle[45].air.bp" valueReference="232" description="Air brake: vehicle 45&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="vehicle[45].air.ar" valueReference="233" description="Air brake: vehicle 45&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="vehicle[45].air.bc" valueReference="234" description="Air brake: vehicle 45&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="vehicle[45].air.bc_step_mean" valueReference="235" description="Air brake: vehicle 45&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="vehicle[45].air.application_time" valueReference="236" description="Air brake: vehicle 45&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="vehicle[46].air.bp" valueReference="237" description="Air brake: vehicle 46&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="vehicle[46].air.ar" valueReference="238" description="Air brake: vehicle 46&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="vehicle[46].air.bc" valueReference="239" description="Air brake: vehicle 46&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="vehicle[46].air.bc_step_mean" valueReference="240" description="Air brake: vehicle 46&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="vehicle[46].air.application_time" valueReference="241" description="Air brake: vehicle 46&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="vehicle[47].air.bp" valueReference="242" description="Air brake: vehicle 47&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="vehicle[47].air.ar" valueReference="243" description="Air brake: vehicle 47&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="vehicle[47].air.bc" valueReference="244" description="Air brake: vehicle 47&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="vehicle[47].air.bc_step_mean" valueReference="245" description="Air brake: vehicle 47&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="vehicle[47].air.application_time" valueReference="246" description="Air brake: vehicle 47&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="vehicle[48].air.bp" valueReference="247" description="Air brake: vehicle 48&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="vehicle[48].air.ar" valueReference="248" description="Air brake: vehicle 48&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="vehicle[48].air.bc" valueReference="249" description="Air brake: vehicle 48&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="vehicle[48].air.bc_step_mean" valueReference="250" description="Air brake: vehicle 48&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="vehicle[48].air.application_time" valueReference="251" description="Air brake: vehicle 48&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="vehicle[49].air.bp" valueReference="252" description="Air brake: vehicle 49&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="vehicle[49].air.ar" valueReference="253" description="Air brake: vehicle 49&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="vehicle[49].air.bc" valueReference="254" description="Air brake: vehicle 49&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="vehicle[49].air.bc_step_mean" valueReference="255" description="Air brake: vehicle 49&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="vehicle[49].air.application_time" valueReference="256" description="Air brake: vehicle 49&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="vehicle[50].air.bp" valueReference="257" description="Air brake: vehicle 50&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="vehicle[50].air.ar" valueReference="258" description="Air brake: vehicle 50&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="vehicle[50].air.bc" valueReference="259" description="Air brake: vehicle 50&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="vehicle[50].air.bc_step_mean" valueReference="260" description="Air brake: vehicle 50&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="vehicle[50].air.application_time" valueReference="261" description="Air brake: vehicle 50&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="vehicle[51].air.bp" valueReference="262" description="Air brake: vehicle 51&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="vehicle[51].air.ar" valueReference="263" description="Air brake: vehicle 51&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="vehicle[51].air.bc" valueReference="264" description="Air brake: vehicle 51&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="vehicle[51].air.bc_step_mean" valueReference="265" description="Air brake: vehicle 51&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="vehicle[51].air.application_time" valueReference="266" description="Air brake: vehicle 51&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="vehicle[52].air.bp" valueReference="267" description="Air brake: vehicle 52&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="vehicle[52].air.ar" valueReference="268" description="Air brake: vehicle 52&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="vehicle[52].air.bc" valueReference="269" description="Air brake: vehicle 52&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="vehicle[52].air.bc_step_mean" valueReference="270" description="Air brake: vehicle 52&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="vehicle[52].air.application_time" valueReference="271" description="Air brake: vehicle 52&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="vehicle[53].air.bp" valueReference="272" description="Air brake: vehicle 53&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="vehicle[53].air.ar" valueReference="273" description="Air brake: vehicle 53&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="vehicle[53].air.bc" valueReference="274" description="Air brake: vehicle 53&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="vehicle[53].air.bc_step_mean" valueReference="275" description="Air brake: vehicle 53&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="vehicle[53].air.application_time" valueReference="276" description="Air brake: vehicle 53&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="vehicle[54].air.bp" valueReference="277" description="Air brake: vehicle 54&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="vehicle[54].air.ar" valueReference="278" description="Air brake: vehicle 54&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="vehicle[54].air.bc" valueReference="279" description="Air brake: vehicle 54&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="vehicle[54].air.bc_step_mean" valueReference="280" description="Air brake: vehicle 54&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="vehicle[54].air.application_time" valueReference="281" description="Air brake: vehicle 54&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="vehicle[55].air.bp" valueReference="282" description="Air brake: vehicle 55&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="vehicle[55].air.ar" valueReference="283" description="Air brake: vehicle 55&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="vehicle[55].air.bc" valueReference="284" description="Air brake: vehicle 55&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="vehicle[55].air.bc_step_mean" valueReference="285" description="Air brake: vehicle 55&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="vehicle[55].air.application_time" valueReference="286" description="Air brake: vehicle 55&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="vehicle[56].air.bp" valueReference="287" description="Air brake: vehicle 56&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="vehicle[56].air.ar" valueReference="288" description="Air brake: vehicle 56&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="vehicle[56].air.bc" valueReference="289" description="Air brake: vehicle 56&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="vehicle[56].air.bc_step_mean" valueReference="290" description="Air brake: vehicle 56&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="vehicle[56].air.application_time" valueReference="291" description="Air brake: vehicle 56&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="vehicle[57].air.bp" valueReference="292" description="Air brake: vehicle 57&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="vehicle[57].air.ar" valueReference="293" description="Air brake: vehicle 57&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="vehicle[57].air.bc" valueReference="294" description="Air brake: vehicle 57&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="vehicle[57].air.bc_step_mean" valueReference="295" description="Air brake: vehicle 57&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="vehicle[57].air.application_time" valueReference="296" description="Air brake: vehicle 57&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="vehicle[58].air.bp" valueReference="297" description="Air brake: vehicle 58&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="vehicle[58].air.ar" valueReference="298" description="Air brake: vehicle 58&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="vehicle[58].air.bc" valueReference="299" description="Air brake: vehicle 58&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="vehicle[58].air.bc_step_mean" valueReference="300" description="Air brake: vehicle 58&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="vehicle[58].air.application_time" valueReference="301" description="Air brake: vehicle 58&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="vehicle[59].air.bp" valueReference="302" description="Air brake: vehicle 59&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="vehicle[59].air.ar" valueReference="303" description="Air brake: vehicle 59&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="vehicle[59].air.bc" valueReference="304" description="Air brake: vehicle 59&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="vehicle[59].air.bc_step_mean" valueReference="305" description="Air brake: vehicle 59&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="vehicle[59].air.application_time" valueReference="306" description="Air brake: vehicle 59&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="vehicle[60].air.bp" valueReference="307" description="Air brake: vehicle 60&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="vehicle[60].air.ar" valueReference="308" description="Air brake: vehicle 60&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="vehicle[60].air.bc" valueReference="309" description="Air brake: vehicle 60&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="vehicle[60].air.bc_step_mean" valueReference="310" description="Air brake: vehicle 60&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="vehicle[60].air.application_time" valueReference="311" description="Air brake: vehicle 60&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="vehicle[61].air.bp" valueReference="312" description="Air brake: vehicle 61&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="vehicle[61].air.ar" valueReference="313" description="Air brake: vehicle 61&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="vehicle[61].air.bc" valueReference="314" description="Air brake: vehicle 61&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="vehicle[61].air.bc_step_mean" valueReference="315" description="Air brake: vehicle 61&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="vehicle[61].air.application_time" valueReference="316" description="Air brake: vehicle 61&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="vehicle[62].air.bp" valueReference="317" description="Air brake: vehicle 62&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="vehicle[62].air.ar" valueReference="318" description="Air brake: vehicle 62&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="vehicle[62].air.bc" valueReference="319" description="Air brake: vehicle 62&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="vehicle[62].air.bc_step_mean" valueReference="320" description="Air brake: vehicle 62&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="vehicle[62].air.application_time" valueReference="321" description="Air brake: vehicle 62&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="vehicle[63].air.bp" valueReference="322" description="Air brake: vehicle 63&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="vehicle[63].air.ar" valueReference="323" description="Air brake: vehicle 63&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="vehicle[63].air.bc" valueReference="324" description="Air brake: vehicle 63&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="vehicle[63].air.bc_step_mean" valueReference="325" description="Air brake: vehicle 63&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="vehicle[63].air.application_time" valueReference="326" description="Air brake: vehicle 63&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="vehicle[64].air.bp" valueReference="327" description="Air brake: vehicle 64&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="vehicle[64].air.ar" valueReference="328" description="Air brake: vehicle 64&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="vehicle[64].air.bc" valueReference="329" description="Air brake: vehicle 64&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="vehicle[64].air.bc_step_mean" valueReference="330" description="Air brake: vehicle 64&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="vehicle[64].air.application_time" valueReference="331" description="Air brake: vehicle 64&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="vehicle[65].air.bp" valueReference="332" description="Air brake: vehicle 65&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="vehicle[65].air.ar" valueReference="333" description="Air brake: vehicle 65&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="vehicle[65].air.bc" valueReference="334" description="Air brake: vehicle 65&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="vehicle[65].air.bc_step_mean" valueReference="335" description="Air brake: vehicle 65&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="vehicle[65].air.application_time" valueReference="336" description="Air brake: vehicle 65&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="vehicle[66].air.bp" valueReference="337" description="Air brake: vehicle 66&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="vehicle[66].air.ar" valueReference="338" description="Air brake: vehicle 66&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="vehicle[66].air.bc" valueReference="339" description="Air brake: vehicle 66&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="vehicle[66].air.bc_step_mean" valueReference="340" description="Air brake: vehicle 66&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="vehicle[66].air.application_time" valueReference="341" description="Air brake: vehicle 66&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="vehicle[67].air.bp" valueReference="342" description="Air brake: vehicle 67&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="vehicle[67].air.ar" valueReference="343" description="Air brake: vehicle 67&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="vehicle[67].air.bc" valueReference="344" description="Air brake: vehicle 67&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="vehicle[67].air.bc_step_mean" valueReference="345" description="Air brake: vehicle 67&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="vehicle[67].air.application_time" valueReference="346" description="Air brake: vehicle 67&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="vehicle[68].air.bp" valueReference="347" description="Air brake: vehicle 68&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="vehicle[68].air.ar" valueReference="348" description="Air brake: vehicle 68&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="vehicle[68].air.bc" valueReference="349" description="Air brake: vehicle 68&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="vehicle[68].air.bc_step_mean" valueReference="350" description="Air brake: vehicle 68&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="vehicle[68].air.application_time" valueReference="351" description="Air brake: vehicle 68&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="vehicle[69].air.bp" valueReference="352" description="Air brake: vehicle 69&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="vehicle[69].air.ar" valueReference="353" description="Air brake: vehicle 69&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="vehicle[69].air.bc" valueReference="354" description="Air brake: vehicle 69&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="vehicle[69].air.bc_step_mean" valueReference="355" description="Air brake: vehicle 69&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="vehicle[69].air.application_time" valueReference="356" description="Air brake: vehicle 69&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="vehicle[70].air.bp" valueReference="357" description="Air brake: vehicle 70&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="vehicle[70].air.ar" valueReference="358" description="Air brake: vehicle 70&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="vehicle[70].air.bc" valueReference="359" description="Air brake: vehicle 70&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="vehicle[70].air.bc_step_mean" valueReference="360" description="Air brake: vehicle 70&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="vehicle[70].air.application_time" valueReference="361" description="Air brake: vehicle 70&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="vehicle[71].air.bp" valueReference="362" description="Air brake: vehicle 71&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="vehicle[71].air.ar" valueReference="363" description="Air brake: vehicle 71&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="vehicle[71].air.bc" valueReference="364" description="Air brake: vehicle 71&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="vehicle[71].air.bc_step_mean" valueReference="365" description="Air brake: vehicle 71&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="vehicle[71].air.application_time" valueReference="366" description="Air brake: vehicle 71&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="vehicle[72].air.bp" valueReference="367" description="Air brake: vehicle 72&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="vehicle[72].air.ar" valueReference="368" description="Air brake: vehicle 72&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="vehicle[72].air.bc" valueReference="369" description="Air brake: vehicle 72&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="vehicle[72].air.bc_step_mean" valueReference="370" description="Air brake: vehicle 72&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="vehicle[72].air.application_time" valueReference="371" description="Air brake: vehicle 72&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="vehicle[73].air.bp" valueReference="372" description="Air brake: vehicle 73&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="vehicle[73].air.ar" valueReference="373" description="Air brake: vehicle 73&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="vehicle[73].air.bc" valueReference="374" description="Air brake: vehicle 73&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="vehicle[73].air.bc_step_mean" valueReference="375" description="Air brake: vehicle 73&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="vehicle[73].air.application_time" valueReference="376" description="Air brake: vehicle 73&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="vehicle[74].air.bp" valueReference="377" description="Air brake: vehicle 74&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="vehicle[74].air.ar" valueReference="378" description="Air brake: vehicle 74&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="vehicle[74].air.bc" valueReference="379" description="Air brake: vehicle 74&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="vehicle[74].air.bc_step_mean" valueReference="380" description="Air brake: vehicle 74&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="vehicle[74].air.application_time" valueReference="381" description="Air brake: vehicle 74&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="vehicle[75].air.bp" valueReference="382" description="Air brake: vehicle 75&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="vehicle[75].air.ar" valueReference="383" description="Air brake: vehicle 75&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="vehicle[75].air.bc" valueReference="384" description="Air brake: vehicle 75&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="vehicle[75].air.bc_step_mean" valueReference="385" description="Air brake: vehicle 75&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="vehicle[75].air.application_time" valueReference="386" description="Air brake: vehicle 75&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="vehicle[76].air.bp" valueReference="387" description="Air brake: vehicle 76&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="vehicle[76].air.ar" valueReference="388" description="Air brake: vehicle 76&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="vehicle[76].air.bc" valueReference="389" description="Air brake: vehicle 76&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="vehicle[76].air.bc_step_mean" valueReference="390" description="Air brake: vehicle 76&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="vehicle[76].air.application_time" valueReference="391" description="Air brake: vehicle 76&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="vehicle[77].air.bp" valueReference="392" description="Air brake: vehicle 77&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="vehicle[77].air.ar" valueReference="393" description="Air brake: vehicle 77&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="vehicle[77].air.bc" valueReference="394" description="Air brake: vehicle 77&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="vehicle[77].air.bc_step_mean" valueReference="395" description="Air brake: vehicle 77&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="vehicle[77].air.application_time" valueReference="396" description="Air brake: vehicle 77&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="vehicle[78].air.bp" valueReference="397" description="Air brake: vehicle 78&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="vehicle[78].air.ar" valueReference="398" description="Air brake: vehicle 78&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="vehicle[78].air.bc" valueReference="399" description="Air brake: vehicle 78&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="vehicle[78].air.bc_step_mean" valueReference="400" description="Air brake: vehicle 78&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="vehicle[78].air.application_time" valueReference="401" description="Air brake: vehicle 78&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="vehicle[79].air.bp" valueReference="402" description="Air brake: vehicle 79&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="vehicle[79].air.ar" valueReference="403" description="Air brake: vehicle 79&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="vehicle[79].air.bc" valueReference="404" description="Air brake: vehicle 79&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="vehicle[79].air.bc_step_mean" valueReference="405" description="Air brake: vehicle 79&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="vehicle[79].air.application_time" valueReference="406" description="Air brake: vehicle 79&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="vehicle[80].air.bp" valueReference="407" description="Air brake: vehicle 80&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="vehicle[80].air.ar" valueReference="408" description="Air brake: vehicle 80&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="vehicle[80].air.bc" valueReference="409" description="Air brake: vehicle 80&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="vehicle[80].air.bc_step_mean" valueReference="410" description="Air brake: vehicle 80&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="vehicle[80].air.application_time" valueReference="411" description="Air brake: vehicle 80&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="vehicle[81].air.bp" valueReference="412" description="Air brake: vehicle 81&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="vehicle[81].air.ar" valueReference="413" description="Air brake: vehicle 81&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="vehicle[81].air.bc" valueReference="414" description="Air brake: vehicle 81&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="vehicle[81].air.bc_step_mean" valueReference="415" description="Air brake: vehicle 81&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="vehicle[81].air.application_time" valueReference="416" description="Air brake: vehicle 81&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="vehicle[82].air.bp" valueReference="417" description="Air brake: vehicle 82&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="vehicle[82].air.ar" valueReference="418" description="Air brake: vehicle 82&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="vehicle[82].air.bc" valueReference="419" description="Air brake: vehicle 82&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="vehicle[82].air.bc_step_mean" valueReference="420" description="Air brake: vehicle 82&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="vehicle[82].air.application_time" valueReference="421" description="Air brake: vehicle 82&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="vehicle[83].air.bp" valueReference="422" description="Air brake: vehicle 83&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="vehicle[83].air.ar" valueReference="423" description="Air brake: vehicle 83&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="vehicle[83].air.bc" valueReference="424" description="Air brake: vehicle 83&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="vehicle[83].air.bc_step_mean" valueReference="425" description="Air brake: vehicle 83&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="vehicle[83].air.application_time" valueReference="426" description="Air brake: vehicle 83&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="vehicle[84].air.bp" valueReference="427" description="Air brake: vehicle 84&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="vehicle[84].air.ar" valueReference="428" description="Air brake: vehicle 84&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="vehicle[84].air.bc" valueReference="429" description="Air brake: vehicle 84&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="vehicle[84].air.bc_step_mean" valueReference="430" description="Air brake: vehicle 84&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="vehicle[84].air.application_time" valueReference="431" description="Air brake: vehicle 84&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="vehicle[85].air.bp" valueReference="432" description="Air brake: vehicle 85&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="vehicle[85].air.ar" valueReference="433" description="Air brake: vehicle 85&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="vehicle[85].air.bc" valueReference="434" description="Air brake: vehicle 85&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="vehicle[85].air.bc_step_mean" valueReference="435" description="Air brake: vehicle 85&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="vehicle[85].air.application_time" valueReference="436" description="Air brake: vehicle 85&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="vehicle[86].air.bp" valueReference="437" description="Air brake: vehicle 86&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="vehicle[86].air.ar" valueReference="438" description="Air brake: vehicle 86&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="vehicle[86].air.bc" valueReference="439" description="Air brake: vehicle 86&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="vehicle[86].air.bc_step_mean" valueReference="440" description="Air brake: vehicle 86&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="vehicle[86].air.application_time" valueReference="441" description="Air brake: vehicle 86&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="vehicle[87].air.bp" valueReference="442" description="Air brake: vehicle 87&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="vehicle[87].air.ar" valueReference="443" description="Air brake: vehicle 87&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="vehicle[87].air.bc" valueReference="444" description="Air brake: vehicle 87&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="vehicle[87].air.bc_step_mean" valueReference="445" description="Air brake: vehicle 87&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="vehicle[87].air.application_time" valueReference="446" description="Air brake: vehicle 87&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="vehicle[88].air.bp" valueReference="447" description="Air brake: vehicle 88&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="vehicle[88].air.ar" valueReference="448" description="Air brake: vehicle 88&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="vehicle[88].air.bc" valueReference="449" description="Air brake: vehicle 88&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="vehicle[88].air.bc_step_mean" valueReference="450" description="Air brake: vehicle 88&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="vehicle[88].air.application_time" valueReference="451" description="Air brake: vehicle 88&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="vehicle[89].air.bp" valueReference="452" description="Air brake: vehicle 89&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="vehicle[89].air.ar" valueReference="453" description="Air brake: vehicle 89&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="vehicle[89].air.bc" valueReference="454" description="Air brake: vehicle 89&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="vehicle[89].air.bc_step_mean" valueReference="455" description="Air brake: vehicle 89&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="vehicle[89].air.application_time" valueReference="456" description="Air brake: vehicle 89&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="vehicle[90].air.bp" valueReference="457" description="Air brake: vehicle 90&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="vehicle[90].air.ar" valueReference="458" description="Air brake: vehicle 90&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="vehicle[90].air.bc" valueReference="459" description="Air brake: vehicle 90&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="vehicle[90].air.bc_step_mean" valueReference="460" description="Air brake: vehicle 90&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="vehicle[90].air.application_time" valueReference="461" description="Air brake: vehicle 90&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="vehicle[91].air.bp" valueReference="462" description="Air brake: vehicle 91&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="vehicle[91].air.ar" valueReference="463" description="Air brake: vehicle 91&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="vehicle[91].air.bc" valueReference="464" description="Air brake: vehicle 91&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="vehicle[91].air.bc_step_mean" valueReference="465" description="Air brake: vehicle 91&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="vehicle[91].air.application_time" valueReference="466" description="Air brake: vehicle 91&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="vehicle[92].air.bp" valueReference="467" description="Air brake: vehicle 92&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="vehicle[92].air.ar" valueReference="468" description="Air brake: vehicle 92&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="vehicle[92].air.bc" valueReference="469" description="Air brake: vehicle 92&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="vehicle[92].air.bc_step_mean" valueReference="470" description="Air brake: vehicle 92&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="vehicle[92].air.application_time" valueReference="471" description="Air brake: vehicle 92&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="vehicle[93].air.bp" valueReference="472" description="Air brake: vehicle 93&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="vehicle[93].air.ar" valueReference="473" description="Air brake: vehicle 93&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="vehicle[93].air.bc" valueReference="474" description="Air brake: vehicle 93&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="vehicle[93].air.bc_step_mean" valueReference="475" description="Air brake: vehicle 93&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="vehicle[93].air.application_time" valueReference="476" description="Air brake: vehicle 93&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="vehicle[94].air.bp" valueReference="477" description="Air brake: vehicle 94&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="vehicle[94].air.ar" valueReference="478" description="Air brake: vehicle 94&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="vehicle[94].air.bc" valueReference="479" description="Air brake: vehicle 94&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="vehicle[94].air.bc_step_mean" valueReference="480" description="Air brake: vehicle 94&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="vehicle[94].air.application_time" valueReference="481" description="Air brake: vehicle 94&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="vehicle[95].air.bp" valueReference="482" description="Air brake: vehicle 95&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="vehicle[95].air.ar" valueReference="483" description="Air brake: vehicle 95&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="vehicle[95].air.bc" valueReference="484" description="Air brake: vehicle 95&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="vehicle[95].air.bc_step_mean" valueReference="485" description="Air brake: vehicle 95&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="vehicle[95].air.application_time" valueReference="486" description="Air brake: vehicle 95&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="vehicle[96].air.bp" valueReference="487" description="Air brake: vehicle 96&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="vehicle[96].air.ar" valueReference="488" description="Air brake: vehicle 96&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="vehicle[96].air.bc" valueReference="489" description="Air brake: vehicle 96&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="vehicle[96].air.bc_step_mean" valueReference="490" description="Air brake: vehicle 96&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="vehicle[96].air.application_time" valueReference="491" description="Air brake: vehicle 96&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="vehicle[97].air.bp" valueReference="492" description="Air brake: vehicle 97&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="vehicle[97].air.ar" valueReference="493" description="Air brake: vehicle 97&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="vehicle[97].air.bc" valueReference="494" description="Air brake: vehicle 97&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="vehicle[97].air.bc_step_mean" valueReference="495" description="Air brake: vehicle 97&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="vehicle[97].air.application_time" valueReference="496" description="Air brake: vehicle 97&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="vehicle[98].air.bp" valueReference="497" description="Air brake: vehicle 98&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="vehicle[98].air.ar" valueReference="498" description="Air brake: vehicle 98&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="vehicle[98].air.bc" valueReference="499" description="Air brake: vehicle 98&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="vehicle[98].air.bc_step_mean" valueReference="500" description="Air brake: vehicle 98&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="vehicle[98].air.application_time" valueReference="501" description="Air brake: vehicle 98&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="vehicle[99].air.bp" valueReference="502" description="Air brake: vehicle 99&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="vehicle[99].air.ar" valueReference="503" description="Air brake: vehicle 99&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="vehicle[99].air.bc" valueReference="504" description="Air brake: vehicle 99&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="vehicle[99].air.bc_step_mean" valueReference="505" description="Air brake: vehicle 99&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="vehicle[99].air.application_time" valueReference="506" description="Air brake: vehicle 99&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="vehicle[100].air.bp" valueReference="507" description="Air brake: vehicle 100&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="vehicle[100].air.ar" valueReference="508" description="Air brake: vehicle 100&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="vehicle[100].air.bc" valueReference="509" description="Air brake: vehicle 100&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="vehicle[100].air.bc_step_mean" valueReference="510" description="Air brake: vehicle 100&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="vehicle[100].air.application_time" valueReference="511" description="Air brake: vehicle 100&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="vehicle[101].air.bp" valueReference="512" description="Air brake: vehicle 101&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="vehicle[101].air.ar" valueReference="513" description="Air brake: vehicle 101&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="vehicle[101].air.bc" valueReference="514" description="Air brake: vehicle 101&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="vehicle[101].air.bc_step_mean" valueReference="515" description="Air brake: vehicle 101&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="vehicle[101].air.application_time" valueReference="516" description="Air brake: vehicle 101&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="vehicle[102].air.bp" valueReference="517" description="Air brake: vehicle 102&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="vehicle[102].air.ar" valueReference="518" description="Air brake: vehicle 102&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="vehicle[102].air.bc" valueReference="519" description="Air brake: vehicle 102&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="vehicle[102].air.bc_step_mean" valueReference="520" description="Air brake: vehicle 102&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="vehicle[102].air.application_time" valueReference="521" description="Air brake: vehicle 102&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="vehicle[103].air.bp" valueReference="522" description="Air brake: vehicle 103&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="vehicle[103].air.ar" valueReference="523" description="Air brake: vehicle 103&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="vehicle[103].air.bc" valueReference="524" description="Air brake: vehicle 103&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="vehicle[103].air.bc_step_mean" valueReference="525" description="Air brake: vehicle 103&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="vehicle[103].air.application_time" valueReference="526" description="Air brake: vehicle 103&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="vehicle[104].air.bp" valueReference="527" description="Air brake: vehicle 104&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="vehicle[104].air.ar" valueReference="528" description="Air brake: vehicle 104&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="vehicle[104].air.bc" valueReference="529" description="Air brake: vehicle 104&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="vehicle[104].air.bc_step_mean" valueReference="530" description="Air brake: vehicle 104&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="vehicle[104].air.application_time" valueReference="531" description="Air brake: vehicle 104&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="vehicle[105].air.bp" valueReference="532" description="Air brake: vehicle 105&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="vehicle[105].air.ar" valueReference="533" description="Air brake: vehicle 105&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="vehicle[105].air.bc" valueReference="534" description="Air brake: vehicle 105&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="vehicle[105].air.bc_step_mean" valueReference="535" description="Air brake: vehicle 105&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="vehicle[105].air.application_time" valueReference="536" description="Air brake: vehicle 105&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="vehicle[106].air.bp" valueReference="537" description="Air brake: vehicle 106&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="vehicle[106].air.ar" valueReference="538" description="Air brake: vehicle 106&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="vehicle[106].air.bc" valueReference="539" description="Air brake: vehicle 106&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="vehicle[106].air.bc_step_mean" valueReference="540" description="Air brake: vehicle 106&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="vehicle[106].air.application_time" valueReference="541" description="Air brake: vehicle 106&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="vehicle[107].air.bp" valueReference="542" description="Air brake: vehicle 107&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="vehicle[107].air.ar" valueReference="543" description="Air brake: vehicle 107&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="vehicle[107].air.bc" valueReference="544" description="Air brake: vehicle 107&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="vehicle[107].air.bc_step_mean" valueReference="545" description="Air brake: vehicle 107&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="vehicle[107].air.application_time" valueReference="546" description="Air brake: vehicle 107&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="vehicle[108].air.bp" valueReference="547" description="Air brake: vehicle 108&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="vehicle[108].air.ar" valueReference="548" description="Air brake: vehicle 108&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="vehicle[108].air.bc" valueReference="549" description="Air brake: vehicle 108&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="vehicle[108].air.bc_step_mean" valueReference="550" description="Air brake: vehicle 108&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="vehicle[108].air.application_time" valueReference="551" description="Air brake: vehicle 108&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="vehicle[109].air.bp" valueReference="552" description="Air brake: vehicle 109&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="vehicle[109].air.ar" valueReference="553" description="Air brake: vehicle 109&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="vehicle[109].air.bc" valueReference="554" description="Air brake: vehicle 109&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="vehicle[109].air.bc_step_mean" valueReference="555" description="Air brake: vehicle 109&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="vehicle[109].air.application_time" valueReference="556" description="Air brake: vehicle 109&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="vehicle[110].air.bp" valueReference="557" description="Air brake: vehicle 110&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="vehicle[110].air.ar" valueReference="558" description="Air brake: vehicle 110&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="vehicle[110].air.bc" valueReference="559" description="Air brake: vehicle 110&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="vehicle[110].air.bc_step_mean" valueReference="560" description="Air brake: vehicle 110&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="vehicle[110].air.application_time" valueReference="561" description="Air brake: vehicle 110&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="vehicle[111].air.bp" valueReference="562" description="Air brake: vehicle 111&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="vehicle[111].air.ar" valueReference="563" description="Air brake: vehicle 111&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="vehicle[111].air.bc" valueReference="564" description="Air brake: vehicle 111&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="vehicle[111].air.bc_step_mean" valueReference="565" description="Air brake: vehicle 111&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="vehicle[111].air.application_time" valueReference="566" description="Air brake: vehicle 111&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="vehicle[112].air.bp" valueReference="567" description="Air brake: vehicle 112&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="vehicle[112].air.ar" valueReference="568" description="Air brake: vehicle 112&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="vehicle[112].air.bc" valueReference="569" description="Air brake: vehicle 112&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="vehicle[112].air.bc_step_mean" valueReference="570" description="Air brake: vehicle 112&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="vehicle[112].air.application_time" valueReference="571" description="Air brake: vehicle 112&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="vehicle[113].air.bp" valueReference="572" description="Air brake: vehicle 113&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="vehicle[113].air.ar" valueReference="573" description="Air brake: vehicle 113&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="vehicle[113].air.bc" valueReference="574" description="Air brake: vehicle 113&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="vehicle[113].air.bc_step_mean" valueReference="575" description="Air brake: vehicle 113&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="vehicle[113].air.application_time" valueReference="576" description="Air brake: vehicle 113&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="vehicle[114].air.bp" valueReference="577" description="Air brake: vehicle 114&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="vehicle[114].air.ar" valueReference="578" description="Air brake: vehicle 114&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="vehicle[114].air.bc" valueReference="579" description="Air brake: vehicle 114&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="vehicle[114].air.bc_step_mean" valueReference="580" description="Air brake: vehicle 114&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="vehicle[114].air.application_time" valueReference="581" description="Air brake: vehicle 114&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="vehicle[115].air.bp" valueReference="582" description="Air brake: vehicle 115&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="vehicle[115].air.ar" valueReference="583" description="Air brake: vehicle 115&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="vehicle[115].air.bc" valueReference="584" description="Air brake: vehicle 115&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="vehicle[115].air.bc_step_mean" valueReference="585" description="Air brake: vehicle 115&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="vehicle[115].air.application_time" valueReference="586" description="Air brake: vehicle 115&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="vehicle[116].air.bp" valueReference="587" description="Air brake: vehicle 116&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="vehicle[116].air.ar" valueReference="588" description="Air brake: vehicle 116&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="vehicle[116].air.bc" valueReference="589" description="Air brake: vehicle 116&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="vehicle[116].air.bc_step_mean" valueReference="590" description="Air brake: vehicle 116&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="vehicle[116].air.application_time" valueReference="591" description="Air brake: vehicle 116&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="vehicle[117].air.bp" valueReference="592" description="Air brake: vehicle 117&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="vehicle[117].air.ar" valueReference="593" description="Air brake: vehicle 117&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="vehicle[117].air.bc" valueReference="594" description="Air brake: vehicle 117&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="vehicle[117].air.bc_step_mean" valueReference="595" description="Air brake: vehicle 117&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="vehicle[117].air.application_time" valueReference="596" description="Air brake: vehicle 117&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="vehicle[118].air.bp" valueReference="597" description="Air brake: vehicle 118&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="vehicle[118].air.ar" valueReference="598" description="Air brake: vehicle 118&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="vehicle[118].air.bc" valueReference="599" description="Air brake: vehicle 118&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="vehicle[118].air.bc_step_mean" valueReference="600" description="Air brake: vehicle 118&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="vehicle[118].air.application_time" valueReference="601" description="Air brake: vehicle 118&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="vehicle[119].air.bp" valueReference="602" description="Air brake: vehicle 119&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="vehicle[119].air.ar" valueReference="603" description="Air brake: vehicle 119&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="vehicle[119].air.bc" valueReference="604" description="Air brake: vehicle 119&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="vehicle[119].air.bc_step_mean" valueReference="605" description="Air brake: vehicle 119&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="vehicle[119].air.application_time" valueReference="606" description="Air brake: vehicle 119&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="vehicle[120].air.bp" valueReference="607" description="Air brake: vehicle 120&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="vehicle[120].air.ar" valueReference="608" description="Air brake: vehicle 120&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="vehicle[120].air.bc" valueReference="609" description="Air brake: vehicle 120&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="vehicle[120].air.bc_step_mean" valueReference="610" description="Air brake: vehicle 120&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="vehicle[120].air.application_time" valueReference="611" description="Air brake: vehicle 120&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="vehicle[121].air.bp" valueReference="612" description="Air brake: vehicle 121&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="vehicle[121].air.ar" valueReference="613" description="Air brake: vehicle 121&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="vehicle[121].air.bc" valueReference="614" description="Air brake: vehicle 121&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="vehicle[121].air.bc_step_mean" valueReference="615" description="Air brake: vehicle 121&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="vehicle[121].air.application_time" valueReference="616" description="Air brake: vehicle 121&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="vehicle[122].air.bp" valueReference="617" description="Air brake: vehicle 122&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="vehicle[122].air.ar" valueReference="618" description="Air brake: vehicle 122&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="vehicle[122].air.bc" valueReference="619" description="Air brake: vehicle 122&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="vehicle[122].air.bc_step_mean" valueReference="620" description="Air brake: vehicle 122&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="vehicle[122].air.application_time" valueReference="621" description="Air brake: vehicle 122&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="vehicle[123].air.bp" valueReference="622" description="Air brake: vehicle 123&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="vehicle[123].air.ar" valueReference="623" description="Air brake: vehicle 123&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="vehicle[123].air.bc" valueReference="624" description="Air brake: vehicle 123&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="vehicle[123].air.bc_step_mean" valueReference="625" description="Air brake: vehicle 123&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="vehicle[123].air.application_time" valueReference="626" description="Air brake: vehicle 123&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="vehicle[124].air.bp" valueReference="627" description="Air brake: vehicle 124&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="vehicle[124].air.ar" valueReference="628" description="Air brake: vehicle 124&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="vehicle[124].air.bc" valueReference="629" description="Air brake: vehicle 124&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="vehicle[124].air.bc_step_mean" valueReference="630" description="Air brake: vehicle 124&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="vehicle[124].air.application_time" valueReference="631" description="Air brake: vehicle 124&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="vehicle[125].air.bp" valueReference="632" description="Air brake: vehicle 125&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="vehicle[125].air.ar" valueReference="633" description="Air brake: vehicle 125&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="vehicle[125].air.bc" valueReference="634" description="Air brake: vehicle 125&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="vehicle[125].air.bc_step_mean" valueReference="635" description="Air brake: vehicle 125&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="vehicle[125].air.application_time" valueReference="636" description="Air brake: vehicle 125&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="vehicle[126].air.bp" valueReference="637" description="Air brake: vehicle 126&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="vehicle[126].air.ar" valueReference="638" description="Air brake: vehicle 126&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="vehicle[126].air.bc" valueReference="639" description="Air brake: vehicle 126&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="vehicle[126].air.bc_step_mean" valueReference="640" description="Air brake: vehicle 126&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="vehicle[126].air.application_time" valueReference="641" description="Air brake: vehicle 126&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="vehicle[127].air.bp" valueReference="642" description="Air brake: vehicle 127&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="vehicle[127].air.ar" valueReference="643" description="Air brake: vehicle 127&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="vehicle[127].air.bc" valueReference="644" description="Air brake: vehicle 127&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="vehicle[127].air.bc_step_mean" valueReference="645" description="Air brake: vehicle 127&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="vehicle[127].air.application_time" valueReference="646" description="Air brake: vehicle 127&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="vehicle[128].air.bp" valueReference="647" description="Air brake: vehicle 128&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="vehicle[128].air.ar" valueReference="648" description="Air brake: vehicle 128&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="vehicle[128].air.bc" valueReference="649" description="Air brake: vehicle 128&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="vehicle[128].air.bc_step_mean" valueReference="650" description="Air brake: vehicle 128&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="vehicle[128].air.application_time" valueReference="651" description="Air brake: vehicle 128&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="vehicle[129].air.bp" valueReference="652" description="Air brake: vehicle 129&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="vehicle[129].air.ar" valueReference="653" description="Air brake: vehicle 129&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="vehicle[129].air.bc" valueReference="654" description="Air brake: vehicle 129&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="vehicle[129].air.bc_step_mean" valueReference="655" description="Air brake: vehicle 129&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="vehicle[129].air.application_time" valueReference="656" description="Air brake: vehicle 129&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="vehicle[130].air.bp" valueReference="657" description="Air brake: vehicle 130&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="vehicle[130].air.ar" valueReference="658" description="Air brake: vehicle 130&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="vehicle[130].air.bc" valueReference="659" description="Air brake: vehicle 130&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="vehicle[130].air.bc_step_mean" valueReference="660" description="Air brake: vehicle 130&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="vehicle[130].air.application_time" valueReference="661" description="Air brake: vehicle 130&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="vehicle[131].air.bp" valueReference="662" description="Air brake: vehicle 131&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="vehicle[131].air.ar" valueReference="663" description="Air brake: vehicle 131&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="vehicle[131].air.bc" valueReference="664" description="Air brake: vehicle 131&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="vehicle[131].air.bc_step_mean" valueReference="665" description="Air brake: vehicle 131&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="vehicle[131].air.application_time" valueReference="666" description="Air brake: vehicle 131&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="vehicle[132].air.bp" valueReference="667" description="Air brake: vehicle 132&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="vehicle[132].air.ar" valueReference="668" description="Air brake: vehicle 132&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="vehicle[132].air.bc" valueReference="669" description="Air brake: vehicle 132&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="vehicle[132].air.bc_step_mean" valueReference="670" description="Air brake: vehicle 132&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="vehicle[132].air.application_time" valueReference="671" description="Air brake: vehicle 132&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="vehicle[133].air.bp" valueReference="672" description="Air brake: vehicle 133&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="vehicle[133].air.ar" valueReference="673" description="Air brake: vehicle 133&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="vehicle[133].air.bc" valueReference="674" description="Air brake: vehicle 133&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="vehicle[133].air.bc_step_mean" valueReference="675" description="Air brake: vehicle 133&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="vehicle[133].air.application_time" valueReference="676" description="Air brake: vehicle 133&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="vehicle[134].air.bp" valueReference="677" description="Air brake: vehicle 134&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="vehicle[134].air.ar" valueReference="678" description="Air brake: vehicle 134&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="vehicle[134].air.bc" valueReference="679" description="Air brake: vehicle 134&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="vehicle[134].air.bc_step_mean" valueReference="680" description="Air brake: vehicle 134&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="vehicle[134].air.application_time" valueReference="681" description="Air brake: vehicle 134&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="vehicle[135].air.bp" valueReference="682" description="Air brake: vehicle 135&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="vehicle[135].air.ar" valueReference="683" description="Air brake: vehicle 135&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="vehicle[135].air.bc" valueReference="684" description="Air brake: vehicle 135&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="vehicle[135].air.bc_step_mean" valueReference="685" description="Air brake: vehicle 135&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="vehicle[135].air.application_time" valueReference="686" description="Air brake: vehicle 135&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="vehicle[136].air.bp" valueReference="687" description="Air brake: vehicle 136&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="vehicle[136].air.ar" valueReference="688" description="Air brake: vehicle 136&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="vehicle[136].air.bc" valueReference="689" description="Air brake: vehicle 136&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="vehicle[136].air.bc_step_mean" valueReference="690" description="Air brake: vehicle 136&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="vehicle[136].air.application_time" valueReference="691" description="Air brake: vehicle 136&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="vehicle[137].air.bp" valueReference="692" description="Air brake: vehicle 137&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="vehicle[137].air.ar" valueReference="693" description="Air brake: vehicle 137&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="vehicle[137].air.bc" valueReference="694" description="Air brake: vehicle 137&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="vehicle[137].air.bc_step_mean" valueReference="695" description="Air brake: vehicle 137&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="vehicle[137].air.application_time" valueReference="696" description="Air brake: vehicle 137&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="vehicle[138].air.bp" valueReference="697" description="Air brake: vehicle 138&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="vehicle[138].air.ar" valueReference="698" description="Air brake: vehicle 138&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="vehicle[138].air.bc" valueReference="699" description="Air brake: vehicle 138&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="vehicle[138].air.bc_step_mean" valueReference="700" description="Air brake: vehicle 138&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="vehicle[138].air.application_time" valueReference="701" description="Air brake: vehicle 138&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="vehicle[139].air.bp" valueReference="702" description="Air brake: vehicle 139&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="vehicle[139].air.ar" valueReference="703" description="Air brake: vehicle 139&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="vehicle[139].air.bc" valueReference="704" description="Air brake: vehicle 139&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="vehicle[139].air.bc_step_mean" valueReference="705" description="Air brake: vehicle 139&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="vehicle[139].air.application_time" valueReference="706" description="Air brake: vehicle 139&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="vehicle[140].air.bp" valueReference="707" description="Air brake: vehicle 140&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="vehicle[140].air.ar" valueReference="708" description="Air brake: vehicle 140&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="vehicle[140].air.bc" valueReference="709" description="Air brake: vehicle 140&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="vehicle[140].air.bc_step_mean" valueReference="710" description="Air brake: vehicle 140&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="vehicle[140].air.application_time" valueReference="711" description="Air brake: vehicle 140&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="vehicle[141].air.bp" valueReference="712" description="Air brake: vehicle 141&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="vehicle[141].air.ar" valueReference="713" description="Air brake: vehicle 141&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="vehicle[141].air.bc" valueReference="714" description="Air brake: vehicle 141&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="vehicle[141].air.bc_step_mean" valueReference="715" description="Air brake: vehicle 141&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="vehicle[141].air.application_time" valueReference="716" description="Air brake: vehicle 141&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="vehicle[142].air.bp" valueReference="717" description="Air brake: vehicle 142&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="vehicle[142].air.ar" valueReference="718" description="Air brake: vehicle 142&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="vehicle[142].air.bc" valueReference="719" description="Air brake: vehicle 142&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="vehicle[142].air.bc_step_mean" valueReference="720" description="Air brake: vehicle 142&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="vehicle[142].air.application_time" valueReference="721" description="Air brake: vehicle 142&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="vehicle[143].air.bp" valueReference="722" description="Air brake: vehicle 143&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="vehicle[143].air.ar" valueReference="723" description="Air brake: vehicle 143&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="vehicle[143].air.bc" valueReference="724" description="Air brake: vehicle 143&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="vehicle[143].air.bc_step_mean" valueReference="725" description="Air brake: vehicle 143&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="vehicle[143].air.application_time" valueReference="726" description="Air brake: vehicle 143&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="vehicle[144].air.bp" valueReference="727" description="Air brake: vehicle 144&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="vehicle[144].air.ar" valueReference="728" description="Air brake: vehicle 144&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="vehicle[144].air.bc" valueReference="729" description="Air brake: vehicle 144&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="vehicle[144].air.bc_step_mean" valueReference="730" description="Air brake: vehicle 144&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="vehicle[144].air.application_time" valueReference="731" description="Air brake: vehicle 144&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="vehicle[145].air.bp" valueReference="732" description="Air brake: vehicle 145&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="vehicle[145].air.ar" valueReference="733" description="Air brake: vehicle 145&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="vehicle[145].air.bc" valueReference="734" description="Air brake: vehicle 145&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="vehicle[145].air.bc_step_mean" valueReference="735" description="Air brake: vehicle 145&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="vehicle[145].air.application_time" valueReference="736" description="Air brake: vehicle 145&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="vehicle[146].air.bp" valueReference="737" description="Air brake: vehicle 146&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="vehicle[146].air.ar" valueReference="738" description="Air brake: vehicle 146&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="vehicle[146].air.bc" valueReference="739" description="Air brake: vehicle 146&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="vehicle[146].air.bc_step_mean" valueReference="740" description="Air brake: vehicle 146&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="vehicle[146].air.application_time" valueReference="741" description="Air brake: vehicle 146&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="vehicle[147].air.bp" valueReference="742" description="Air brake: vehicle 147&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="vehicle[147].air.ar" valueReference="743" description="Air brake: vehicle 147&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="vehicle[147].air.bc" valueReference="744" description="Air brake: vehicle 147&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="vehicle[147].air.bc_step_mean" valueReference="745" description="Air brake: vehicle 147&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="vehicle[147].air.application_time" valueReference="746" description="Air brake: vehicle 147&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="vehicle[148].air.bp" valueReference="747" description="Air brake: vehicle 148&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="vehicle[148].air.ar" valueReference="748" description="Air brake: vehicle 148&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="vehicle[148].air.bc" valueReference="749" description="Air brake: vehicle 148&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="vehicle[148].air.bc_step_mean" valueReference="750" description="Air brake: vehicle 148&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="vehicle[148].air.application_time" valueReference="751" description="Air brake: vehicle 148&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="vehicle[149].air.bp" valueReference="752" description="Air brake: vehicle 149&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="vehicle[149].air.ar" valueReference="753" description="Air brake: vehicle 149&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="vehicle[149].air.bc" valueReference="754" description="Air brake: vehicle 149&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="vehicle[149].air.bc_step_mean" valueReference="755" description="Air brake: vehicle 149&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="vehicle[149].air.application_time" valueReference="756" description="Air brake: vehicle 149&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="vehicle[150].air.bp" valueReference="757" description="Air brake: vehicle 150&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="vehicle[150].air.ar" valueReference="758" description="Air brake: vehicle 150&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="vehicle[150].air.bc" valueReference="759" description="Air brake: vehicle 150&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="vehicle[150].air.bc_step_mean" valueReference="760" description="Air brake: vehicle 150&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="vehicle[150].air.application_time" valueReference="761" description="Air brake: vehicle 150&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="vehicle[151].air.bp" valueReference="762" description="Air brake: vehicle 151&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="vehicle[151].air.ar" valueReference="763" description="Air brake: vehicle 151&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="vehicle[151].air.bc" valueReference="764" description="Air brake: vehicle 151&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="vehicle[151].air.bc_step_mean" valueReference="765" description="Air brake: vehicle 151&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="vehicle[151].air.application_time" valueReference="766" description="Air brake: vehicle 151&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="vehicle[152].air.bp" valueReference="767" description="Air brake: vehicle 152&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="vehicle[152].air.ar" valueReference="768" description="Air brake: vehicle 152&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="vehicle[152].air.bc" valueReference="769" description="Air brake: vehicle 152&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="vehicle[152].air.bc_step_mean" valueReference="770" description="Air brake: vehicle 152&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="vehicle[152].air.application_time" valueReference="771" description="Air brake: vehicle 152&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="vehicle[153].air.bp" valueReference="772" description="Air brake: vehicle 153&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="vehicle[153].air.ar" valueReference="773" description="Air brake: vehicle 153&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="vehicle[153].air.bc" valueReference="774" description="Air brake: vehicle 153&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="vehicle[153].air.bc_step_mean" valueReference="775" description="Air brake: vehicle 153&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="vehicle[153].air.application_time" valueReference="776" description="Air brake: vehicle 153&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="vehicle[154].air.bp" valueReference="777" description="Air brake: vehicle 154&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="vehicle[154].air.ar" valueReference="778" description="Air brake: vehicle 154&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="vehicle[154].air.bc" valueReference="779" description="Air brake: vehicle 154&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="vehicle[154].air.bc_step_mean" valueReference="780" description="Air brake: vehicle 154&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="vehicle[154].air.application_time" valueReference="781" description="Air brake: vehicle 154&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="vehicle[155].air.bp" valueReference="782" description="Air brake: vehicle 155&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="vehicle[155].air.ar" valueReference="783" description="Air brake: vehicle 155&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="vehicle[155].air.bc" valueReference="784" description="Air brake: vehicle 155&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="vehicle[155].air.bc_step_mean" valueReference="785" description="Air brake: vehicle 155&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="vehicle[155].air.application_time" valueReference="786" description="Air brake: vehicle 155&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="vehicle[156].air.bp" valueReference="787" description="Air brake: vehicle 156&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="vehicle[156].air.ar" valueReference="788" description="Air brake: vehicle 156&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="vehicle[156].air.bc" valueReference="789" description="Air brake: vehicle 156&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="vehicle[156].air.bc_step_mean" valueReference="790" description="Air brake: vehicle 156&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="vehicle[156].air.application_time" valueReference="791" description="Air brake: vehicle 156&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="vehicle[157].air.bp" valueReference="792" description="Air brake: vehicle 157&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="vehicle[157].air.ar" valueReference="793" description="Air brake: vehicle 157&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="vehicle[157].air.bc" valueReference="794" description="Air brake: vehicle 157&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="vehicle[157].air.bc_step_mean" valueReference="795" description="Air brake: vehicle 157&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="vehicle[157].air.application_time" valueReference="796" description="Air brake: vehicle 157&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="vehicle[158].air.bp" valueReference="797" description="Air brake: vehicle 158&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="vehicle[158].air.ar" valueReference="798" description="Air brake: vehicle 158&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="vehicle[158].air.bc" valueReference="799" description="Air brake: vehicle 158&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="vehicle[158].air.bc_step_mean" valueReference="800" description="Air brake: vehicle 158&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="vehicle[158].air.application_time" valueReference="801" description="Air brake: vehicle 158&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="vehicle[159].air.bp" valueReference="802" description="Air brake: vehicle 159&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="vehicle[159].air.ar" valueReference="803" description="Air brake: vehicle 159&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="vehicle[159].air.bc" valueReference="804" description="Air brake: vehicle 159&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="vehicle[159].air.bc_step_mean" valueReference="805" description="Air brake: vehicle 159&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="vehicle[159].air.application_time" valueReference="806" description="Air brake: vehicle 159&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="vehicle[160].air.bp" valueReference="807" description="Air brake: vehicle 160&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="vehicle[160].air.ar" valueReference="808" description="Air brake: vehicle 160&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="vehicle[160].air.bc" valueReference="809" description="Air brake: vehicle 160&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="vehicle[160].air.bc_step_mean" valueReference="810" description="Air brake: vehicle 160&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="vehicle[160].air.application_time" valueReference="811" description="Air brake: vehicle 160&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="vehicle[161].air.bp" valueReference="812" description="Air brake: vehicle 161&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="vehicle[161].air.ar" valueReference="813" description="Air brake: vehicle 161&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="vehicle[161].air.bc" valueReference="814" description="Air brake: vehicle 161&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="vehicle[161].air.bc_step_mean" valueReference="815" description="Air brake: vehicle 161&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="vehicle[161].air.application_time" valueReference="816" description="Air brake: vehicle 161&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="vehicle[162].air.bp" valueReference="817" description="Air brake: vehicle 162&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="vehicle[162].air.ar" valueReference="818" description="Air brake: vehicle 162&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="vehicle[162].air.bc" valueReference="819" description="Air brake: vehicle 162&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="vehicle[162].air.bc_step_mean" valueReference="820" description="Air brake: vehicle 162&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="vehicle[162].air.application_time" valueReference="821" description="Air brake: vehicle 162&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="vehicle[163].air.bp" valueReference="822" description="Air brake: vehicle 163&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="vehicle[163].air.ar" valueReference="823" description="Air brake: vehicle 163&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="vehicle[163].air.bc" valueReference="824" description="Air brake: vehicle 163&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="vehicle[163].air.bc_step_mean" valueReference="825" description="Air brake: vehicle 163&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="vehicle[163].air.application_time" valueReference="826" description="Air brake: vehicle 163&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="vehicle[164].air.bp" valueReference="827" description="Air brake: vehicle 164&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="vehicle[164].air.ar" valueReference="828" description="Air brake: vehicle 164&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="vehicle[164].air.bc" valueReference="829" description="Air brake: vehicle 164&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="vehicle[164].air.bc_step_mean" valueReference="830" description="Air brake: vehicle 164&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="vehicle[164].air.application_time" valueReference="831" description="Air brake: vehicle 164&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="vehicle[165].air.bp" valueReference="832" description="Air brake: vehicle 165&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="vehicle[165].air.ar" valueReference="833" description="Air brake: vehicle 165&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="vehicle[165].air.bc" valueReference="834" description="Air brake: vehicle 165&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="vehicle[165].air.bc_step_mean" valueReference="835" description="Air brake: vehicle 165&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="vehicle[165].air.application_time" valueReference="836" description="Air brake: vehicle 165&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="vehicle[166].air.bp" valueReference="837" description="Air brake: vehicle 166&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="vehicle[166].air.ar" valueReference="838" description="Air brake: vehicle 166&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="vehicle[166].air.bc" valueReference="839" description="Air brake: vehicle 166&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="vehicle[166].air.bc_step_mean" valueReference="840" description="Air brake: vehicle 166&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="vehicle[166].air.application_time" valueReference="841" description="Air brake: vehicle 166&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="vehicle[167].air.bp" valueReference="842" description="Air brake: vehicle 167&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="vehicle[167].air.ar" valueReference="843" description="Air brake: vehicle 167&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="vehicle[167].air.bc" valueReference="844" description="Air brake: vehicle 167&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="vehicle[167].air.bc_step_mean" valueReference="845" description="Air brake: vehicle 167&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="vehicle[167].air.application_time" valueReference="846" description="Air brake: vehicle 167&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="vehicle[168].air.bp" valueReference="847" description="Air brake: vehicle 168&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="vehicle[168].air.ar" valueReference="848" description="Air brake: vehicle 168&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="vehicle[168].air.bc" valueReference="849" description="Air brake: vehicle 168&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="vehicle[168].air.bc_step_mean" valueReference="850" description="Air brake: vehicle 168&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="vehicle[168].air.application_time" valueReference="851" description="Air brake: vehicle 168&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="vehicle[169].air.bp" valueReference="852" description="Air brake: vehicle 169&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="vehicle[169].air.ar" valueReference="853" description="Air brake: vehicle 169&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="vehicle[169].air.bc" valueReference="854" description="Air brake: vehicle 169&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="vehicle[169].air.bc_step_mean" valueReference="855" description="Air brake: vehicle 169&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="vehicle[169].air.application_time" valueReference="856" description="Air brake: vehicle 169&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="vehicle[170].air.bp" valueReference="857" description="Air brake: vehicle 170&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="vehicle[170].air.ar" valueReference="858" description="Air brake: vehicle 170&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="vehicle[170].air.bc" valueReference="859" description="Air brake: vehicle 170&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="vehicle[170].air.bc_step_mean" valueReference="860" description="Air brake: vehicle 170&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="vehicle[170].air.application_time" valueReference="861" description="Air brake: vehicle 170&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="vehicle[171].air.bp" valueReference="862" description="Air brake: vehicle 171&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="vehicle[171].air.ar" valueReference="863" description="Air brake: vehicle 171&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="vehicle[171].air.bc" valueReference="864" description="Air brake: vehicle 171&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="vehicle[171].air.bc_step_mean" valueReference="865" description="Air brake: vehicle 171&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="vehicle[171].air.application_time" valueReference="866" description="Air brake: vehicle 171&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="vehicle[172].air.bp" valueReference="867" description="Air brake: vehicle 172&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="vehicle[172].air.ar" valueReference="868" description="Air brake: vehicle 172&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="vehicle[172].air.bc" valueReference="869" description="Air brake: vehicle 172&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="vehicle[172].air.bc_step_mean" valueReference="870" description="Air brake: vehicle 172&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="vehicle[172].air.application_time" valueReference="871" description="Air brake: vehicle 172&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="vehicle[173].air.bp" valueReference="872" description="Air brake: vehicle 173&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="vehicle[173].air.ar" valueReference="873" description="Air brake: vehicle 173&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="vehicle[173].air.bc" valueReference="874" description="Air brake: vehicle 173&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="vehicle[173].air.bc_step_mean" valueReference="875" description="Air brake: vehicle 173&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="vehicle[173].air.application_time" valueReference="876" description="Air brake: vehicle 173&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="vehicle[174].air.bp" valueReference="877" description="Air brake: vehicle 174&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="vehicle[174].air.ar" valueReference="878" description="Air brake: vehicle 174&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="vehicle[174].air.bc" valueReference="879" description="Air brake: vehicle 174&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="vehicle[174].air.bc_step_mean" valueReference="880" description="Air brake: vehicle 174&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="vehicle[174].air.application_time" valueReference="881" description="Air brake: vehicle 174&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="vehicle[175].air.bp" valueReference="882" description="Air brake: vehicle 175&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="vehicle[175].air.ar" valueReference="883" description="Air brake: vehicle 175&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="vehicle[175].air.bc" valueReference="884" description="Air brake: vehicle 175&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="vehicle[175].air.bc_step_mean" valueReference="885" description="Air brake: vehicle 175&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="vehicle[175].air.application_time" valueReference="886" description="Air brake: vehicle 175&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="vehicle[176].air.bp" valueReference="887" description="Air brake: vehicle 176&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="vehicle[176].air.ar" valueReference="888" description="Air brake: vehicle 176&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="vehicle[176].air.bc" valueReference="889" description="Air brake: vehicle 176&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="vehicle[176].air.bc_step_mean" valueReference="890" description="Air brake: vehicle 176&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="vehicle[176].air.application_time" valueReference="891" description="Air brake: vehicle 176&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="vehicle[177].air.bp" valueReference="892" description="Air brake: vehicle 177&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="vehicle[177].air.ar" valueReference="893" description="Air brake: vehicle 177&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="vehicle[177].air.bc" valueReference="894" description="Air brake: vehicle 177&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="vehicle[177].air.bc_step_mean" valueReference="895" description="Air brake: vehicle 177&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="vehicle[177].air.application_time" valueReference="896" description="Air brake: vehicle 177&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="vehicle[178].air.bp" valueReference="897" description="Air brake: vehicle 178&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="vehicle[178].air.ar" valueReference="898" description="Air brake: vehicle 178&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="vehicle[178].air.bc" valueReference="899" description="Air brake: vehicle 178&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="vehicle[178].air.bc_step_mean" valueReference="900" description="Air brake: vehicle 178&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="vehicle[178].air.application_time" valueReference="901" description="Air brake: vehicle 178&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="vehicle[179].air.bp" valueReference="902" description="Air brake: vehicle 179&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="vehicle[179].air.ar" valueReference="903" description="Air brake: vehicle 179&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="vehicle[179].air.bc" valueReference="904" description="Air brake: vehicle 179&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="vehicle[179].air.bc_step_mean" valueReference="905" description="Air brake: vehicle 179&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="vehicle[179].air.application_time" valueReference="906" description="Air brake: vehicle 179&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="vehicle[180].air.bp" valueReference="907" description="Air brake: vehicle 180&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="vehicle[180].air.ar" valueReference="908" description="Air brake: vehicle 180&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="vehicle[180].air.bc" valueReference="909" description="Air brake: vehicle 180&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="vehicle[180].air.bc_step_mean" valueReference="910" description="Air brake: vehicle 180&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="vehicle[180].air.application_time" valueReference="911" description="Air brake: vehicle 180&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="vehicle[181].air.bp" valueReference="912" description="Air brake: vehicle 181&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="vehicle[181].air.ar" valueReference="913" description="Air brake: vehicle 181&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="vehicle[181].air.bc" valueReference="914" description="Air brake: vehicle 181&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="vehicle[181].air.bc_step_mean" valueReference="915" description="Air brake: vehicle 181&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="vehicle[181].air.application_time" valueReference="916" description="Air brake: vehicle 181&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="vehicle[182].air.bp" valueReference="917" description="Air brake: vehicle 182&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="vehicle[182].air.ar" valueReference="918" description="Air brake: vehicle 182&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="vehicle[182].air.bc" valueReference="919" description="Air brake: vehicle 182&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="vehicle[182].air.bc_step_mean" valueReference="920" description="Air brake: vehicle 182&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="vehicle[182].air.application_time" valueReference="921" description="Air brake: vehicle 182&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="vehicle[183].air.bp" valueReference="922" description="Air brake: vehicle 183&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="vehicle[183].air.ar" valueReference="923" description="Air brake: vehicle 183&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="vehicle[183].air.bc" valueReference="924" description="Air brake: vehicle 183&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="vehicle[183].air.bc_step_mean" valueReference="925" description="Air brake: vehicle 183&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="vehicle[183].air.application_time" valueReference="926" description="Air brake: vehicle 183&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="vehicle[184].air.bp" valueReference="927" description="Air brake: vehicle 184&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="vehicle[184].air.ar" valueReference="928" description="Air brake: vehicle 184&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="vehicle[184].air.bc" valueReference="929" description="Air brake: vehicle 184&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="vehicle[184].air.bc_step_mean" valueReference="930" description="Air brake: vehicle 184&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="vehicle[184].air.application_time" valueReference="931" description="Air brake: vehicle 184&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="vehicle[185].air.bp" valueReference="932" description="Air brake: vehicle 185&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="vehicle[185].air.ar" valueReference="933" description="Air brake: vehicle 185&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="vehicle[185].air.bc" valueReference="934" description="Air brake: vehicle 185&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="vehicle[185].air.bc_step_mean" valueReference="935" description="Air brake: vehicle 185&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="vehicle[185].air.application_time" valueReference="936" description="Air brake: vehicle 185&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="vehicle[186].air.bp" valueReference="937" description="Air brake: vehicle 186&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="vehicle[186].air.ar" valueReference="938" description="Air brake: vehicle 186&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="vehicle[186].air.bc" valueReference="939" description="Air brake: vehicle 186&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="vehicle[186].air.bc_step_mean" valueReference="940" description="Air brake: vehicle 186&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="vehicle[186].air.application_time" valueReference="941" description="Air brake: vehicle 186&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="vehicle[187].air.bp" valueReference="942" description="Air brake: vehicle 187&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="vehicle[187].air.ar" valueReference="943" description="Air brake: vehicle 187&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="vehicle[187].air.bc" valueReference="944" description="Air brake: vehicle 187&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="vehicle[187].air.bc_step_mean" valueReference="945" description="Air brake: vehicle 187&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="vehicle[187].air.application_time" valueReference="946" description="Air brake: vehicle 187&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="vehicle[188].air.bp" valueReference="947" description="Air brake: vehicle 188&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="vehicle[188].air.ar" valueReference="948" description="Air brake: vehicle 188&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="vehicle[188].air.bc" valueReference="949" description="Air brake: vehicle 188&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="vehicle[188].air.bc_step_mean" valueReference="950" description="Air brake: vehicle 188&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="vehicle[188].air.application_time" valueReference="951" description="Air brake: vehicle 188&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="vehicle[189].air.bp" valueReference="952" description="Air brake: vehicle 189&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="vehicle[189].air.ar" valueReference="953" description="Air brake: vehicle 189&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="vehicle[189].air.bc" valueReference="954" description="Air brake: vehicle 189&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="vehicle[189].air.bc_step_mean" valueReference="955" description="Air brake: vehicle 189&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="vehicle[189].air.application_time" valueReference="956" description="Air brake: vehicle 189&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="vehicle[190].air.bp" valueReference="957" description="Air brake: vehicle 190&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="vehicle[190].air.ar" valueReference="958" description="Air brake: vehicle 190&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="vehicle[190].air.bc" valueReference="959" description="Air brake: vehicle 190&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="vehicle[190].air.bc_step_mean" valueReference="960" description="Air brake: vehicle 190&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="vehicle[190].air.application_time" valueReference="961" description="Air brake: vehicle 190&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="vehicle[191].air.bp" valueReference="962" description="Air brake: vehicle 191&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="vehicle[191].air.ar" valueReference="963" description="Air brake: vehicle 191&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="vehicle[191].air.bc" valueReference="964" description="Air brake: vehicle 191&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="vehicle[191].air.bc_step_mean" valueReference="965" description="Air brake: vehicle 191&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="vehicle[191].air.application_time" valueReference="966" description="Air brake: vehicle 191&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="vehicle[192].air.bp" valueReference="967" description="Air brake: vehicle 192&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="vehicle[192].air.ar" valueReference="968" description="Air brake: vehicle 192&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="vehicle[192].air.bc" valueReference="969" description="Air brake: vehicle 192&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="vehicle[192].air.bc_step_mean" valueReference="970" description="Air brake: vehicle 192&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="vehicle[192].air.application_time" valueReference="971" description="Air brake: vehicle 192&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="vehicle[193].air.bp" valueReference="972" description="Air brake: vehicle 193&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="vehicle[193].air.ar" valueReference="973" description="Air brake: vehicle 193&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="vehicle[193].air.bc" valueReference="974" description="Air brake: vehicle 193&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="vehicle[193].air.bc_step_mean" valueReference="975" description="Air brake: vehicle 193&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="vehicle[193].air.application_time" valueReference="976" description="Air brake: vehicle 193&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="vehicle[194].air.bp" valueReference="977" description="Air brake: vehicle 194&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="vehicle[194].air.ar" valueReference="978" description="Air brake: vehicle 194&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="vehicle[194].air.bc" valueReference="979" description="Air brake: vehicle 194&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="vehicle[194].air.bc_step_mean" valueReference="980" description="Air brake: vehicle 194&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="vehicle[194].air.application_time" valueReference="981" description="Air brake: vehicle 194&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="vehicle[195].air.bp" valueReference="982" description="Air brake: vehicle 195&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="vehicle[195].air.ar" valueReference="983" description="Air brake: vehicle 195&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="vehicle[195].air.bc" valueReference="984" description="Air brake: vehicle 195&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="vehicle[195].air.bc_step_mean" valueReference="985" description="Air brake: vehicle 195&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="vehicle[195].air.application_time" valueReference="986" description="Air brake: vehicle 195&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="vehicle[196].air.bp" valueReference="987" description="Air brake: vehicle 196&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="vehicle[196].air.ar" valueReference="988" description="Air brake: vehicle 196&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="vehicle[196].air.bc" valueReference="989" description="Air brake: vehicle 196&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="vehicle[196].air.bc_step_mean" valueReference="990" description="Air brake: vehicle 196&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="vehicle[196].air.application_time" valueReference="991" description="Air brake: vehicle 196&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="vehicle[197].air.bp" valueReference="992" description="Air brake: vehicle 197&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="vehicle[197].air.ar" valueReference="993" description="Air brake: vehicle 197&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="vehicle[197].air.bc" valueReference="994" description="Air brake: vehicle 197&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="vehicle[197].air.bc_step_mean" valueReference="995" description="Air brake: vehicle 197&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="vehicle[197].air.application_time" valueReference="996" description="Air brake: vehicle 197&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="vehicle[198].air.bp" valueReference="997" description="Air brake: vehicle 198&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="vehicle[198].air.ar" valueReference="998" description="Air brake: vehicle 198&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="vehicle[198].air.bc" valueReference="999" description="Air brake: vehicle 198&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="vehicle[198].air.bc_step_mean" valueReference="1000" description="Air brake: vehicle 198&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="vehicle[198].air.application_time" valueReference="1001" description="Air brake: vehicle 198&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="vehicle[199].air.bp" valueReference="1002" description="Air brake: vehicle 199&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="vehicle[199].air.ar" valueReference="1003" description="Air brake: vehicle 199&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="vehicle[199].air.bc" valueReference="1004" description="Air brake: vehicle 199&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="vehicle[199].air.bc_step_mean" valueReference="1005" description="Air brake: vehicle 199&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="vehicle[199].air.application_time" valueReference="1006" description="Air brake: vehicle 199&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="vehicle[200].air.bp" valueReference="1007" description="Air brake: vehicle 200&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="vehicle[200].air.ar" valueReference="1008" description="Air brake: vehicle 200&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="vehicle[200].air.bc" valueReference="1009" description="Air brake: vehicle 200&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="vehicle[200].air.bc_step_mean" valueReference="1010" description="Air brake: vehicle 200&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="vehicle[200].air.application_time" valueReference="1011" description="Air brake: vehicle 200&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="vehicle[201].air.bp" valueReference="1012" description="Air brake: vehicle 201&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="vehicle[201].air.ar" valueReference="1013" description="Air brake: vehicle 201&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="vehicle[201].air.bc" valueReference="1014" description="Air brake: vehicle 201&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="vehicle[201].air.bc_step_mean" valueReference="1015" description="Air brake: vehicle 201&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="vehicle[201].air.application_time" valueReference="1016" description="Air brake: vehicle 201&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="vehicle[202].air.bp" valueReference="1017" description="Air brake: vehicle 202&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="vehicle[202].air.ar" valueReference="1018" description="Air brake: vehicle 202&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="vehicle[202].air.bc" valueReference="1019" description="Air brake: vehicle 202&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="vehicle[202].air.bc_step_mean" valueReference="1020" description="Air brake: vehicle 202&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="vehicle[202].air.application_time" valueReference="1021" description="Air brake: vehicle 202&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="vehicle[203].air.bp" valueReference="1022" description="Air brake: vehicle 203&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="vehicle[203].air.ar" valueReference="1023" description="Air brake: vehicle 203&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="vehicle[203].air.bc" valueReference="1024" description="Air brake: vehicle 203&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="vehicle[203].air.bc_step_mean" valueReference="1025" description="Air brake: vehicle 203&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="vehicle[203].air.application_time" valueReference="1026" description="Air brake: vehicle 203&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="vehicle[204].air.bp" valueReference="1027" description="Air brake: vehicle 204&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="vehicle[204].air.ar" valueReference="1028" description="Air brake: vehicle 204&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="vehicle[204].air.bc" valueReference="1029" description="Air brake: vehicle 204&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="vehicle[204].air.bc_step_mean" valueReference="1030" description="Air brake: vehicle 204&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="vehicle[204].air.application_time" valueReference="1031" description="Air brake: vehicle 204&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="vehicle[205].air.bp" valueReference="1032" description="Air brake: vehicle 205&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="vehicle[205].air.ar" valueReference="1033" description="Air brake: vehicle 205&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="vehicle[205].air.bc" valueReference="1034" description="Air brake: vehicle 205&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="vehicle[205].air.bc_step_mean" valueReference="1035" description="Air brake: vehicle 205&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="vehicle[205].air.application_time" valueReference="1036" description="Air brake: vehicle 205&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="vehicle[206].air.bp" valueReference="1037" description="Air brake: vehicle 206&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="vehicle[206].air.ar" valueReference="1038" description="Air brake: vehicle 206&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="vehicle[206].air.bc" valueReference="1039" description="Air brake: vehicle 206&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="vehicle[206].air.bc_step_mean" valueReference="1040" description="Air brake: vehicle 206&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="vehicle[206].air.application_time" valueReference="1041" description="Air brake: vehicle 206&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="vehicle[207].air.bp" valueReference="1042" description="Air brake: vehicle 207&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="vehicle[207].air.ar" valueReference="1043" description="Air brake: vehicle 207&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="vehicle[207].air.bc" valueReference="1044" description="Air brake: vehicle 207&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="vehicle[207].air.bc_step_mean" valueReference="1045" description="Air brake: vehicle 207&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="vehicle[207].air.application_time" valueReference="1046" description="Air brake: vehicle 207&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="vehicle[208].air.bp" valueReference="1047" description="Air brake: vehicle 208&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="vehicle[208].air.ar" valueReference="1048" description="Air brake: vehicle 208&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="vehicle[208].air.bc" valueReference="1049" description="Air brake: vehicle 208&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="vehicle[208].air.bc_step_mean" valueReference="1050" description="Air brake: vehicle 208&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="vehicle[208].air.application_time" valueReference="1051" description="Air brake: vehicle 208&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="vehicle[209].air.bp" valueReference="1052" description="Air brake: vehicle 209&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="vehicle[209].air.ar" valueReference="1053" description="Air brake: vehicle 209&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="vehicle[209].air.bc" valueReference="1054" description="Air brake: vehicle 209&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="vehicle[209].air.bc_step_mean" valueReference="1055" description="Air brake: vehicle 209&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="vehicle[209].air.application_time" valueReference="1056" description="Air brake: vehicle 209&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="vehicle[210].air.bp" valueReference="1057" description="Air brake: vehicle 210&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="vehicle[210].air.ar" valueReference="1058" description="Air brake: vehicle 210&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="vehicle[210].air.bc" valueReference="1059" description="Air brake: vehicle 210&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="vehicle[210].air.bc_step_mean" valueReference="1060" description="Air brake: vehicle 210&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="vehicle[210].air.application_time" valueReference="1061" description="Air brake: vehicle 210&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="vehicle[211].air.bp" valueReference="1062" description="Air brake: vehicle 211&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="vehicle[211].air.ar" valueReference="1063" description="Air brake: vehicle 211&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="vehicle[211].air.bc" valueReference="1064" description="Air brake: vehicle 211&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="vehicle[211].air.bc_step_mean" valueReference="1065" description="Air brake: vehicle 211&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="vehicle[211].air.application_time" valueReference="1066" description="Air brake: vehicle 211&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="vehicle[212].air.bp" valueReference="1067" description="Air brake: vehicle 212&apos;s brake-pipe pressure (gauge) at its valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="vehicle[212].air.ar" valueReference="1068" description="Air brake: vehicle 212&apos;s auxiliary-reservoir pressure (gauge; a locomotive&apos;s equalising reservoir)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="vehicle[212].air.bc" valueReference="1069" description="Air brake: vehicle 212&apos;s brake-cylinder pressure (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="vehicle[212].air.bc_step_mean" valueReference="1070" description="Air brake: vehicle 212&apos;s brake-cylinder pressure as a train model holding it over the last communication step should take it: the mean of each 10 ms interval&apos;s ends, averaged over the step (connect it to the train FMU&apos;s vehicle[i].bc_pressure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="vehicle[212].air.application_time" valueReference="1071" description="Air brake: vehicle 212&apos;s time its brake application arrived (BC above the arrival threshold; -1 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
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
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies=""/>
      <Unknown index="849" dependencies=""/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies=""/>
      <Unknown index="854" dependencies=""/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies=""/>
      <Unknown index="859" dependencies=""/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies=""/>
      <Unknown index="864" dependencies=""/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies=""/>
      <Unknown index="869" dependencies=""/>
      <Unknown index="870" dependencies=""/>
      <Unknown index="871" dependencies=""/>
      <Unknown index="872" dependencies=""/>
      <Unknown index="873" dependencies=""/>
      <Unknown index="874" dependencies=""/>
      <Unknown index="875" dependencies=""/>
      <Unknown index="876" dependencies=""/>
      <Unknown index="877" dependencies=""/>
      <Unknown index="878" dependencies=""/>
      <Unknown index="879" dependencies=""/>
      <Unknown index="880" dependencies=""/>
      <Unknown index="881" dependencies=""/>
      <Unknown index="882" dependencies=""/>
      <Unknown index="883" dependencies=""/>
      <Unknown index="884" dependencies=""/>
      <Unknown index="885" dependencies=""/>
      <Unknown index="886" dependencies=""/>
      <Unknown index="887" dependencies=""/>
      <Unknown index="888" dependencies=""/>
      <Unknown index="889" dependencies=""/>
      <Unknown index="890" dependencies=""/>
      <Unknown index="891" dependencies=""/>
      <Unknown index="892" dependencies=""/>
      <Unknown index="893" dependencies=""/>
      <Unknown index="894" dependencies=""/>
      <Unknown index="895" dependencies=""/>
      <Unknown index="896" dependencies=""/>
      <Unknown index="897" dependencies=""/>
      <Unknown index="898" dependencies=""/>
      <Unknown index="899" dependencies=""/>
      <Unknown index="900" dependencies=""/>
      <Unknown index="901" dependencies=""/>
      <Unknown index="902" dependencies=""/>
      <Unknown index="903" dependencies=""/>
      <Unknown index="904" dependencies=""/>
      <Unknown index="905" dependencies=""/>
      <Unknown index="906" dependencies=""/>
      <Unknown index="907" dependencies=""/>
      <Unknown index="908" dependencies=""/>
      <Unknown index="909" dependencies=""/>
      <Unknown index="910" dependencies=""/>
      <Unknown index="911" dependencies=""/>
      <Unknown index="912" dependencies=""/>
      <Unknown index="913" dependencies=""/>
      <Unknown index="914" dependencies=""/>
      <Unknown index="915" dependencies=""/>
      <Unknown index="916" dependencies=""/>
      <Unknown index="917" dependencies=""/>
      <Unknown index="918" dependencies=""/>
      <Unknown index="919" dependencies=""/>
      <Unknown index="920" dependencies=""/>
      <Unknown index="921" dependencies=""/>
      <Unknown index="922" dependencies=""/>
      <Unknown index="923" dependencies=""/>
      <Unknown index="924" dependencies=""/>
      <Unknown index="925" dependencies=""/>
      <Unknown index="926" dependencies=""/>
      <Unknown index="927" dependencies=""/>
      <Unknown index="928" dependencies=""/>
      <Unknown index="929" dependencies=""/>
      <Unknown index="930" dependencies=""/>
      <Unknown index="931" dependencies=""/>
      <Unknown index="932" dependencies=""/>
      <Unknown index="933" dependencies=""/>
      <Unknown index="934" dependencies=""/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies=""/>
      <Unknown index="939" dependencies=""/>
      <Unknown index="940" dependencies=""/>
      <Unknown index="941" dependencies=""/>
      <Unknown index="942" dependencies=""/>
      <Unknown index="943" dependencies=""/>
      <Unknown index="944" dependencies=""/>
      <Unknown index="945" dependencies=""/>
      <Unknown index="946" dependencies=""/>
      <Unknown index="947" dependencies=""/>
      <Unknown index="948" dependencies=""/>
      <Unknown index="949" dependencies=""/>
      <Unknown index="950" dependencies=""/>
      <Unknown index="951" dependencies=""/>
      <Unknown index="952" dependencies=""/>
      <Unknown index="953" dependencies=""/>
      <Unknown index="954" dependencies=""/>
      <Unknown index="955" dependencies=""/>
      <Unknown index="956" dependencies=""/>
      <Unknown index="957" dependencies=""/>
      <Unknown index="958" dependencies=""/>
      <Unknown index="959" dependencies=""/>
      <Unknown index="960" dependencies=""/>
      <Unknown index="961" dependencies=""/>
      <Unknown index="962" dependencies=""/>
      <Unknown index="963" dependencies=""/>
      <Unknown index="964" dependencies=""/>
      <Unknown index="965" dependencies=""/>
      <Unknown index="966" dependencies=""/>
      <Unknown index="967" dependencies=""/>
      <Unknown index="968" dependencies=""/>
      <Unknown index="969" dependencies=""/>
      <Unknown index="970" dependencies=""/>
      <Unknown index="971" dependencies=""/>
      <Unknown index="972" dependencies=""/>
      <Unknown index="973" dependencies=""/>
      <Unknown index="974" dependencies=""/>
      <Unknown index="975" dependencies=""/>
      <Unknown index="976" dependencies=""/>
      <Unknown index="977" dependencies=""/>
      <Unknown index="978" dependencies=""/>
      <Unknown index="979" dependencies=""/>
      <Unknown index="980" dependencies=""/>
      <Unknown index="981" dependencies=""/>
      <Unknown index="982" dependencies=""/>
      <Unknown index="983" dependencies=""/>
      <Unknown index="984" dependencies=""/>
      <Unknown index="985" dependencies=""/>
      <Unknown index="986" dependencies=""/>
      <Unknown index="987" dependencies=""/>
      <Unknown index="988" dependencies=""/>
      <Unknown index="989" dependencies=""/>
      <Unknown index="990" dependencies=""/>
      <Unknown index="991" dependencies=""/>
      <Unknown index="992" dependencies=""/>
      <Unknown index="993" dependencies=""/>
      <Unknown index="994" dependencies=""/>
      <Unknown index="995" dependencies=""/>
      <Unknown index="996" dependencies=""/>
      <Unknown index="997" dependencies=""/>
      <Unknown index="998" dependencies=""/>
      <Unknown index="999" dependencies=""/>
      <Unknown index="1000" dependencies=""/>
      <Unknown index="1001" dependencies=""/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies=""/>
      <Unknown index="1004" dependencies=""/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies=""/>
      <Unknown index="1009" dependencies=""/>
      <Unknown index="1010" dependencies=""/>
      <Unknown index="1011" dependencies=""/>
      <Unknown index="1012" dependencies=""/>
      <Unknown index="1013" dependencies=""/>
      <Unknown index="1014" dependencies=""/>
      <Unknown index="1015" dependencies=""/>
      <Unknown index="1016" dependencies=""/>
      <Unknown index="1017" dependencies=""/>
      <Unknown index="1018" dependencies=""/>
      <Unknown index="1019" dependencies=""/>
      <Unknown index="1020" dependencies=""/>
      <Unknown index="1021" dependencies=""/>
      <Unknown index="1022" dependencies=""/>
      <Unknown index="1023" dependencies=""/>
      <Unknown index="1024" dependencies=""/>
      <Unknown index="1025" dependencies=""/>
      <Unknown index="1026" dependencies=""/>
      <Unknown index="1027" dependencies=""/>
      <Unknown index="1028" dependencies=""/>
      <Unknown index="1029" dependencies=""/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies=""/>
      <Unknown index="1034" dependencies=""/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies=""/>
      <Unknown index="1039" dependencies=""/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies=""/>
      <Unknown index="1043" dependencies=""/>
      <Unknown index="1044" dependencies=""/>
      <Unknown index="1045" dependencies=""/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies=""/>
      <Unknown index="1048" dependencies=""/>
      <Unknown index="1049" dependencies=""/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies=""/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies=""/>
      <Unknown index="1054" dependencies=""/>
      <Unknown index="1055" dependencies=""/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies=""/>
      <Unknown index="1058" dependencies=""/>
      <Unknown index="1059" dependencies=""/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies=""/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies=""/>
      <Unknown index="1064" dependencies=""/>
      <Unknown index="1065" dependencies=""/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies=""/>
      <Unknown index="1068" dependencies=""/>
      <Unknown index="1069" dependencies=""/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies=""/>
      <Unknown index="1072" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies="1"/>
      <Unknown index="14" dependencies="1"/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies="1"/>
      <Unknown index="19" dependencies="1"/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies="1"/>
      <Unknown index="24" dependencies="1"/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies="1"/>
      <Unknown index="29" dependencies="1"/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies="1"/>
      <Unknown index="34" dependencies="1"/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies="1"/>
      <Unknown index="39" dependencies="1"/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies="1"/>
      <Unknown index="44" dependencies="1"/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies="1"/>
      <Unknown index="49" dependencies="1"/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies="1"/>
      <Unknown index="54" dependencies="1"/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies="1"/>
      <Unknown index="59" dependencies="1"/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies="1"/>
      <Unknown index="64" dependencies="1"/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies="1"/>
      <Unknown index="69" dependencies="1"/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies="1"/>
      <Unknown index="74" dependencies="1"/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies="1"/>
      <Unknown index="79" dependencies="1"/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies="1"/>
      <Unknown index="84" dependencies="1"/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies="1"/>
      <Unknown index="89" dependencies="1"/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies="1"/>
      <Unknown index="94" dependencies="1"/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies="1"/>
      <Unknown index="99" dependencies="1"/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies="1"/>
      <Unknown index="104" dependencies="1"/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies="1"/>
      <Unknown index="109" dependencies="1"/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies="1"/>
      <Unknown index="114" dependencies="1"/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies="1"/>
      <Unknown index="119" dependencies="1"/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies="1"/>
      <Unknown index="124" dependencies="1"/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies="1"/>
      <Unknown index="129" dependencies="1"/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies="1"/>
      <Unknown index="134" dependencies="1"/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies="1"/>
      <Unknown index="139" dependencies="1"/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies="1"/>
      <Unknown index="144" dependencies="1"/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies="1"/>
      <Unknown index="149" dependencies="1"/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies="1"/>
      <Unknown index="154" dependencies="1"/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies="1"/>
      <Unknown index="159" dependencies="1"/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies="1"/>
      <Unknown index="164" dependencies="1"/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies="1"/>
      <Unknown index="169" dependencies="1"/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies="1"/>
      <Unknown index="174" dependencies="1"/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies="1"/>
      <Unknown index="179" dependencies="1"/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies="1"/>
      <Unknown index="184" dependencies="1"/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies="1"/>
      <Unknown index="189" dependencies="1"/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies="1"/>
      <Unknown index="194" dependencies="1"/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies="1"/>
      <Unknown index="199" dependencies="1"/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies="1"/>
      <Unknown index="204" dependencies="1"/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies="1"/>
      <Unknown index="209" dependencies="1"/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies="1"/>
      <Unknown index="214" dependencies="1"/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies="1"/>
      <Unknown index="219" dependencies="1"/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies="1"/>
      <Unknown index="224" dependencies="1"/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies="1"/>
      <Unknown index="229" dependencies="1"/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies="1"/>
      <Unknown index="234" dependencies="1"/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies="1"/>
      <Unknown index="239" dependencies="1"/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies="1"/>
      <Unknown index="244" dependencies="1"/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies="1"/>
      <Unknown index="249" dependencies="1"/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies="1"/>
      <Unknown index="254" dependencies="1"/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies="1"/>
      <Unknown index="259" dependencies="1"/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies="1"/>
      <Unknown index="264" dependencies="1"/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies="1"/>
      <Unknown index="269" dependencies="1"/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies="1"/>
      <Unknown index="274" dependencies="1"/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies="1"/>
      <Unknown index="279" dependencies="1"/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies="1"/>
      <Unknown index="284" dependencies="1"/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies="1"/>
      <Unknown index="289" dependencies="1"/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies="1"/>
      <Unknown index="294" dependencies="1"/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies="1"/>
      <Unknown index="299" dependencies="1"/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies="1"/>
      <Unknown index="304" dependencies="1"/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies="1"/>
      <Unknown index="309" dependencies="1"/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies="1"/>
      <Unknown index="314" dependencies="1"/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies="1"/>
      <Unknown index="319" dependencies="1"/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies="1"/>
      <Unknown index="324" dependencies="1"/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies="1"/>
      <Unknown index="329" dependencies="1"/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies="1"/>
      <Unknown index="334" dependencies="1"/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies="1"/>
      <Unknown index="339" dependencies="1"/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies="1"/>
      <Unknown index="344" dependencies="1"/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies="1"/>
      <Unknown index="349" dependencies="1"/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies="1"/>
      <Unknown index="354" dependencies="1"/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies="1"/>
      <Unknown index="359" dependencies="1"/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies="1"/>
      <Unknown index="364" dependencies="1"/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies="1"/>
      <Unknown index="369" dependencies="1"/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies="1"/>
      <Unknown index="374" dependencies="1"/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies="1"/>
      <Unknown index="379" dependencies="1"/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies="1"/>
      <Unknown index="384" dependencies="1"/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies="1"/>
      <Unknown index="389" dependencies="1"/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies="1"/>
      <Unknown index="394" dependencies="1"/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies="1"/>
      <Unknown index="399" dependencies="1"/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies="1"/>
      <Unknown index="404" dependencies="1"/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies="1"/>
      <Unknown index="409" dependencies="1"/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies="1"/>
      <Unknown index="414" dependencies="1"/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies="1"/>
      <Unknown index="419" dependencies="1"/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies="1"/>
      <Unknown index="424" dependencies="1"/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies="1"/>
      <Unknown index="429" dependencies="1"/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies="1"/>
      <Unknown index="434" dependencies="1"/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies="1"/>
      <Unknown index="439" dependencies="1"/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies="1"/>
      <Unknown index="444" dependencies="1"/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies="1"/>
      <Unknown index="449" dependencies="1"/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies="1"/>
      <Unknown index="454" dependencies="1"/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies="1"/>
      <Unknown index="459" dependencies="1"/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies="1"/>
      <Unknown index="464" dependencies="1"/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies="1"/>
      <Unknown index="469" dependencies="1"/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies="1"/>
      <Unknown index="474" dependencies="1"/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies="1"/>
      <Unknown index="479" dependencies="1"/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies="1"/>
      <Unknown index="484" dependencies="1"/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies="1"/>
      <Unknown index="489" dependencies="1"/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies="1"/>
      <Unknown index="494" dependencies="1"/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies="1"/>
      <Unknown index="499" dependencies="1"/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies="1"/>
      <Unknown index="504" dependencies="1"/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies="1"/>
      <Unknown index="509" dependencies="1"/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies="1"/>
      <Unknown index="514" dependencies="1"/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies="1"/>
      <Unknown index="519" dependencies="1"/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies="1"/>
      <Unknown index="524" dependencies="1"/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies="1"/>
      <Unknown index="529" dependencies="1"/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies="1"/>
      <Unknown index="534" dependencies="1"/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies="1"/>
      <Unknown index="539" dependencies="1"/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies="1"/>
      <Unknown index="544" dependencies="1"/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies="1"/>
      <Unknown index="549" dependencies="1"/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies="1"/>
      <Unknown index="554" dependencies="1"/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies="1"/>
      <Unknown index="559" dependencies="1"/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies="1"/>
      <Unknown index="564" dependencies="1"/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies="1"/>
      <Unknown index="569" dependencies="1"/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies="1"/>
      <Unknown index="574" dependencies="1"/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies="1"/>
      <Unknown index="579" dependencies="1"/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies="1"/>
      <Unknown index="584" dependencies="1"/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies="1"/>
      <Unknown index="589" dependencies="1"/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies="1"/>
      <Unknown index="594" dependencies="1"/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies="1"/>
      <Unknown index="599" dependencies="1"/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies="1"/>
      <Unknown index="604" dependencies="1"/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies="1"/>
      <Unknown index="609" dependencies="1"/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies="1"/>
      <Unknown index="614" dependencies="1"/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies="1"/>
      <Unknown index="619" dependencies="1"/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies="1"/>
      <Unknown index="624" dependencies="1"/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies="1"/>
      <Unknown index="629" dependencies="1"/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies="1"/>
      <Unknown index="634" dependencies="1"/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies="1"/>
      <Unknown index="639" dependencies="1"/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies="1"/>
      <Unknown index="644" dependencies="1"/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies="1"/>
      <Unknown index="649" dependencies="1"/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies="1"/>
      <Unknown index="654" dependencies="1"/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies="1"/>
      <Unknown index="659" dependencies="1"/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies="1"/>
      <Unknown index="664" dependencies="1"/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies="1"/>
      <Unknown index="669" dependencies="1"/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies="1"/>
      <Unknown index="674" dependencies="1"/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies="1"/>
      <Unknown index="679" dependencies="1"/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies="1"/>
      <Unknown index="684" dependencies="1"/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies="1"/>
      <Unknown index="689" dependencies="1"/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies="1"/>
      <Unknown index="694" dependencies="1"/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies="1"/>
      <Unknown index="699" dependencies="1"/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies="1"/>
      <Unknown index="704" dependencies="1"/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies="1"/>
      <Unknown index="709" dependencies="1"/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies="1"/>
      <Unknown index="714" dependencies="1"/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies="1"/>
      <Unknown index="719" dependencies="1"/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies="1"/>
      <Unknown index="724" dependencies="1"/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies="1"/>
      <Unknown index="729" dependencies="1"/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies="1"/>
      <Unknown index="734" dependencies="1"/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies="1"/>
      <Unknown index="739" dependencies="1"/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies="1"/>
      <Unknown index="744" dependencies="1"/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies="1"/>
      <Unknown index="749" dependencies="1"/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies="1"/>
      <Unknown index="754" dependencies="1"/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies="1"/>
      <Unknown index="759" dependencies="1"/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies="1"/>
      <Unknown index="764" dependencies="1"/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies="1"/>
      <Unknown index="769" dependencies="1"/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies="1"/>
      <Unknown index="774" dependencies="1"/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies="1"/>
      <Unknown index="779" dependencies="1"/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies="1"/>
      <Unknown index="784" dependencies="1"/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies="1"/>
      <Unknown index="789" dependencies="1"/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies="1"/>
      <Unknown index="794" dependencies="1"/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies="1"/>
      <Unknown index="799" dependencies="1"/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies="1"/>
      <Unknown index="804" dependencies="1"/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies="1"/>
      <Unknown index="809" dependencies="1"/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies="1"/>
      <Unknown index="814" dependencies="1"/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies="1"/>
      <Unknown index="819" dependencies="1"/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies="1"/>
      <Unknown index="824" dependencies="1"/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies="1"/>
      <Unknown index="829" dependencies="1"/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies="1"/>
      <Unknown index="834" dependencies="1"/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies="1"/>
      <Unknown index="839" dependencies="1"/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies="1"/>
      <Unknown index="844" dependencies="1"/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies="1"/>
      <Unknown index="849" dependencies="1"/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies="1"/>
      <Unknown index="854" dependencies="1"/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies="1"/>
      <Unknown index="859" dependencies="1"/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies="1"/>
      <Unknown index="864" dependencies="1"/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies="1"/>
      <Unknown index="869" dependencies="1"/>
      <Unknown index="870" dependencies=""/>
      <Unknown index="871" dependencies=""/>
      <Unknown index="872" dependencies=""/>
      <Unknown index="873" dependencies="1"/>
      <Unknown index="874" dependencies="1"/>
      <Unknown index="875" dependencies=""/>
      <Unknown index="876" dependencies=""/>
      <Unknown index="877" dependencies=""/>
      <Unknown index="878" dependencies="1"/>
      <Unknown index="879" dependencies="1"/>
      <Unknown index="880" dependencies=""/>
      <Unknown index="881" dependencies=""/>
      <Unknown index="882" dependencies=""/>
      <Unknown index="883" dependencies="1"/>
      <Unknown index="884" dependencies="1"/>
      <Unknown index="885" dependencies=""/>
      <Unknown index="886" dependencies=""/>
      <Unknown index="887" dependencies=""/>
      <Unknown index="888" dependencies="1"/>
      <Unknown index="889" dependencies="1"/>
      <Unknown index="890" dependencies=""/>
      <Unknown index="891" dependencies=""/>
      <Unknown index="892" dependencies=""/>
      <Unknown index="893" dependencies="1"/>
      <Unknown index="894" dependencies="1"/>
      <Unknown index="895" dependencies=""/>
      <Unknown index="896" dependencies=""/>
      <Unknown index="897" dependencies=""/>
      <Unknown index="898" dependencies="1"/>
      <Unknown index="899" dependencies="1"/>
      <Unknown index="900" dependencies=""/>
      <Unknown index="901" dependencies=""/>
      <Unknown index="902" dependencies=""/>
      <Unknown index="903" dependencies="1"/>
      <Unknown index="904" dependencies="1"/>
      <Unknown index="905" dependencies=""/>
      <Unknown index="906" dependencies=""/>
      <Unknown index="907" dependencies=""/>
      <Unknown index="908" dependencies="1"/>
      <Unknown index="909" dependencies="1"/>
      <Unknown index="910" dependencies=""/>
      <Unknown index="911" dependencies=""/>
      <Unknown index="912" dependencies=""/>
      <Unknown index="913" dependencies="1"/>
      <Unknown index="914" dependencies="1"/>
      <Unknown index="915" dependencies=""/>
      <Unknown index="916" dependencies=""/>
      <Unknown index="917" dependencies=""/>
      <Unknown index="918" dependencies="1"/>
      <Unknown index="919" dependencies="1"/>
      <Unknown index="920" dependencies=""/>
      <Unknown index="921" dependencies=""/>
      <Unknown index="922" dependencies=""/>
      <Unknown index="923" dependencies="1"/>
      <Unknown index="924" dependencies="1"/>
      <Unknown index="925" dependencies=""/>
      <Unknown index="926" dependencies=""/>
      <Unknown index="927" dependencies=""/>
      <Unknown index="928" dependencies="1"/>
      <Unknown index="929" dependencies="1"/>
      <Unknown index="930" dependencies=""/>
      <Unknown index="931" dependencies=""/>
      <Unknown index="932" dependencies=""/>
      <Unknown index="933" dependencies="1"/>
      <Unknown index="934" dependencies="1"/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies="1"/>
      <Unknown index="939" dependencies="1"/>
      <Unknown index="940" dependencies=""/>
      <Unknown index="941" dependencies=""/>
      <Unknown index="942" dependencies=""/>
      <Unknown index="943" dependencies="1"/>
      <Unknown index="944" dependencies="1"/>
      <Unknown index="945" dependencies=""/>
      <Unknown index="946" dependencies=""/>
      <Unknown index="947" dependencies=""/>
      <Unknown index="948" dependencies="1"/>
      <Unknown index="949" dependencies="1"/>
      <Unknown index="950" dependencies=""/>
      <Unknown index="951" dependencies=""/>
      <Unknown index="952" dependencies=""/>
      <Unknown index="953" dependencies="1"/>
      <Unknown index="954" dependencies="1"/>
      <Unknown index="955" dependencies=""/>
      <Unknown index="956" dependencies=""/>
      <Unknown index="957" dependencies=""/>
      <Unknown index="958" dependencies="1"/>
      <Unknown index="959" dependencies="1"/>
      <Unknown index="960" dependencies=""/>
      <Unknown index="961" dependencies=""/>
      <Unknown index="962" dependencies=""/>
      <Unknown index="963" dependencies="1"/>
      <Unknown index="964" dependencies="1"/>
      <Unknown index="965" dependencies=""/>
      <Unknown index="966" dependencies=""/>
      <Unknown index="967" dependencies=""/>
      <Unknown index="968" dependencies="1"/>
      <Unknown index="969" dependencies="1"/>
      <Unknown index="970" dependencies=""/>
      <Unknown index="971" dependencies=""/>
      <Unknown index="972" dependencies=""/>
      <Unknown index="973" dependencies="1"/>
      <Unknown index="974" dependencies="1"/>
      <Unknown index="975" dependencies=""/>
      <Unknown index="976" dependencies=""/>
      <Unknown index="977" dependencies=""/>
      <Unknown index="978" dependencies="1"/>
      <Unknown index="979" dependencies="1"/>
      <Unknown index="980" dependencies=""/>
      <Unknown index="981" dependencies=""/>
      <Unknown index="982" dependencies=""/>
      <Unknown index="983" dependencies="1"/>
      <Unknown index="984" dependencies="1"/>
      <Unknown index="985" dependencies=""/>
      <Unknown index="986" dependencies=""/>
      <Unknown index="987" dependencies=""/>
      <Unknown index="988" dependencies="1"/>
      <Unknown index="989" dependencies="1"/>
      <Unknown index="990" dependencies=""/>
      <Unknown index="991" dependencies=""/>
      <Unknown index="992" dependencies=""/>
      <Unknown index="993" dependencies="1"/>
      <Unknown index="994" dependencies="1"/>
      <Unknown index="995" dependencies=""/>
      <Unknown index="996" dependencies=""/>
      <Unknown index="997" dependencies=""/>
      <Unknown index="998" dependencies="1"/>
      <Unknown index="999" dependencies="1"/>
      <Unknown index="1000" dependencies=""/>
      <Unknown index="1001" dependencies=""/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies="1"/>
      <Unknown index="1004" dependencies="1"/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies="1"/>
      <Unknown index="1009" dependencies="1"/>
      <Unknown index="1010" dependencies=""/>
      <Unknown index="1011" dependencies=""/>
      <Unknown index="1012" dependencies=""/>
      <Unknown index="1013" dependencies="1"/>
      <Unknown index="1014" dependencies="1"/>
      <Unknown index="1015" dependencies=""/>
      <Unknown index="1016" dependencies=""/>
      <Unknown index="1017" dependencies=""/>
      <Unknown index="1018" dependencies="1"/>
      <Unknown index="1019" dependencies="1"/>
      <Unknown index="1020" dependencies=""/>
      <Unknown index="1021" dependencies=""/>
      <Unknown index="1022" dependencies=""/>
      <Unknown index="1023" dependencies="1"/>
      <Unknown index="1024" dependencies="1"/>
      <Unknown index="1025" dependencies=""/>
      <Unknown index="1026" dependencies=""/>
      <Unknown index="1027" dependencies=""/>
      <Unknown index="1028" dependencies="1"/>
      <Unknown index="1029" dependencies="1"/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies="1"/>
      <Unknown index="1034" dependencies="1"/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies="1"/>
      <Unknown index="1039" dependencies="1"/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies=""/>
      <Unknown index="1043" dependencies="1"/>
      <Unknown index="1044" dependencies="1"/>
      <Unknown index="1045" dependencies=""/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies=""/>
      <Unknown index="1048" dependencies="1"/>
      <Unknown index="1049" dependencies="1"/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies=""/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies="1"/>
      <Unknown index="1054" dependencies="1"/>
      <Unknown index="1055" dependencies=""/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies=""/>
      <Unknown index="1058" dependencies="1"/>
      <Unknown index="1059" dependencies="1"/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies=""/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies="1"/>
      <Unknown index="1064" dependencies="1"/>
      <Unknown index="1065" dependencies=""/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies=""/>
      <Unknown index="1068" dependencies="1"/>
      <Unknown index="1069" dependencies="1"/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies=""/>
      <Unknown index="1072" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
