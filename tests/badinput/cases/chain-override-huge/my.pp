<?xml version="1.0"?>
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Pass Material="pass.mat"><Float Name="EffectWeight">1e39</Float></Pass>
</PostProcess>
