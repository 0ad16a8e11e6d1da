<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ForwardTool name="fd">
    <model_file>../data/id/pendulum.osim</model_file>
    <initial_time>NaN</initial_time>
    <final_time>1</final_time>
  </ForwardTool>
</OpenSimDocument>
