# Rung `cli`: the command line's contract (exit codes, one-line errors). Runs the real executable.
add_test(NAME cli_usage COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage.sh $<TARGET_FILE:ridgedem>)
set_tests_properties(cli_usage PROPERTIES LABELS "cli;verification" TIMEOUT 60)
add_test(NAME cli_version_commit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/version_commit.sh $<TARGET_FILE:ridgedem>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_version_commit PROPERTIES LABELS "cli;verification" TIMEOUT 30 SKIP_RETURN_CODE 77)
add_test(NAME cli_info COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/info_cli.sh $<TARGET_FILE:ridgedem> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_info PROPERTIES LABELS "cli;verification" TIMEOUT 60)
