<?xml version="1.0"?>
<PostProcess Version="1">
	<Pass Material="Data/Effects/PostProcess/Down4.plfx" />
	<Pass Material="Data/Effects/PostProcess/Up4.plfx" />
</PostProcess>
