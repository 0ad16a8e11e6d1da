<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="nan_weight">
    <model_file>../../models/leg39/leg39.osim</model_file>
    <marker_file>../../data/leg39/leg39_swing.trc</marker_file>
    <IKTaskSet name="tasks">
      <objects>
        <IKMarkerTask name="R.Heel">
          <apply>true</apply>
          <weight>NaN</weight>
        </IKMarkerTask>
      </objects>
    </IKTaskSet>
    <output_motion_file>nan_weight.sto</output_motion_file>
  </InverseKinematicsTool>
</OpenSimDocument>
