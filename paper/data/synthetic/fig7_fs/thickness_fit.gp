# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze records/fs_*.csv --thickness-ensemble --phase-start 40
# SYNTHETIC placeholder data (generated, not simulated)
a_origin = 2862.089964  # [N/m^2]
a_linear = 2872.118456  # [N/m^2]
b_linear = -18.22894738  # [N/m]
a_32 = 1884.525427  # [N/m^2.5]
c_power = 2847.220847  # [N/m^(1+p)]
p_power = 1.007245532
p_lo = 0.9905912359
p_hi = 1.023899828
r_origin = 0.999816095
r_linear = 0.999816095
r_32 = 0.9940109017
r_power = 0.9998278885
