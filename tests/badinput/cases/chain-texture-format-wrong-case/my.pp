<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="r8g8b8" />
  <Pass Material="pass.mat" />
</PostProcess>
