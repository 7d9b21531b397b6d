# The moored-ship time-domain solver (moorstep(1), share/doc/moor.md).
# libfyaml reads the berth file.
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)

add_library(hk_moor STATIC curve.c loads.c berth.c model.c step.c equilibrium.c records.c
            stats.c)
target_include_directories(hk_moor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hk_moor PUBLIC hk_waves hk_hdb PkgConfig::FYAML m)
