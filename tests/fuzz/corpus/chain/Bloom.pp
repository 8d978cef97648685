<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Controller Class="PostProcessBloom" />
  <Pass Material="PostProcess/ColorDownFilter8.mat" />
  <Pass Material="PostProcess/ColorBrightPass.mat" />
  <Pass Material="PostProcess/ColorBloomH.mat" />
  <Pass Material="PostProcess/ColorBloomV.mat" />
  <Pass Material="PostProcess/ColorBloomH.mat" />
  <Pass Material="PostProcess/ColorBloomV.mat" />
  <Pass Material="PostProcess/ColorCombine8.mat" />
</PostProcess>
