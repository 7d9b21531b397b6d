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

# sections2mesh: the loft and the section reader (test_loft), and the
# committed tanker meshes in meshes/ against what the tool writes now.
set(HK_MESHES_DIR ${PROJECT_SOURCE_DIR}/meshes)
if(TARGET hk_mesh)
  hk_unit_test(test_loft hk_mesh hk_hdb m)
  target_compile_definitions(test_loft PRIVATE HK_MESHES_DIR="${HK_MESHES_DIR}")
endif()
if(TARGET sections2mesh)
  add_test(NAME meshes.up_to_date
           COMMAND ${CMAKE_COMMAND} -DSECTIONS2MESH=$<TARGET_FILE:sections2mesh>
                   -DSRC=${HK_MESHES_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/work/meshes
                   -DCHECK=ON -P ${HK_MESHES_DIR}/meshes.cmake)
endif()
