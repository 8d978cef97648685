<?xml version="1.0"?>
<PostProcess Version="2">
  <General TextureFormat="R8G8B8" />
  <Pass Material="pass.mat" />
</PostProcess>
