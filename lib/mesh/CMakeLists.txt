# Panel meshes: readers, symmetry, hydrostatics and mass properties.
add_library(hk_mesh STATIC mesh.c read.c hydrostatics.c records.c)
target_include_directories(hk_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hk_mesh PUBLIC hk_hdb m)
