<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ShipMotion"
  guid="{4b7751d3-8cdb-422c-b3c8-087a53a89810}"
  description="Type 22 frigate at constant speed and heading with 6-DOF motion from a seeded irregular sea (PM or JONSWAP spectrum, cos^2 spreading, closed-form RAOs); landing-spot position, velocity and acceleration in earth NED axes, deck attitude and rates"
  generationTool="rotorsim" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ShipMotion" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="kt" factor="1.9438444924406046"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization and other events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error (for example a rejected parameter)"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="100" stepSize="0.05"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="ship_speed" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Mean ship speed through the water (thesis, Van Hoydonck 2006: 5 m/s)">
      <Real unit="m/s" displayUnit="kt" start="5.0" min="0" max="20"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="ship_heading" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Mean heading psi0, clockwise from north (thesis: north, 0)">
      <Real unit="rad" displayUnit="deg" start="0.0"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="initial_north" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Mean CG position north of the earth origin at t = 0 (NED x)">
      <Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="initial_east" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="Mean CG position east of the earth origin at t = 0 (NED y)">
      <Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="sea_state" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="WMO sea-state code 0..9 mapped to the Bales (1983) North Atlantic mean Hs and most probable Tp (0 = calm, flat deck); -1 = use significant_wave_height and peak_period">
      <Integer start="5" min="-1" max="9"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="significant_wave_height" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="Significant wave height Hs = 4 sqrt(m0), used when sea_state = -1 (default: the sea-state-5 value)">
      <Real unit="m" start="3.25" min="0" max="30"/></ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="peak_period" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="Spectral peak (modal) period Tp, used when sea_state = -1 (default: the sea-state-5 value)">
      <Real unit="s" start="9.7" min="0" max="40"/></ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="spectrum" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="Wave spectrum: 0 = Pierson-Moskowitz/Bretschneider (ITTC two-parameter), 1 = JONSWAP (DNV form, renormalised to Hs)">
      <Integer start="0" min="0" max="1"/></ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="jonswap_gamma" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="JONSWAP peak-enhancement factor gamma (used when spectrum = 1)">
      <Real unit="1" start="3.3" min="1" max="10"/></ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="wave_direction_from" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Mean direction the waves come FROM, clockwise from north (meteorological); equal to ship_heading = head seas. Default 30 deg: waves 30 deg off the starboard bow">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/></ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="seed" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Seed of the random wave frequencies and phases (splitmix64/xoshiro256**): same seed, same sea">
      <Integer start="1"/></ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="frequency_count" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Wave components per direction bin (equal-energy strata of the spectrum)">
      <Integer start="128" min="1" max="4096"/></ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="direction_count" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Direction bins of the cos^2 spreading over +-90 deg (ignored when long_crested)">
      <Integer start="15" min="1" max="360"/></ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="long_crested" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="true = long-crested sea (one direction, no spreading)">
      <Boolean start="false"/></ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="spot_x" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Landing spot forward of the CG, body x (negative = aft; estimate for Batch 2)">
      <Real unit="m" start="-55.0"/></ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="spot_y" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Landing spot to starboard of the CG, body y (0 = centreline)">
      <Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="spot_height_above_waterline" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Landing spot (flight deck) height above the calm waterline (Booij 2005, as used in the thesis)">
      <Real unit="m" start="4.71"/></ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="hull_length" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Length of the box hull of the closed-form RAOs (estimate: 0.93 x LOA 146.5 m)">
      <Real unit="m" start="136.0" min="0"/></ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="hull_beam" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Maximum beam B0 (the RAOs use Cb x B0)">
      <Real unit="m" start="14.8" min="0"/></ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="hull_draught" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Hull draught T without sonar dome (estimate from displacement 4,800 t)">
      <Real unit="m" start="5.0" min="0"/></ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="hull_block_coefficient" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Block coefficient Cb (derived from displacement, L, B0, T)">
      <Real unit="1" start="0.47" min="0" max="1"/></ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="roll_period" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Natural roll period (IMO weather-criterion formula with GM = 1.2 m, estimate)">
      <Real unit="s" start="10.3" min="0"/></ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="roll_damping_ratio" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="Equivalent linear roll damping ratio including fins (estimate: 0.05 no fins .. 0.2 active fins)">
      <Real unit="1" start="0.1" min="0" max="1"/></ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="roll_effective_slope" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="Effective wave-slope coefficient r of the roll excitation (estimate)">
      <Real unit="1" start="0.75" min="0" max="1"/></ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="yaw_factor" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="Yaw factor c_psi of the particle-following yaw estimate">
      <Real unit="1" start="0.5" min="0" max="1"/></ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="cg_height_above_waterline" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="Height of the CG above the calm waterline (estimate)">
      <Real unit="m" start="1.0"/></ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="used_significant_wave_height" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="Significant wave height actually used (from sea_state or significant_wave_height)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="used_peak_period" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="Peak period actually used (0 for a calm sea)">
      <Real unit="s"/></ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="relative_wave_direction" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="Mean wave travel direction relative to the bow, beta0 in (-180, 180] deg: 180 = head seas, 0 = following, +90 = travelling to starboard">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="spot_z" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="Landing spot body z from the CG (FRD, negative = above the CG)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="component_count" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="Number of regular wave components in the sea (0 for a calm sea)">
      <Integer/></ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="component_significant_wave_height" valueReference="45" causality="calculatedParameter" variability="fixed" initial="calculated" description="Significant wave height of the generated components, 4 sqrt(sum A^2/2) (equals the Hs used)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="expected_heave_rms" valueReference="46" causality="calculatedParameter" variability="fixed" initial="calculated" description="Expected RMS heave of the CG, sqrt(sum (A |H3|)^2 / 2) over the generated components (significant heave amplitude = 2 x this)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="expected_roll_rms" valueReference="47" causality="calculatedParameter" variability="fixed" initial="calculated" description="Expected RMS roll, sqrt(sum (A |H4|)^2 / 2)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="expected_pitch_rms" valueReference="48" causality="calculatedParameter" variability="fixed" initial="calculated" description="Expected RMS pitch, sqrt(sum (A |H5|)^2 / 2)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="expected_deck_vertical_displacement_rms" valueReference="49" causality="calculatedParameter" variability="fixed" initial="calculated" description="Expected RMS vertical displacement of the landing spot (linear: heave + spot_x pitch - spot_y roll)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="expected_deck_vertical_velocity_rms" valueReference="50" causality="calculatedParameter" variability="fixed" initial="calculated" description="Expected RMS vertical velocity of the landing spot (linear, as above, times the encounter frequency)">
      <Real unit="m/s"/></ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="spot_position_north" valueReference="100" causality="output" variability="continuous" initial="calculated" description="Landing spot position north (earth NED x)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="spot_position_east" valueReference="101" causality="output" variability="continuous" initial="calculated" description="Landing spot position east (earth NED y)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="spot_position_down" valueReference="102" causality="output" variability="continuous" initial="calculated" description="Landing spot position down (earth NED z; -4.71 m on a calm sea)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="spot_velocity_north" valueReference="103" causality="output" variability="continuous" initial="calculated" description="Landing spot velocity north (earth axes)">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="spot_velocity_east" valueReference="104" causality="output" variability="continuous" initial="calculated" description="Landing spot velocity east (earth axes)">
      <Real unit="m/s" displayUnit="kt"/></ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="spot_velocity_down" valueReference="105" causality="output" variability="continuous" initial="calculated" description="Landing spot velocity down (earth axes; positive = deck moving down)">
      <Real unit="m/s"/></ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="spot_acceleration_north" valueReference="106" causality="output" variability="continuous" initial="calculated" description="Landing spot acceleration north (earth axes)">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="spot_acceleration_east" valueReference="107" causality="output" variability="continuous" initial="calculated" description="Landing spot acceleration east (earth axes)">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="spot_acceleration_down" valueReference="108" causality="output" variability="continuous" initial="calculated" description="Landing spot acceleration down (earth axes)">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="deck_roll" valueReference="109" causality="output" variability="continuous" initial="calculated" description="Deck (ship) roll angle phi, Euler 3-2-1, positive starboard down">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="deck_pitch" valueReference="110" causality="output" variability="continuous" initial="calculated" description="Deck (ship) pitch angle theta, Euler 3-2-1, positive bow up">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="deck_heading" valueReference="111" causality="output" variability="continuous" initial="calculated" description="Deck (ship) heading psi = ship_heading + yaw, Euler 3-2-1, positive bow to starboard">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="deck_roll_rate" valueReference="112" causality="output" variability="continuous" initial="calculated" description="Euler roll rate d(phi)/dt">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="deck_pitch_rate" valueReference="113" causality="output" variability="continuous" initial="calculated" description="Euler pitch rate d(theta)/dt">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="deck_heading_rate" valueReference="114" causality="output" variability="continuous" initial="calculated" description="Euler heading rate d(psi)/dt">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="deck_body_rate_p" valueReference="115" causality="output" variability="continuous" initial="calculated" description="Deck body angular rate p about the ship x axis (forward)">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="deck_body_rate_q" valueReference="116" causality="output" variability="continuous" initial="calculated" description="Deck body angular rate q about the ship y axis (starboard)">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="deck_body_rate_r" valueReference="117" causality="output" variability="continuous" initial="calculated" description="Deck body angular rate r about the ship z axis (down)">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="deck_body_acceleration_p" valueReference="118" causality="output" variability="continuous" initial="calculated" description="Deck body angular acceleration dp/dt">
      <Real unit="rad/s2" displayUnit="deg/s2"/></ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="deck_body_acceleration_q" valueReference="119" causality="output" variability="continuous" initial="calculated" description="Deck body angular acceleration dq/dt">
      <Real unit="rad/s2" displayUnit="deg/s2"/></ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="deck_body_acceleration_r" valueReference="120" causality="output" variability="continuous" initial="calculated" description="Deck body angular acceleration dr/dt">
      <Real unit="rad/s2" displayUnit="deg/s2"/></ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="cg_position_north" valueReference="121" causality="output" variability="continuous" initial="calculated" description="Ship CG position north (earth NED x)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="cg_position_east" valueReference="122" causality="output" variability="continuous" initial="calculated" description="Ship CG position east (earth NED y)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="cg_position_down" valueReference="123" causality="output" variability="continuous" initial="calculated" description="Ship CG position down (earth NED z; -cg_height_above_waterline on a calm sea)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="ship_heave" valueReference="124" causality="output" variability="continuous" initial="calculated" description="Heave of the CG, positive up (linear seakeeping response)">
      <Real unit="m"/></ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="wave_elevation_at_cg" valueReference="125" causality="output" variability="continuous" initial="calculated" description="Undisturbed wave elevation at the mean CG position, positive up">
      <Real unit="m"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="27"/>
      <Unknown index="28"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
