<?xml version="1.0"?>
<PostProcess Version="1">
	<General TextureFormat="R16G16B16A16F" />
	<Pass Material="Data/Effects/PostProcess/DownFilter4.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomH.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomV.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomHDR4.plfx" />
</PostProcess>
