<?xml version="1.0"?>
<!-- A valid chain for the bad-input corpus: cases that break an image or an output use it. -->
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Pass Material="pass.mat" />
</PostProcess>
