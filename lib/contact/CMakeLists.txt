# contact: broad phase (cell list + Verlet skin), contact history, force laws registered by name, ContactModel.
ridgedem_module(contact DEPS geometry)
