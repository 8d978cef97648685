<?xml version="1.0"?>
<!-- Benchmark chain (bench/): a full-resolution separable Gaussian blur of sigma 2 pixels, the 13-tap kernel of
     ColorGBlurH/V (weights 1/(2 sqrt(2 pi)) exp(-x^2/8), x = -6..6) without Blur.pp's quarter-size detour, so a
     peer can be given the same sigma (vips gaussblur 2, convert -gaussian-blur 0x2, ffmpeg gblur=sigma=2). -->
<PostProcess Version="1">
  <General TextureFormat="R8G8B8" />
  <Pass Material="PostProcess/ColorGBlurH.mat" />
  <Pass Material="PostProcess/ColorGBlurV.mat" />
</PostProcess>
