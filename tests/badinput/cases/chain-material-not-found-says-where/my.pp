<?xml version="1.0"?>
<PostProcess Version="1">
  <Pass Material="nowhere.mat" />
</PostProcess>
