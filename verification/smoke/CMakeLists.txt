# Rung `smoke`: every case in cases/ resolves, runs a few steps to a complete result, scales and has a README
# (large ridging floes shortened, see smoke.sh); smoke_cases_as_shipped builds every case at full size (long).
add_test(NAME smoke_cases COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:ridgedem> ${PROJECT_SOURCE_DIR} quick)
set_tests_properties(smoke_cases PROPERTIES LABELS "smoke;verification" TIMEOUT 300)
add_test(NAME smoke_cases_as_shipped COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:ridgedem> ${PROJECT_SOURCE_DIR} full)
set_tests_properties(smoke_cases_as_shipped PROPERTIES LABELS "smoke;long;verification" TIMEOUT 900)
