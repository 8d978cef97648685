<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8A8" />
  <Controller Class="PostProcessGlow" />
  <Pass Material="PostProcess/ColorDownFilter8.mat" />
  <Pass Material="PostProcess/ColorBrightGlowPass.mat" />
  <Pass Material="PostProcess/ColorBloomH.mat" />
  <Pass Material="PostProcess/ColorBloomV.mat" />
  <Pass Material="PostProcess/ColorBloomH.mat" />
  <Pass Material="PostProcess/ColorBloomV.mat" />
  <Pass Material="PostProcess/ColorCombine8.mat" />
</PostProcess>
