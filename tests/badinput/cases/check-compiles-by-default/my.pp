<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Pass Material="my.mat" />
</PostProcess>
