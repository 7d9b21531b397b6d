# Panel meshes: unit tests of lib/mesh (closed forms on generated meshes,
# WAMIT's hydrostatics of two data sets, broken files) and mesh2db run as a
# user would.
if(TARGET hk_mesh)
  hk_unit_test(test_mesh hk_mesh hk_hdb m)
endif()
find_program(HK_BASH_MESH bash)
if(TARGET mesh2db AND TARGET hdb AND HK_BASH_MESH)
  add_test(NAME tools.mesh2db
           COMMAND ${HK_BASH_MESH} ${CMAKE_CURRENT_SOURCE_DIR}/tools/mesh2db.sh)
  set_tests_properties(tools.mesh2db PROPERTIES ENVIRONMENT
    "MESH2DB=$<TARGET_FILE:mesh2db>;HDB=$<TARGET_FILE:hdb>;DATA=${HK_TEST_DATA};WORK=${CMAKE_CURRENT_BINARY_DIR}/work/mesh2db")
endif()
