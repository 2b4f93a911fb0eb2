# Rung `cost`: the counting part of `ridgedem info`'s wall-time prediction (particle-steps by kind, the kinds of a
# built scene), the wall-time formula and the cost calibration file's round trip and errors. No timing is asserted
# (speed is measured by benchmarks, never by tests).
ridgedem_rung(NAME test_cost_counting LABEL cost SOURCES test_counting.cpp DEPS run io scene)
ridgedem_rung(NAME test_cost_calibration_file LABEL cost SOURCES test_calibration_file.cpp DEPS run io scene)
ridgedem_rung(NAME test_cost_model LABEL cost SOURCES test_cost_model.cpp DEPS run io scene)
