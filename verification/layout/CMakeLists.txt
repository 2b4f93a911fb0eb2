# Rung `layout`: the repository stands on its own and its imports point one way (no physics, no modules linked).
ridgedem_rung(NAME test_layout LABEL layout SOURCES test_layout.cpp layout_rules.cpp TIMEOUT 60)
