<?xml version="1.0"?>
<PostProcess Version="1">
	<Pass Material="Data/Effects/PostProcess/DownFilter8.plfx" />
	<Pass Material="Data/Effects/PostProcess/BrightGlowPass.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomH.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomV.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomH.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomV.plfx" />
	<Pass Material="Data/Effects/PostProcess/CombineAdd8.plfx" />
</PostProcess>
