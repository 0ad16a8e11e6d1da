<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseDynamicsTool name="id">
    <model_file>../data/id/pendulum.osim</model_file>
    <coordinates_file>sto_nonmonotonic_times.mot</coordinates_file>
    <time_range>1 0 2</time_range>
  </InverseDynamicsTool>
</OpenSimDocument>
