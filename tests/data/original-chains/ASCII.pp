<?xml version="1.0"?>
<PostProcess Version="1">
	<Pass Material="Data/Effects/PostProcess/DownFilter16.plfx" />
	<Pass Material="Data/Effects/PostProcess/ASCIIUp16.plfx" />
</PostProcess>
