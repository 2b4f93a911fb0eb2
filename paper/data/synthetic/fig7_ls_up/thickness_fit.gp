# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze records/ls_*.csv --thickness-ensemble --upscale --phase-start 40
# SYNTHETIC placeholder data (generated, not simulated)
a_origin = 2794.162994  # [N/m^2]
a_linear = 2880.553918  # [N/m^2]
b_linear = -70.60089245  # [N/m]
a_32 = 3025.725062  # [N/m^2.5]
c_power = 2814.975299  # [N/m^(1+p)]
p_power = 1.041139515
p_lo = 0.9981135937
p_hi = 1.084165436
r_origin = 0.9975309333
r_linear = 0.9975309333
r_32 = 0.9976976537
r_power = 0.9976044617
