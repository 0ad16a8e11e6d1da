<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ExternalLoads name="pendulum_loads">
    <objects>
      <ExternalForce name="push">
        <applied_to_body>forearm</applied_to_body>
        <force_expressed_in_body>ground</force_expressed_in_body>
        <point_expressed_in_body>ground</point_expressed_in_body>
        <force_identifier>push_force_v</force_identifier>
        <point_identifier>push_force_p</point_identifier>
        <torque_identifier>push_torque_</torque_identifier>
        <data_source_name>../data/id/pendulum_grf.mot</data_source_name>
      </ExternalForce>
      <ExternalForce name="tip">
        <applied_to_body>arm</applied_to_body>
        <force_expressed_in_body>arm</force_expressed_in_body>
        <point_expressed_in_body>arm</point_expressed_in_body>
        <force_identifier>tip_force_v</force_identifier>
        <point_identifier>tip_force_p</point_identifier>
        <torque_identifier></torque_identifier>
        <data_source_name>../data/id/pendulum_grf.mot</data_source_name>
      </ExternalForce>
    </objects>
    <groups/>
    <datafile>../data/id/pendulum_grf.mot</datafile>
  </ExternalLoads>
</OpenSimDocument>
