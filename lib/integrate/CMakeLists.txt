# integrate: central-difference rigid-body step, stable-step estimate, instability guard (MODEL.md §6).
ridgedem_module(integrate DEPS geometry hydro)
