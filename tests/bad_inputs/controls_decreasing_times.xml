<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ControlSet name="controls">
    <objects>
      <ControlLinear name="swing_motor.excitation">
        <x_nodes>
          <ControlLinearNode>
            <t>0</t>
            <value>0.1</value>
          </ControlLinearNode>
          <ControlLinearNode>
            <t>0.5</t>
            <value>0.2</value>
          </ControlLinearNode>
          <ControlLinearNode>
            <t>0.3</t>
            <value>0.3</value>
          </ControlLinearNode>
        </x_nodes>
      </ControlLinear>
    </objects>
  </ControlSet>
</OpenSimDocument>
