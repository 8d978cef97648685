<?xml version="1.0"?>
<PostProcess Version="1">
	<General TextureFormat="R16G16B16A16F" />
	<Pass Material="Data/Effects/PostProcess/ToneMap.plfx" />
</PostProcess>
