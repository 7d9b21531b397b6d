# Waves and slow-drift loads: unit tests of lib/waves and the spec-bin and
# qtf-newman tools run as a user would (on the MSS tanker and IEA-15 data).
if(TARGET hk_waves)
  hk_unit_test(test_waves hk_waves hk_hdb m)
endif()
find_program(HK_BASH bash)
if(TARGET spec-bin AND TARGET qtf-newman AND TARGET wamit2db AND TARGET hdb AND HK_BASH)
  foreach(script IN ITEMS spec-bin qtf-newman qtf-newman-iea15)
    add_test(NAME tools.${script}
             COMMAND ${HK_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tools/${script}.sh)
    set_tests_properties(tools.${script} PROPERTIES ENVIRONMENT
      "SPECBIN=$<TARGET_FILE:spec-bin>;QTF=$<TARGET_FILE:qtf-newman>;WAMIT2DB=$<TARGET_FILE:wamit2db>;HDB=$<TARGET_FILE:hdb>;DATA=${HK_TEST_DATA};WORK=${CMAKE_CURRENT_BINARY_DIR}/work/${script}")
  endforeach()
endif()
