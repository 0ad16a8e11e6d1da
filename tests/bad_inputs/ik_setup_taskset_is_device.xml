<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="device">
    <model_file>../../models/leg39/leg39.osim</model_file>
    <marker_file>../../data/leg39/leg39_swing.trc</marker_file>
    <IKTaskSet name="tasks" file="/dev/zero">
      <objects>
      </objects>
    </IKTaskSet>
    <output_motion_file>device.sto</output_motion_file>
  </InverseKinematicsTool>
</OpenSimDocument>
