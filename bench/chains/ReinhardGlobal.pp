<?xml version="1.0"?>
<!-- Benchmark chain (bench/): the global operator of Reinhard et al. 2002 (eq. 2 and 4) as pfstools'
     pfstmo_reinhard02 runs it by default: effects/EndHDR.pp (GPU log-average luminance, then
     Ld = Ls (1 + Ls / Lw^2) / (1 + Ls)) with pfstmo's key 0.18 instead of 0.72 and the bloom left out
     (BloomFactor 0; the class still renders the bloom, and that costs what it costs). The white point differs:
     EndHDR's WhiteLevel 100 (times the key scale), pfstmo's the image's largest scaled luminance. -->
<PostProcess Version="1">
  <General TextureFormat="R32G32B32A32F" />
  <Pass Class="PostProcessEndHDR" Material="PostProcess/ColorEndHDR.mat">
    <Float Name="Key">0.18</Float>
    <Float Name="BloomFactor">0</Float>
  </Pass>
</PostProcess>
