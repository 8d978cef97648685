<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Controller Class="PostProcessPixel" />
  <Pass Material="PostProcess/ColorDown4.mat" />
  <Pass Material="PostProcess/ColorUp4.mat" />
</PostProcess>
