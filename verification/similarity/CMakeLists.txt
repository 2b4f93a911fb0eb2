# Rung `similarity`: Cauchy–Froude twins of a small ridging scene (model.md §7.4, paper Eq. 2–3).
ridgedem_rung(NAME test_similarity LABEL similarity SOURCES test_similarity.cpp
              DEPS scene integrate bonds contact hydro geometry SLOW TIMEOUT 900)
target_include_directories(test_similarity PRIVATE ${PROJECT_SOURCE_DIR}/verification/ridging)
