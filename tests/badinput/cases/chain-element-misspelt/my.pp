<?xml version="1.0"?>
<PostProcess Version="1">
  <Pas Material="pass.mat" />
</PostProcess>
