<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU StepLimits (step_limits.cpp): x' = u; ends the simulation after
     terminate_after steps or at terminate_at; discards steps longer than
     max_step_size. Written by hand, as a third-party FMU's would be. -->
<fmiModelDescription fmiVersion="2.0" modelName="StepLimits"
    guid="{5b0f3c2e-8d4a-4c71-9e36-step-limits-01}" description="termination and discard test FMU"
    generationTool="hand-written (flexflight tests)" variableNamingConvention="structured"
    numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="StepLimits" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="false"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="terminate_at" valueReference="0" causality="parameter"
        variability="fixed" initial="exact" description="end the simulation at this time (&lt; 0: never)">
      <Real start="-1"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="max_step_size" valueReference="1" causality="parameter"
        variability="fixed" initial="exact" description="discard longer steps (0: none)">
      <Real start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="u" valueReference="2" causality="input" variability="continuous">
      <Real start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="x" valueReference="3" causality="output" variability="continuous"
        initial="calculated" description="integral of u"><Real/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="clock" valueReference="4" causality="output"
        variability="continuous" initial="calculated" description="time reached"><Real/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="terminate_after" valueReference="0" causality="parameter"
        variability="fixed" initial="exact" description="end the simulation after this many steps (0: never)">
      <Integer start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="count" valueReference="1" causality="output"
        variability="discrete" initial="calculated" description="steps completed"><Integer/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="discards" valueReference="2" causality="output"
        variability="discrete" initial="calculated" description="steps discarded"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
