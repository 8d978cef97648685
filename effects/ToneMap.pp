<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R16G16B16A16F" />
  <Controller Class="PostProcessToneMap" />
  <Pass Material="PostProcess/ColorToneMap.mat" />
</PostProcess>
