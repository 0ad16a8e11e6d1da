<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseDynamicsTool name="id">
    <model_file>../data/id/pendulum.osim</model_file>
    <coordinates_file>sto_nonmonotonic_times.mot</coordinates_file>
    <lowpass_cutoff_frequency_for_coordinates>NaN</lowpass_cutoff_frequency_for_coordinates>
  </InverseDynamicsTool>
</OpenSimDocument>
