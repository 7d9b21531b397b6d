# The Python reader share/python/hdb.py, run with the system's python3 and
# numpy (Debian: python3-numpy); skipped when numpy is missing.
if(EXISTS /usr/bin/python3)
  set(HK_PYTHON /usr/bin/python3)
else()
  find_program(HK_PYTHON python3)
endif()
if(HK_PYTHON AND TARGET hdb_testsets)
  add_test(NAME python.hdb_py
           COMMAND ${HK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_hdb_py.py
                   ${HK_TEST_DATA}/hdb/rho.hdb $<TARGET_FILE:hdb_testsets>
                   ${CMAKE_CURRENT_BINARY_DIR}/work/python)
  set_tests_properties(python.hdb_py PROPERTIES SKIP_RETURN_CODE 77)
endif()
