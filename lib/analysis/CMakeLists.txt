# analysis: F–δ phases and second-phase mean, ridge profile/D/W, failure simultaneity, thickness-law fits.
# GSL is used only here (fits, statistics, quantiles); it does not appear in the public headers.
ridgedem_module(analysis DEPS core PRIVATE_LIBS GSL::gsl)
