<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HeadNeck" instantiationToken="{ba990626-b26f-e5fb-6316-d0d654d60aec}" description="Head-neck model for rear-impact (whiplash) simulation after Himmetoglu et al. 2007 (Proc. IMechE Part D 221): head, seven cervical vertebrae and T1 as a planar chain with non-linear joint stiffness and time-varying muscle damping, driven by T1 accelerations" author="headneck project" version="0.1.0" copyright="headneck project contributors" license="MIT" generationTool="headneck 0.1.0 (src/fmi3/description.rs)" generationDateAndTime="2026-12-14T00:00:00Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HeadNeck" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="m2/s2">
      <BaseUnit m="2" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="N.m/rad2">
      <BaseUnit kg="1" m="2" s="-2" rad="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="AngularAcceleration" quantity="AngularAcceleration" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64Type name="Length" quantity="Length" unit="m" displayUnit="mm"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2" displayUnit="g"/>
    <Float64Type name="NeckInjuryCriterion" quantity="NeckInjuryCriterion" unit="m2/s2"/>
    <Float64Type name="Time" quantity="Time" unit="s" displayUnit="ms"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="RotationalDamping" quantity="RotationalDampingConstant" unit="N.m.s/rad"/>
    <Float64Type name="InverseAngle" quantity="InverseAngle" unit="1/rad"/>
    <Float64Type name="EndRangeStiffness" quantity="EndRangeStiffness" unit="N.m/rad2"/>
    <Float64Type name="TranslationalStiffness" quantity="TranslationalSpringConstant" unit="N/m"/>
    <Float64Type name="ContactDamping" quantity="ContactDamping" unit="N.s/m2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events: instantiation, initialization, reset, state save and restore"/>
    <Category name="logStatusWarning" description="Messages returned with fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages returned with fmi2Discard: a step the physics could not complete, a rejected value"/>
    <Category name="logStatusError" description="Messages returned with fmi2Error: illegal calls and arguments, invalid parameters"/>
    <Category name="logStatusFatal" description="Messages returned with fmi2Fatal: internal errors"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.3" tolerance="0.000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="T1.ax" valueReference="1" description="T1 origin linear acceleration along the sled x axis (anterior +), added to the built-in pulse" causality="input" variability="continuous" declaredType="Acceleration" start="0"/>
    <Float64 name="T1.az" valueReference="2" description="T1 origin linear acceleration along the sled z axis (up +)" causality="input" variability="continuous" declaredType="Acceleration" start="0"/>
    <Float64 name="T1.alpha" valueReference="3" description="T1 angular acceleration relative to the sled, extension + (rearward rotation, nose up)" causality="input" variability="continuous" declaredType="AngularAcceleration" start="0"/>
    <Float64 name="T1.pulseScale" valueReference="14" description="Factor on the built-in pulse (1: as the pulse parameter says; a partner that drives T1 itself sends 0, so the pulse is not applied twice)" causality="input" variability="continuous" start="1"/>
    <Float64 name="head.contact.Fx" valueReference="4" description="External force on the head at its contact point along the sled x axis (anterior +), for a partner with its own contact model; added to the head restraint's" causality="input" variability="continuous" declaredType="Force" start="0"/>
    <Float64 name="head.contact.Fz" valueReference="5" description="External force on the head at its contact point along the sled z axis (up +)" causality="input" variability="continuous" declaredType="Force" start="0"/>
    <Float64 name="headRestraint.x" valueReference="6" description="A point of the head restraint's face relative to the T1 origin, along the T1 x axis (anterior +)" causality="input" variability="continuous" declaredType="Length" start="0"/>
    <Float64 name="headRestraint.z" valueReference="7" description="A point of the head restraint's face relative to the T1 origin, along the T1 z axis (up +)" causality="input" variability="continuous" declaredType="Length" start="0"/>
    <Float64 name="headRestraint.angle" valueReference="8" description="Angle of the face's normal (pointing at the head) from the T1 x axis, extension +" causality="input" variability="continuous" declaredType="Angle" start="0"/>
    <Float64 name="headRestraint.vx" valueReference="9" description="Velocity of the face point relative to T1, along the T1 x axis" causality="input" variability="continuous" declaredType="Velocity" start="0"/>
    <Float64 name="headRestraint.vz" valueReference="10" description="Velocity of the face point relative to T1, along the T1 z axis" causality="input" variability="continuous" declaredType="Velocity" start="0"/>
    <Float64 name="headRestraint.omega" valueReference="11" description="Angular velocity of the face relative to T1, extension +" causality="input" variability="continuous" declaredType="AngularVelocity" start="0"/>
    <Float64 name="headRestraint.contactStiffness" valueReference="12" description="Penalty stiffness k of the contact of the face with the back of the head (the circle of head.radius around the contact point); 0 (default) with contactDamping 0: no head restraint" causality="input" variability="continuous" declaredType="TranslationalStiffness" start="0"/>
    <Float64 name="headRestraint.contactDamping" valueReference="13" description="Hunt-Crossley damping d of the contact: force = penetration x (k + d x penetration rate), never pulling" causality="input" variability="continuous" declaredType="ContactDamping" start="0"/>
    <Float64 name="stiffness.scale" valueReference="100" description="Scale s on the joint stiffness curve (the paper's 0.75 for volunteers)" causality="parameter" variability="fixed" initial="exact" min="0" max="10" start="0.75"/>
    <Float64 name="stiffness.flexion.a" valueReference="101" description="a_f of M(q) = a_f (exp(b_f q) - 1), flexion (q &gt;= 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Torque" min="0" max="1000" start="0.4245110000616569"/>
    <Float64 name="stiffness.flexion.b" valueReference="102" description="b_f of M(q) = a_f (exp(b_f q) - 1), flexion" causality="parameter" variability="fixed" initial="exact" declaredType="InverseAngle" min="0.001" max="200" start="11.079880655000535"/>
    <Float64 name="stiffness.extension.a" valueReference="103" description="a_e of M(q) = -a_e (exp(-b_e q) - 1), extension (q &lt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Torque" min="0" max="1000" start="14.904595414726018"/>
    <Float64 name="stiffness.extension.b" valueReference="104" description="b_e of M(q) = -a_e (exp(-b_e q) - 1), extension" causality="parameter" variability="fixed" initial="exact" declaredType="InverseAngle" min="0.001" max="200" start="1.2415682963563963"/>
    <Float64 name="damping.passive" valueReference="105" description="Joint damping without muscle activity, c_passive" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalDamping" min="0" max="100" start="0.7524480223141776"/>
    <Float64 name="damping.peak" valueReference="106" description="Joint damping at full muscle activity, c_peak" causality="parameter" variability="fixed" initial="exact" declaredType="RotationalDamping" min="0" max="100" start="16.09294195648983"/>
    <Float64 name="damping.tOn" valueReference="107" description="Muscle activity starts rising, after tImpact" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0" max="10" start="0.075"/>
    <Float64 name="damping.tPeak" valueReference="108" description="Muscle activity reaches its peak, after tImpact" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0" max="10" start="0.1"/>
    <Float64 name="damping.tHold" valueReference="109" description="Muscle activity starts falling, after tImpact" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0" max="10" start="0.15"/>
    <Float64 name="damping.tOff" valueReference="110" description="Muscle activity is back to passive, after tImpact" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0" max="10" start="0.25"/>
    <Float64 name="tImpact" valueReference="111" description="Time origin of the damping phases" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="-1000" max="1000" start="0"/>
    <Float64 name="gravity" valueReference="112" description="Gravitational acceleration along -z of the sled frame (0: gravity off)" causality="parameter" variability="fixed" initial="exact" declaredType="Acceleration" min="0" max="100" start="9.81"/>
    <Float64 name="sledPitch" valueReference="113" description="Nose-up tilt of the sled x axis against the horizontal" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="T1.angle0" valueReference="114" description="Initial T1 rotation relative to the sled, extension +" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="NIC.window" valueReference="115" description="NICmax is the maximum of NIC over 0 &lt;= t &lt;= NIC.window" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.000001" max="10" start="0.15"/>
    <Float64 name="jointAngleLimit" valueReference="116" description="Plausibility limit: a joint rotating further (either way) ends the step with fmi2Discard" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.01" max="3.141592653589793" start="1.5707963267948966"/>
    <Int32 name="pulse" valueReference="117" description="Built-in T1 x-acceleration pulse added to T1.ax: 0 none, 1 Stemper et al. 2004 1.83 m/s, 2 Stemper et al. 2004 2.58 m/s" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="2"/>
    <Boolean name="muscleActivity" valueReference="118" description="Time-varying muscle damping on; false: damping is damping.passive throughout (cadaver, relaxed)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="gravityPreload" valueReference="119" description="Preload the joints so the initial posture is a static equilibrium under gravity (muscle tone)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="paperModel" valueReference="120" description="Exactly the paper's joint law (spring, damper, preload), without the muscle tone and the end-range stiffening" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="posture.toneFactor" valueReference="121" description="Muscle tone holding the posture, as a multiple of gravity's destabilizing stiffness (acts with muscleActivity; &gt; 1: stable)" causality="parameter" variability="fixed" initial="exact" min="0" max="100" start="2.859713173826009"/>
    <Boolean name="stiffness.levelSpecific" valueReference="123" description="Scale each joint's stiffness curve by the mean range of motion over its own (joint[n].rom.*), so less mobile joints are stiffer; false: the same curve at every joint" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="stiffness.flexion.subaxialFactor" valueReference="129" description="With stiffness.levelSpecific: factor on the flexion weight of the subaxial joints C2-C3 ... C7-T1 (joint[3] ... joint[8]) over their extension weight; 1: the same weight both ways" causality="parameter" variability="fixed" initial="exact" min="0.01" max="100" start="1.8553038334773735"/>
    <Float64 name="rom.onset" valueReference="124" description="Fraction f of each joint's range of motion where the end-range stiffening begins" causality="parameter" variability="fixed" initial="exact" min="0.01" max="1" start="0.8991029071371299"/>
    <Float64 name="head.contact.px" valueReference="125" description="Contact point of head.contact.F* in the head frame, x (anterior +) from the occipital condyles; default: the back of the head at the head CG's height (an estimate)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="-0.3" max="0.3" start="0.027"/>
    <Float64 name="head.contact.pz" valueReference="126" description="Contact point of head.contact.F* in the head frame, z (up +) from the occipital condyles" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="-0.3" max="0.3" start="0.043"/>
    <Float64 name="head.contact.threshold" valueReference="127" description="A contact force of at least this magnitude is head contact, for head.contact.tStart and tEnd" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0" max="100000" start="5"/>
    <Float64 name="head.radius" valueReference="128" description="Radius of the back of the head around its contact point: the head restraint touches this circle and pushes along the normal through its center (keep it equal to TorsoSeat's head.radius)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.01" max="0.3" start="0.0985"/>
    <Float64 name="rom.endStiffness" valueReference="122" description="k of the end-range torque -k (|q| - f range)^2 towards the end of a joint's range of motion" causality="parameter" variability="fixed" initial="exact" declaredType="EndRangeStiffness" min="0" max="10000000" start="103771.22975462349"/>
    <Float64 name="joint[1].rom.extension" valueReference="141" description="Physiological extension range of joint 1 (C1/C0): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.4363323129985824"/>
    <Float64 name="joint[1].rom.flexion" valueReference="161" description="Physiological flexion range of joint 1 (C1/C0): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.4363323129985824"/>
    <Float64 name="joint[2].rom.extension" valueReference="142" description="Physiological extension range of joint 2 (C2/C1): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.3490658503988659"/>
    <Float64 name="joint[2].rom.flexion" valueReference="162" description="Physiological flexion range of joint 2 (C2/C1): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.3490658503988659"/>
    <Float64 name="joint[3].rom.extension" valueReference="143" description="Physiological extension range of joint 3 (C3/C2): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.17453292519943295"/>
    <Float64 name="joint[3].rom.flexion" valueReference="163" description="Physiological flexion range of joint 3 (C3/C2): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.17453292519943295"/>
    <Float64 name="joint[4].rom.extension" valueReference="144" description="Physiological extension range of joint 4 (C4/C3): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.2617993877991494"/>
    <Float64 name="joint[4].rom.flexion" valueReference="164" description="Physiological flexion range of joint 4 (C4/C3): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.2617993877991494"/>
    <Float64 name="joint[5].rom.extension" valueReference="145" description="Physiological extension range of joint 5 (C5/C4): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.3490658503988659"/>
    <Float64 name="joint[5].rom.flexion" valueReference="165" description="Physiological flexion range of joint 5 (C5/C4): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.3490658503988659"/>
    <Float64 name="joint[6].rom.extension" valueReference="146" description="Physiological extension range of joint 6 (C6/C5): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.3490658503988659"/>
    <Float64 name="joint[6].rom.flexion" valueReference="166" description="Physiological flexion range of joint 6 (C6/C5): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.3490658503988659"/>
    <Float64 name="joint[7].rom.extension" valueReference="147" description="Physiological extension range of joint 7 (C7/C6): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.29670597283903605"/>
    <Float64 name="joint[7].rom.flexion" valueReference="167" description="Physiological flexion range of joint 7 (C7/C6): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.29670597283903605"/>
    <Float64 name="joint[8].rom.extension" valueReference="148" description="Physiological extension range of joint 8 (T1/C7): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.15707963267948966"/>
    <Float64 name="joint[8].rom.flexion" valueReference="168" description="Physiological flexion range of joint 8 (T1/C7): past it the joint stiffens and ROM.exceeded latches" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" min="0.001" max="3.141592653589793" start="0.15707963267948966"/>
    <Float64 name="T1.x" valueReference="200" description="T1 origin displacement along the sled x axis" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="T1.z" valueReference="201" description="T1 origin displacement along the sled z axis" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="T1.angle" valueReference="202" description="T1 rotation relative to the sled, extension +; starts at T1.angle0" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="head.x" valueReference="203" description="Head CG displacement along the sled x axis" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="head.z" valueReference="204" description="Head CG displacement along the sled z axis" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="head.angle" valueReference="205" description="Head rotation relative to the sled, extension +; starts at T1.angle0" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="head.angleRelT1" valueReference="206" description="Head rotation relative to T1, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="OC.xRelT1" valueReference="207" description="Occipital condyle displacement relative to T1 along the T1 x axis (retraction: &lt; 0)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="OC.zRelT1" valueReference="208" description="Occipital condyle displacement relative to T1 along the T1 z axis" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="head.ax" valueReference="209" description="Head CG linear acceleration along the head x axis (accelerometer reading without gravity)" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="head.az" valueReference="210" description="Head CG linear acceleration along the head z axis (accelerometer reading without gravity)" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="head.omega" valueReference="211" description="Head angular velocity relative to the sled, extension +" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="head.alpha" valueReference="212" description="Head angular acceleration relative to the sled, extension +" causality="output" variability="continuous" initial="calculated" declaredType="AngularAcceleration"/>
    <Float64 name="damping.coefficient" valueReference="213" description="Joint damping coefficient c(t) now" causality="output" variability="continuous" initial="calculated" declaredType="RotationalDamping"/>
    <Float64 name="upperNeck.Fx" valueReference="214" description="Force of C1 on the head at the OC along the head x axis (&gt; 0: the neck pushes the head anteriorly)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="upperNeck.Fz" valueReference="215" description="Force of C1 on the head at the OC along the head z axis, tension + (the neck pulls the head inferiorly)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="upperNeck.My" valueReference="216" description="Moment of C1 on the head, extension + (&gt; 0: flexion loading of the neck); equals joint[1].torque" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="lowerNeck.Fx" valueReference="217" description="Force of T1 on C7 at the T1/C7 joint along the T1 x axis (&gt; 0 anterior); its negative is the load on T1" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="lowerNeck.Fz" valueReference="218" description="Force of T1 on C7 along the T1 z axis, tension +" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="lowerNeck.My" valueReference="219" description="Moment of T1 on C7, extension +; equals joint[8].torque" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="NIC" valueReference="220" description="NIC(t) = 0.2 m a_rel + v_rel^2, a_rel = T1 minus OC x-acceleration along T1 x (Bostrom et al. 1996), unfiltered" causality="output" variability="continuous" initial="calculated" declaredType="NeckInjuryCriterion"/>
    <Float64 name="NICmax" valueReference="221" description="Running maximum of NIC over 0 &lt;= t &lt;= NIC.window, over the integrator's internal steps" causality="output" variability="continuous" initial="calculated" declaredType="NeckInjuryCriterion"/>
    <Float64 name="Nkm.NFA" valueReference="222" description="Running maximum of |Fx|/845 N + |My|/88.1 N.m while My &gt; 0 (flexion) and Fx &gt; 0 (anterior), upper neck (Schmitt et al. 2002), over internal steps and the load-case boundaries crossed between them" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="Nkm.NFP" valueReference="223" description="Running maximum of |Fx|/845 N + |My|/88.1 N.m while My &gt; 0 (flexion) and Fx &lt; 0 (posterior), upper neck, over internal steps and the load-case boundaries between them" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="Nkm.NEA" valueReference="224" description="Running maximum of |Fx|/845 N + |My|/47.5 N.m while My &lt; 0 (extension) and Fx &gt; 0 (anterior), upper neck, over internal steps and the load-case boundaries between them" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="Nkm.NEP" valueReference="225" description="Running maximum of |Fx|/845 N + |My|/47.5 N.m while My &lt; 0 (extension) and Fx &lt; 0 (posterior), upper neck, over internal steps and the load-case boundaries between them" causality="output" variability="continuous" initial="calculated"/>
    <Boolean name="ROM.exceeded" valueReference="226" description="Latched true once any joint has passed its physiological range of motion (logged once as a warning): the response is in the injury range" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="head.contact.x" valueReference="227" description="Displacement of the head's contact point along the sled x axis from its initial position" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="head.contact.z" valueReference="228" description="Displacement of the head's contact point along the sled z axis from its initial position" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="head.contact.vx" valueReference="229" description="Velocity of the head's contact point along the sled x axis" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="head.contact.vz" valueReference="230" description="Velocity of the head's contact point along the sled z axis" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="head.contact.work" valueReference="231" description="Work of the forces on the head's contact point (head.contact.F* and the head restraint's) on the head-neck chain relative to T1 since the start, J" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="head.contact.tStart" valueReference="232" description="Start of the first head contact (T-HRC start): when the force on the head's contact point (head.contact.F* plus the head restraint's) first reaches head.contact.threshold (interpolated between accepted points in Co-Simulation); -1 before it" causality="output" variability="continuous" initial="calculated" declaredType="Time"/>
    <Float64 name="head.contact.tEnd" valueReference="233" description="End of the first head contact (T-HRC end): when |head.contact.F| first falls below the threshold after tStart (interpolated likewise); -1 before it (and while the first contact lasts); later contacts do not change it" causality="output" variability="continuous" initial="calculated" declaredType="Time"/>
    <Float64 name="headRestraint.Fx" valueReference="234" description="Force of the head on the head restraint along the T1 x axis (the negative of the restraint's push on the head)" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="headRestraint.Fz" valueReference="235" description="Force of the head on the head restraint along the T1 z axis" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="headRestraint.My" valueReference="236" description="Moment of the head's force on the restraint about the face point headRestraint.x/z, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="headRestraint.gap" valueReference="237" description="Gap from the back of the head (the circle of head.radius) to the head restraint's face along its normal (&lt; 0: compressed)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="joint[1].angle" valueReference="301" description="Rotation of the upper body relative to the lower body at joint 1 (C1/C0, the occipital condyles), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[1].torque" valueReference="321" description="Total joint torque on the upper body at joint 1 (C1/C0, the occipital condyles): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="joint[2].angle" valueReference="302" description="Rotation of the upper body relative to the lower body at joint 2 (C2/C1), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[2].torque" valueReference="322" description="Total joint torque on the upper body at joint 2 (C2/C1): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="joint[3].angle" valueReference="303" description="Rotation of the upper body relative to the lower body at joint 3 (C3/C2), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[3].torque" valueReference="323" description="Total joint torque on the upper body at joint 3 (C3/C2): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="joint[4].angle" valueReference="304" description="Rotation of the upper body relative to the lower body at joint 4 (C4/C3), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[4].torque" valueReference="324" description="Total joint torque on the upper body at joint 4 (C4/C3): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="joint[5].angle" valueReference="305" description="Rotation of the upper body relative to the lower body at joint 5 (C5/C4), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[5].torque" valueReference="325" description="Total joint torque on the upper body at joint 5 (C5/C4): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="joint[6].angle" valueReference="306" description="Rotation of the upper body relative to the lower body at joint 6 (C6/C5), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[6].torque" valueReference="326" description="Total joint torque on the upper body at joint 6 (C6/C5): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="joint[7].angle" valueReference="307" description="Rotation of the upper body relative to the lower body at joint 7 (C7/C6), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[7].torque" valueReference="327" description="Total joint torque on the upper body at joint 7 (C7/C6): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="joint[8].angle" valueReference="308" description="Rotation of the upper body relative to the lower body at joint 8 (T1/C7), extension +; 0 in the initial posture" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="joint[8].torque" valueReference="328" description="Total joint torque on the upper body at joint 8 (T1/C7): spring + damper + gravity preload, extension +" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200"/>
    <Output valueReference="201"/>
    <Output valueReference="202"/>
    <Output valueReference="203"/>
    <Output valueReference="204"/>
    <Output valueReference="205"/>
    <Output valueReference="206"/>
    <Output valueReference="207"/>
    <Output valueReference="208"/>
    <Output valueReference="209"/>
    <Output valueReference="210"/>
    <Output valueReference="211"/>
    <Output valueReference="212"/>
    <Output valueReference="213"/>
    <Output valueReference="214"/>
    <Output valueReference="215"/>
    <Output valueReference="216"/>
    <Output valueReference="217"/>
    <Output valueReference="218"/>
    <Output valueReference="219"/>
    <Output valueReference="220"/>
    <Output valueReference="221"/>
    <Output valueReference="222"/>
    <Output valueReference="223"/>
    <Output valueReference="224"/>
    <Output valueReference="225"/>
    <Output valueReference="226"/>
    <Output valueReference="227"/>
    <Output valueReference="228"/>
    <Output valueReference="229"/>
    <Output valueReference="230"/>
    <Output valueReference="231"/>
    <Output valueReference="232"/>
    <Output valueReference="233"/>
    <Output valueReference="234"/>
    <Output valueReference="235"/>
    <Output valueReference="236"/>
    <Output valueReference="237"/>
    <Output valueReference="301"/>
    <Output valueReference="321"/>
    <Output valueReference="302"/>
    <Output valueReference="322"/>
    <Output valueReference="303"/>
    <Output valueReference="323"/>
    <Output valueReference="304"/>
    <Output valueReference="324"/>
    <Output valueReference="305"/>
    <Output valueReference="325"/>
    <Output valueReference="306"/>
    <Output valueReference="326"/>
    <Output valueReference="307"/>
    <Output valueReference="327"/>
    <Output valueReference="308"/>
    <Output valueReference="328"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="321"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="322"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="323"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="324"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="325"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="326"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="327"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="328"/>
  </ModelStructure>
</fmiModelDescription>
