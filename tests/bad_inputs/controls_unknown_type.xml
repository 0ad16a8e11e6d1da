<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ControlSet name="controls">
    <objects>
      <ControlLinearSpline name="swing_motor.excitation">
        <x_nodes>
          <ControlLinearNode>
            <t>0</t>
            <value>0.1</value>
          </ControlLinearNode>
        </x_nodes>
      </ControlLinearSpline>
    </objects>
  </ControlSet>
</OpenSimDocument>
