<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="negative_weight">
    <model_file>../../models/leg39/leg39.osim</model_file>
    <marker_file>../../data/leg39/leg39_swing.trc</marker_file>
    <IKTaskSet name="tasks">
      <objects>
        <IKMarkerTask name="R.Heel">
          <apply>true</apply>
          <weight>1</weight>
        </IKMarkerTask>
        <IKMarkerTask name="R.Toe.Tip">
          <apply>true</apply>
          <weight>-2</weight>
        </IKMarkerTask>
      </objects>
    </IKTaskSet>
    <output_motion_file>negative_weight.sto</output_motion_file>
  </InverseKinematicsTool>
</OpenSimDocument>
