<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ForwardTool name="fd">
    <model_file>../data/id/pendulum.osim</model_file>
    <output_precision>99</output_precision>
  </ForwardTool>
</OpenSimDocument>
