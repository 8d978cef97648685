<?xml version="1.0"?>
<!-- The deferred renderer's EndHDR for HDR image files: log-average luminance, eye adaptation over frames,
     HDR bloom and Reinhard tone mapping. The output file's encoding supplies the display curve. -->
<PostProcess Version="1">
  <General TextureFormat="R32G32B32A32F" />
  <Pass Class="PostProcessEndHDR" Material="PostProcess/ColorEndHDR.mat" />
</PostProcess>
