<?xml version="1.0"?>
<!-- Benchmark chain (bench/): 4 per-pixel pass(es) of ColorSepia in a row, for the cost against chain length.
     SepiaX01 is effects/Sepia.pp without its controller. -->
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Pass Material="PostProcess/ColorSepia.mat" />
  <Pass Material="PostProcess/ColorSepia.mat" />
  <Pass Material="PostProcess/ColorSepia.mat" />
  <Pass Material="PostProcess/ColorSepia.mat" />
</PostProcess>
