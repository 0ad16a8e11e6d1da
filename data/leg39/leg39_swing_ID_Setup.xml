<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
	<InverseDynamicsTool name="leg39_swing_ID">
		<!--Folder for the results; relative to this file.-->
		<results_directory>.</results_directory>
		<!--The tutorial's leg model.-->
		<model_file>../../models/leg39/leg39.osim</model_file>
		<!--The swing phase, as the IK setup of this folder solves it.-->
		<time_range> -0.0333333 0.4166667</time_range>
		<!--Joint torques alone: the muscles are not applied.-->
		<forces_to_exclude>Muscles</forces_to_exclude>
		<external_loads_file />
		<!--Written by leg39_swing_IK_Setup.xml; run that first.-->
		<coordinates_file>leg39_swing_ik.sto</coordinates_file>
		<!--The tutorial's low-pass cutoff in Hz (-1 for none).-->
		<lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>
		<output_gen_force_file>leg39_swing_ID.sto</output_gen_force_file>
	</InverseDynamicsTool>
</OpenSimDocument>
