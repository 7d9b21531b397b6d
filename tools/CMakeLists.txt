# Thin mains: option parsing and reporting; the work is in lib/.
foreach(tool IN ITEMS wamit2db)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.c)
    add_executable(${tool} ${tool}.c)
    target_link_libraries(${tool} PRIVATE hk_cli)
    install(TARGETS ${tool} DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# hdb: a dispatcher and one file per group of subcommands (hdb/hdb_tool.h).
add_executable(hdb hdb/main.c hdb/common.c hdb/ls_cat_check.c hdb/rm_merge.c
               hdb/history_summary.c hdb/wamit.c)
target_link_libraries(hdb PRIVATE hk_cli)
install(TARGETS hdb DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TARGET wamit2db)
  target_link_libraries(wamit2db PRIVATE hk_wamit)
endif()
if(TARGET hk_wamit)
  target_link_libraries(hdb PRIVATE hk_wamit)
endif()
