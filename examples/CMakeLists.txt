# The examples read data/ relative to where they run: a copy sits beside the binaries.
file(COPY data DESTINATION ${CMAKE_CURRENT_BINARY_DIR})
foreach(example mesh_polygon compare_classifiers surface_mesh_properties polyhedron_with_maps o_grid_flange lug_from_boolean_operations
                mesh_model)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Submap_2)
  set_target_properties(${example} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(SUBMAP_2_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND ${example} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()
