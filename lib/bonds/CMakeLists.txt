# bonds: co-rotational Timoshenko beams, damping, failure criteria, cohesive softening, dynamic relaxation.
ridgedem_module(bonds DEPS geometry)
