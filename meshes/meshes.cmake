# Regenerates the tanker's meshes from its sections:
#   cmake -DSECTIONS2MESH=path -DSRC=meshes-folder -DOUT=folder [-DCHECK=ON] -P meshes.cmake
# writes OUT/tanker-200kdwt-{600,2500,8000}.gdf (half meshes, ISY = 1) and,
# with CHECK, fails unless each equals the one in SRC byte for byte.
foreach(v SECTIONS2MESH SRC OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "meshes.cmake: ${v} not set")
  endif()
endforeach()
file(MAKE_DIRECTORY ${OUT})
set(stale "")
foreach(n 600 2500 8000)
  set(name tanker-200kdwt-${n}.gdf)
  execute_process(
    COMMAND ${SECTIONS2MESH} --half --panels ${n} -o ${OUT}/${name}
            ${SRC}/tanker-200kdwt-geomet.out
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sections2mesh failed for ${name} (${rc})")
  endif()
  if(CHECK)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${name} ${SRC}/${name}
                    RESULT_VARIABLE diff)
    if(NOT diff EQUAL 0)
      list(APPEND stale ${name})
    endif()
  endif()
endforeach()
if(stale)
  message(FATAL_ERROR "meshes/ is out of date: ${stale} differ from what sections2mesh "
                      "writes now; build the 'meshes' target and copy them from ${OUT}")
endif()
