# analysis: F–δ phases and second-phase mean, ridge profile/D/W, failure simultaneity, thickness-law fits.
# GSL is used only here (fits, statistics, quantiles); it does not appear in the public headers.
# D and W come from scene/keel_geometry (the one definition the ridge probe uses too).
ridgedem_module(analysis DEPS core scene PRIVATE_LIBS GSL::gsl)
