<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseDynamicsTool name="id">
    <model_file>../../models/leg39/leg39.osim</model_file>
  </InverseDynamicsTool>
</OpenSimDocument>
