<?xml version="1.0" encoding="UTF-8" ?>
<!-- Three loads on leg39 (Kinesim test fixture), one per way of giving frames:
     shin:  a ground-frame force (10 + 20 t, -30, 5) N at the tibia point (0, -0.2, 0) m;
     thigh: a torque (2, -1, 3 t) N m on the femur, expressed in the calcaneus (no
            force; the oblique ankle axis makes that frame differ from the femur's in
            more than a turn about z, the leg's only hip and knee axis);
     foot:  a force (0, 50, 0) N expressed in the calcaneus, at the ground point
            (0.1, -0.8, 0.05) m. -->
<OpenSimDocument Version="40000">
  <ExternalLoads name="leg39_loads">
    <objects>
      <ExternalForce name="shin">
        <applied_to_body>tibia_r</applied_to_body>
        <force_expressed_in_body>ground</force_expressed_in_body>
        <point_expressed_in_body>tibia_r</point_expressed_in_body>
        <force_identifier>shin_force_v</force_identifier>
        <point_identifier>shin_force_p</point_identifier>
        <torque_identifier></torque_identifier>
        <data_source_name>leg39_loads.mot</data_source_name>
      </ExternalForce>
      <ExternalForce name="thigh">
        <applied_to_body>femur_r</applied_to_body>
        <force_expressed_in_body>calcn_r</force_expressed_in_body>
        <point_expressed_in_body>ground</point_expressed_in_body>
        <force_identifier></force_identifier>
        <point_identifier></point_identifier>
        <torque_identifier>thigh_torque_</torque_identifier>
        <data_source_name>leg39_loads.mot</data_source_name>
      </ExternalForce>
      <ExternalForce name="foot">
        <applied_to_body>calcn_r</applied_to_body>
        <force_expressed_in_body>calcn_r</force_expressed_in_body>
        <point_expressed_in_body>ground</point_expressed_in_body>
        <force_identifier>foot_force_v</force_identifier>
        <point_identifier>foot_force_p</point_identifier>
        <torque_identifier></torque_identifier>
        <data_source_name>leg39_loads.mot</data_source_name>
      </ExternalForce>
    </objects>
    <groups/>
    <datafile>leg39_loads.mot</datafile>
  </ExternalLoads>
</OpenSimDocument>
