<?xml version="1.0"?>
<PostProcess Version="1">
  <Pass Material="pass.mat">
    <Float Name="EffectWieght">0.5</Float>
  </Pass>
</PostProcess>
