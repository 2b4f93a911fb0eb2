# run: the time loop and its observers, above scene and io, below cli.
ridgedem_module(run DEPS core integrate scene io)
