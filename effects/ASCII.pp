<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Controller Class="PostProcessASCII" />
  <Pass Material="PostProcess/ColorDownFilter16.mat" />
  <Pass Material="PostProcess/ColorASCIIUp16.mat" />
</PostProcess>
