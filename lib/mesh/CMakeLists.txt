# Panel meshes: readers, symmetry, hydrostatics and mass properties.
add_library(hk_mesh STATIC mesh.c read.c hydrostatics.c records.c loft.c)
target_include_directories(hk_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hk_mesh PUBLIC hk_hdb m)

# The tanker's meshes in meshes/, regenerated into the build tree by
# `cmake --build . --target meshes` (tests/mesh.cmake checks the committed ones).
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/sections2mesh.c)
  add_custom_target(meshes
    COMMAND ${CMAKE_COMMAND} -DSECTIONS2MESH=$<TARGET_FILE:sections2mesh>
            -DSRC=${PROJECT_SOURCE_DIR}/meshes -DOUT=${PROJECT_BINARY_DIR}/meshes
            -P ${PROJECT_SOURCE_DIR}/meshes/meshes.cmake
    DEPENDS sections2mesh
    COMMENT "Regenerating the tanker meshes into ${PROJECT_BINARY_DIR}/meshes")
endif()
