# Rung `similarity`: Cauchy–Froude twins of a small ridging scene (MODEL.md §7.4, paper Eq. 2–3).
ridgedem_rung(NAME test_similarity LABEL similarity SOURCES test_similarity.cpp
              DEPS scene integrate bonds contact hydro geometry SLOW TIMEOUT 900)
target_include_directories(test_similarity PRIVATE ${PROJECT_SOURCE_DIR}/verification/ridging)
# Second-phase statistics at both scales: minutes, label `long` (CI and scripts/test exclude it).
ridgedem_rung(NAME test_similarity_long LABEL similarity SOURCES test_similarity_long.cpp EXTRA_LABELS long
              DEPS scene integrate bonds contact hydro geometry SLOW TIMEOUT 3600)
target_include_directories(test_similarity_long PRIVATE ${PROJECT_SOURCE_DIR}/verification/ridging)
