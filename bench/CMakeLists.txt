# Benchmark helpers (bench/README.md); built with everything else so they
# keep compiling, never installed, never run by ctest.
add_executable(mkbig mkbig.c)
target_link_libraries(mkbig PRIVATE hk_hdb)

add_executable(hdbcopy hdbcopy.c)
target_link_libraries(hdbcopy PRIVATE hk_hdb)

add_executable(strtodloop strtodloop.c)
