# The WAMIT importer: unit tests against the data sets and broken files, and
# the wamit2db tool run as a user would.
if(TARGET hk_wamit)
  hk_unit_test(test_wamit hk_wamit hk_hdb m)
endif()
if(TARGET wamit2db)
  add_test(NAME tools.wamit2db
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tools/wamit2db.sh
                   $<TARGET_FILE:wamit2db> ${HK_TEST_DATA}
                   ${CMAKE_CURRENT_SOURCE_DIR}/../share/man/man1/wamit2db.1)
endif()
