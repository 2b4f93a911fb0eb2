# scene: the case schema and plain-data CaseSpec, and the scene builder (CaseSpec -> integrate::System).
ridgedem_module(scene DEPS core geometry)
foreach(m hydro integrate bonds contact)
  if(TARGET ridgedem_${m})
    target_link_libraries(ridgedem_scene PUBLIC ridgedem_${m})
  endif()
endforeach()
