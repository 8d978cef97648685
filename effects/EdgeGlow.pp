<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Pass Material="PostProcess/ColorEdgeDetect.mat" />
  <Pass Material="PostProcess/ColorDownFilter4.mat" />
  <Pass Material="PostProcess/ColorBloomH.mat" />
  <Pass Material="PostProcess/ColorBloomV.mat" />
  <Pass Material="PostProcess/ColorCombine4.mat" />
</PostProcess>
