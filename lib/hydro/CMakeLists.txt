# hydro: buoyancy (clip at the still-water plane) and face-based quadratic drag (MODEL.md §5).
ridgedem_module(hydro DEPS geometry)
