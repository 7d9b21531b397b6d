# Spectra and statistics of time series (lib/signal, spec-fft): unit tests of
# the numbers, and spec-fft run as a user would, including a cross-check
# against scipy.signal.welch (skipped, exit 77, when scipy is missing).
if(TARGET hk_signal)
  hk_unit_test(test_signal hk_signal hk_hdb m)

  # Writes HDB streams of time series with known content for the scripts.
  add_executable(signal_tsgen unit/signal_tsgen.c)
  target_link_libraries(signal_tsgen PRIVATE hk_hdb m)
endif()

find_program(HK_SIGNAL_SH sh)
if(EXISTS /usr/bin/python3)
  set(HK_SIGNAL_PYTHON /usr/bin/python3)
else()
  find_program(HK_SIGNAL_PYTHON python3)
endif()
if(TARGET spec-fft AND TARGET signal_tsgen AND TARGET hdb AND HK_SIGNAL_SH)
  foreach(script IN ITEMS spec-fft spec-fft-scipy)
    add_test(NAME tools.${script}
             COMMAND ${HK_SIGNAL_SH} ${CMAKE_CURRENT_SOURCE_DIR}/tools/${script}.sh)
    set_tests_properties(tools.${script} PROPERTIES
      SKIP_RETURN_CODE 77
      ENVIRONMENT "SPECFFT=$<TARGET_FILE:spec-fft>;TSGEN=$<TARGET_FILE:signal_tsgen>;HDB=$<TARGET_FILE:hdb>;PYTHON=${HK_SIGNAL_PYTHON};PYLIB=${PROJECT_SOURCE_DIR}/share/python;WORK=${CMAKE_CURRENT_BINARY_DIR}/work/${script}")
  endforeach()
endif()
