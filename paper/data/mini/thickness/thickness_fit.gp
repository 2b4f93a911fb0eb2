# ridgedem analyze (ridgedem 0.1.0, commit cfc7fb086573): ridgedem analyze h0.05-s1/result.h5 h0.05-s2/result.h5 h0.065-s1/result.h5 h0.065-s2/result.h5 h0.08-s1/result.h5 h0.08-s2/result.h5 h0.095-s1/result.h5 h0.095-s2/result.h5 h0.11-s1/result.h5 h0.11-s2/result.h5 --out analysis/thickness --thickness-ensemble --phase-start 0.8 --phase-window 0.2 --slope-interval 0.4
a_origin = 1006.944838  # [N/m^2]
a_linear = 1306.272996  # [N/m^2]
b_linear = -25.6299735  # [N/m]
a_32 = 3354.687539  # [N/m^2.5]
c_power = 2261.748778  # [N/m^(1+p)]
p_power = 1.334523164
p_lo = 1.215823633
p_hi = 1.453222694
r_origin = 0.9970708871
r_linear = 0.9970708871
r_32 = 0.9942875525
r_power = 0.9955498763
