<?xml version="1.0" encoding="UTF-8" ?>
<!-- Two loads on the pendulum's arm (Kinesim test fixture):
     push: a ground-frame force (0, 10 + 4 t, 0) N at the ground point
           (cos 30 deg, sin 30 deg, 0) m, 1 m out along the arm held at 30 deg,
           plus a ground-frame torque (0, 0, 2) N m;
     tip:  a force (0, 5, 0) N expressed in the arm, at the arm point (1, 0, 0). -->
<OpenSimDocument Version="40000">
  <ExternalLoads name="pendulum_loads">
    <objects>
      <ExternalForce name="push">
        <applied_to_body>arm</applied_to_body>
        <force_expressed_in_body>ground</force_expressed_in_body>
        <point_expressed_in_body>ground</point_expressed_in_body>
        <force_identifier>push_force_v</force_identifier>
        <point_identifier>push_force_p</point_identifier>
        <torque_identifier>push_torque_</torque_identifier>
        <data_source_name>pendulum_grf.mot</data_source_name>
      </ExternalForce>
      <ExternalForce name="tip">
        <applied_to_body>arm</applied_to_body>
        <force_expressed_in_body>arm</force_expressed_in_body>
        <point_expressed_in_body>arm</point_expressed_in_body>
        <force_identifier>tip_force_v</force_identifier>
        <point_identifier>tip_force_p</point_identifier>
        <torque_identifier></torque_identifier>
        <data_source_name>pendulum_grf.mot</data_source_name>
      </ExternalForce>
    </objects>
    <groups/>
    <datafile>pendulum_grf.mot</datafile>
  </ExternalLoads>
</OpenSimDocument>
