<?xml version="1.0"?>
<PostProcess Version="1">
	<Pass Material="Data/Effects/PostProcess/EdgeDetect.plfx" />
	<Pass Material="Data/Effects/PostProcess/DownFilter4.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomH.plfx" />
	<Pass Material="Data/Effects/PostProcess/BloomV.plfx" />
	<Pass Material="Data/Effects/PostProcess/CombineAdd4.plfx" />
</PostProcess>
