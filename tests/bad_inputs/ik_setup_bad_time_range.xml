<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="bad_range">
    <model_file>../../models/leg39/leg39.osim</model_file>
    <marker_file>../../data/leg39/leg39_swing.trc</marker_file>
    <IKTaskSet name="tasks">
      <objects>
        <IKMarkerTask name="R.Heel">
          <apply>true</apply>
          <weight>1</weight>
        </IKMarkerTask>
      </objects>
    </IKTaskSet>
    <time_range>0.5 0.1</time_range>
    <output_motion_file>bad_range.sto</output_motion_file>
  </InverseKinematicsTool>
</OpenSimDocument>
