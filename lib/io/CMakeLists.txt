# io: TOML case files (toml++), HDF5 result files and checkpoints, XDMF. The only module that sees either library.
ridgedem_module(io DEPS core scene)
target_include_directories(ridgedem_io PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(ridgedem_io PRIVATE ${HDF5_C_DEFINITIONS}
                           RIDGEDEM_CGAL_VERSION="${CGAL_VERSION}" RIDGEDEM_GSL_VERSION="${GSL_VERSION}")
target_link_libraries(ridgedem_io PRIVATE ${HDF5_C_LIBRARIES})
if(TARGET tomlplusplus::tomlplusplus)
  target_link_libraries(ridgedem_io PRIVATE tomlplusplus::tomlplusplus)
else()
  target_include_directories(ridgedem_io PRIVATE ${TOMLPP_INCLUDE_DIR})
endif()
