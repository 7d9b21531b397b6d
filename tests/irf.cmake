# The impulse responses: unit tests of the quadrature and the library on
# closed forms and real data, the exciting-force IRF and the state-space
# models, and the irf tool run as a user would.
if(TARGET hk_irf AND TARGET hk_wamit)
  hk_unit_test(test_irf hk_irf hk_wamit hk_hdb m)
  hk_unit_test(test_irf_models hk_irf hk_wamit hk_hdb m)
endif()
if(TARGET irf AND TARGET wamit2db AND TARGET hdb)
  find_program(HK_BASH_IRF bash)
  if(HK_BASH_IRF)
    add_test(NAME tools.irf COMMAND ${HK_BASH_IRF} ${CMAKE_CURRENT_SOURCE_DIR}/tools/irf.sh)
    set_tests_properties(tools.irf PROPERTIES ENVIRONMENT
      "IRF=$<TARGET_FILE:irf>;WAMIT2DB=$<TARGET_FILE:wamit2db>;HDB=$<TARGET_FILE:hdb>;DATA=${HK_TEST_DATA};WORK=${CMAKE_CURRENT_BINARY_DIR}/work/irf")
  endif()
endif()
