<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Pass Material="PostProcess/ColorEdgeDetect.mat" />
  <Pass Material="PostProcess/ColorInverse.mat" />
  <Pass Class="PostProcessOldFilm" Material="PostProcess/ColorOldFilm.mat" />
</PostProcess>
