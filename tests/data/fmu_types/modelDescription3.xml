<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="types3" instantiationToken="{6f1d2a7e-3b9c-4e0f-8d21-5a7c9e0b4f13}"
  description="A variable of every FMI 3.0 scalar type (divesim test FMU)">
  <ModelExchange modelIdentifier="types3"/>
  <CoSimulation modelIdentifier="types3" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float32 name="x32" valueReference="1" causality="input" start="0"/>
    <Int8 name="i8" valueReference="2" causality="input" variability="discrete" start="0"/>
    <UInt8 name="u8" valueReference="3" causality="input" variability="discrete" start="0"/>
    <Int16 name="i16" valueReference="4" causality="input" variability="discrete" start="0"/>
    <UInt16 name="u16" valueReference="5" causality="input" variability="discrete" start="0"/>
    <Int32 name="i32" valueReference="6" causality="input" variability="discrete" start="0"/>
    <UInt32 name="u32" valueReference="7" causality="input" variability="discrete" start="0"/>
    <Int64 name="i64" valueReference="8" causality="input" variability="discrete" start="0"/>
    <UInt64 name="u64" valueReference="9" causality="input" variability="discrete" start="0"/>
    <Boolean name="flag" valueReference="10" causality="input" variability="discrete" start="false"/>
    <String name="text" valueReference="11" causality="input" variability="discrete"><Start value=""/></String>
    <Binary name="blob" valueReference="12" causality="input" variability="discrete"><Start value=""/></Binary>
    <Int16 name="gain" valueReference="13" causality="parameter" variability="fixed" start="1"/>
    <String name="name" valueReference="14" causality="parameter" variability="fixed"><Start value="x"/></String>
    <Binary name="key" valueReference="15" causality="parameter" variability="fixed"><Start value="0a0b"/></Binary>
    <Float64 name="s" valueReference="20" causality="output" variability="continuous" initial="exact" start="0"/>
    <Float64 name="der(s)" valueReference="21" causality="local" variability="continuous" derivative="20"/>
    <Float32 name="y32" valueReference="22" causality="output"/>
    <Float64 name="sum" valueReference="23" causality="output" variability="discrete"/>
    <Int8 name="o_i8" valueReference="24" causality="output" variability="discrete"/>
    <UInt64 name="o_u64" valueReference="25" causality="output" variability="discrete"/>
    <Boolean name="o_flag" valueReference="26" causality="output" variability="discrete"/>
    <UInt32 name="plen" valueReference="27" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="22" dependencies="1"/>
    <Output valueReference="23" dependencies="2 3 4 5 6 7 8 9 10"/>
    <Output valueReference="24" dependencies="2"/>
    <Output valueReference="25" dependencies="9"/>
    <Output valueReference="26" dependencies="10"/>
    <Output valueReference="27" dependencies=""/>
    <ContinuousStateDerivative valueReference="21"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
  </ModelStructure>
</fmiModelDescription>
