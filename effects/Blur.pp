<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Controller Class="PostProcessBlur" />
  <Pass Material="PostProcess/ColorDownFilter4.mat" />
  <Pass Material="PostProcess/ColorGBlurH.mat" />
  <Pass Material="PostProcess/ColorGBlurV.mat" />
  <Pass Material="PostProcess/ColorUpFilter4.mat" />
</PostProcess>
