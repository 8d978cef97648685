<?xml version="1.0"?>
<PostProcess Version="1">
	<Pass Material="Data/Effects/PostProcess/DownFilter4.plfx" />
	<Pass Material="Data/Effects/PostProcess/GBlurH.plfx" />
	<Pass Material="Data/Effects/PostProcess/GBlurV.plfx" />
	<Pass Material="Data/Effects/PostProcess/UpFilter4.plfx" />
</PostProcess>
