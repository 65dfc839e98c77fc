<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="relay" instantiationToken="{3d0b7c52-9a41-4c6e-b8f2-71e5a0c4d9b6}"
  description="A relay asking for step events (divesim test FMU)">
  <ModelExchange modelIdentifier="relay"/>
  <ModelVariables>
    <Float64 name="time" valueReference="11" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" causality="output" variability="continuous" initial="exact" start="0"/>
    <Float64 name="der(x)" valueReference="1" causality="local" variability="continuous" derivative="0"/>
    <Float64 name="u" valueReference="2" causality="input" variability="continuous" start="1"/>
    <Float64 name="s" valueReference="3" causality="output" variability="discrete"/>
    <Float64 name="hi" valueReference="4" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="lo" valueReference="5" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="reset" valueReference="6" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="tick" valueReference="7" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="stop_after" valueReference="8" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="ticks" valueReference="9" causality="output" variability="discrete"/>
    <Float64 name="switches" valueReference="10" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <ContinuousStateDerivative valueReference="1"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
  </ModelStructure>
</fmiModelDescription>
