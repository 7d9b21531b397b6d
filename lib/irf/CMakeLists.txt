# Radiation and exciting-force impulse response functions (irf(1),
# share/doc/irf.md).  LAPACKE for the state-space fit (SVD, least squares),
# CBLAS for the products of the shared trigonometric tables with the data.
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(HK_CBLAS REQUIRED IMPORTED_TARGET blas)

add_library(hk_irf STATIC filon.c tail.c radiation.c excitation.c statespace.c
            ssmodal.c records.c report.c)
target_include_directories(hk_irf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hk_irf PUBLIC hk_hdb PkgConfig::LAPACKE PkgConfig::HK_CBLAS m)
# The weight tables' loops over the frequency intervals are written to
# vectorise; GCC's -O2 cost model ("very cheap") leaves them scalar.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(filon.c PROPERTIES COMPILE_OPTIONS "-fvect-cost-model=dynamic")
endif()
