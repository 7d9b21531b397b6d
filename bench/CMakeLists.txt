# Benchmark helpers (bench/README.md); built with everything else so they
# keep compiling, never installed, never run by ctest.
add_executable(mkbig mkbig.c)
target_link_libraries(mkbig PRIVATE hk_hdb)

add_executable(hdbcopy hdbcopy.c)
target_link_libraries(hdbcopy PRIVATE hk_hdb)

add_executable(strtodloop strtodloop.c)

add_executable(irf-mkhydro irf/mkhydro.c)
target_link_libraries(irf-mkhydro PRIVATE hk_hdb m)

if(TARGET hk_waves)
  add_executable(spec-bin-qtf spec-bin-qtf.c)
  target_link_libraries(spec-bin-qtf PRIVATE hk_waves hk_hdb m)
endif()
