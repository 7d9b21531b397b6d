# Spectra and statistics of time series (Welch's method with FFTW).
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_library(hk_signal STATIC window.c welch.c moments.c spectra.c)
target_include_directories(hk_signal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hk_signal PUBLIC hk_hdb PkgConfig::FFTW3 m)
