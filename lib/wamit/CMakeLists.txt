# WAMIT numeric and input files in and out of an HDB record set.  export.c
# (wamit_export) is written separately; the library builds with or without it.
set(HK_WAMIT_SOURCES lines.c table.c axis.c numeric.c inputs.c body.c import.c report.c)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/export.c)
  list(APPEND HK_WAMIT_SOURCES export.c)
endif()
add_library(hk_wamit STATIC ${HK_WAMIT_SOURCES})
target_include_directories(hk_wamit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hk_wamit PUBLIC hk_hdb m)
