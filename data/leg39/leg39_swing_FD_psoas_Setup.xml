<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
	<!--Forward simulation of the tutorial's swing with the psoas (a hip flexor) fully excited early in swing:
	psoas_r excitation 1 until t = 0.0667 s, then 0 (use_steps); the other eight excitations 0.
	leg39_locked_pelvis.osim is leg39 with pelvis_tx/ty/tz locked at the IK pose of the first frame
	(pelvis_tilt is locked already), so the leg has the tutorial's 3 free coordinates: hip, knee and
	ankle (3 x 2 + 9 muscles x 2 = 24 independent states; OpenSim counts 46 state variables).
	Initial coordinates: IK frame 0; speeds: (frame 1 - frame 0) x 60 Hz; activations at the model
	default (0.05); fiber lengths equilibrated.
	This is the OpenSim 4.6 reference case leg39_fd_locked_psoas (../shared/reference), unchanged
	except for the names and the results directory.-->
	<ForwardTool name="leg39_swing_FD_psoas">
		<model_file>leg39_locked_pelvis.osim</model_file>
		<replace_force_set>false</replace_force_set>
		<force_set_files />
		<results_directory>FD_results</results_directory>
		<output_precision>16</output_precision>
		<initial_time>-0.03333333</initial_time>
		<final_time>0.41666667</final_time>
		<solve_for_equilibrium_for_auxiliary_states>true</solve_for_equilibrium_for_auxiliary_states>
		<!--OpenSim's integrator defaults: max 20000 steps per call, max step 1 s, min step 1e-8 s, accuracy 1e-5.-->
		<maximum_number_of_integrator_steps>20000</maximum_number_of_integrator_steps>
		<maximum_integrator_step_size>1</maximum_integrator_step_size>
		<minimum_integrator_step_size>1e-08</minimum_integrator_step_size>
		<integrator_error_tolerance>1e-05</integrator_error_tolerance>
		<AnalysisSet name="Analyses">
			<objects />
			<groups />
		</AnalysisSet>
		<ControllerSet name="Controllers">
			<objects>
				<ControlSetController name="ControlSetController">
					<controls_file>leg39_swing_FD_controls_psoas.xml</controls_file>
				</ControlSetController>
			</objects>
			<groups />
		</ControllerSet>
		<external_loads_file />
		<states_file>leg39_swing_FD_initial_states.sto</states_file>
		<!--Kinesim's own setting (OpenSim ignores it): RungeKuttaMerson (OpenSim's), RungeKuttaFeldberg or CVODE.-->
		<integrator>RungeKuttaMerson</integrator>
	</ForwardTool>
</OpenSimDocument>
