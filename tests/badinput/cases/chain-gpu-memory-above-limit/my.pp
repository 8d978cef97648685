<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R32G32B32A32F" />
  <Pass Material="pass.mat" />
</PostProcess>
