# ridgedem analyze (ridgedem 0.1.0, commit d56160ef133a): ridgedem analyze h0.05-s1/result.h5 h0.05-s2/result.h5 h0.065-s1/result.h5 h0.065-s2/result.h5 h0.08-s1/result.h5 h0.08-s2/result.h5 h0.095-s1/result.h5 h0.095-s2/result.h5 h0.11-s1/result.h5 h0.11-s2/result.h5 --out analysis/thickness --thickness-ensemble --phase-start 0.8 --phase-window 0.2 --slope-interval 0.4
a_origin = 984.3617048  # [N/m^2]
a_linear = 1254.325439  # [N/m^2]
b_linear = -23.11564471  # [N/m]
a_32 = 3278.45322  # [N/m^2.5]
c_power = 2154.190889  # [N/m^(1+p)]
p_power = 1.323743542
p_lo = 1.125279978
p_hi = 1.522207106
r_origin = 0.986602241
r_linear = 0.986602241
r_32 = 0.9868214854
r_power = 0.9871063378
