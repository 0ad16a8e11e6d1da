<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="missing">
    <model_file>../../models/leg39/leg39.osim</model_file>
    <marker_file>../../data/leg39/leg39_swing.trc</marker_file>
    <IKTaskSet name="tasks" file="no_such_tasks.xml">
      <objects>
      </objects>
    </IKTaskSet>
    <output_motion_file>missing.sto</output_motion_file>
  </InverseKinematicsTool>
</OpenSimDocument>
