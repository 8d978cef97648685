<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R16G16B16A16F" />
  <Controller Class="PostProcessBloomToneMap" />
  <Pass Material="PostProcess/ColorDownFilter4.mat" />
  <Pass Material="PostProcess/ColorBloomH.mat" />
  <Pass Material="PostProcess/ColorBloomV.mat" />
  <Pass Material="PostProcess/ColorBloomHDR4.mat" />
</PostProcess>
