# CLI contract of `ftb run` for an OUTDIR that cannot be made, run by ctest as `cmake -P`:
#   cmake -DFTB=<ftb> -DSCENARIO=<yaml> -DWORK=<scratch folder> -P this
# A file standing where OUTDIR or a parent should be, and a folder the file system refuses
# (/proc), are bad input: exit 2, one line naming -o, nothing written, before the run starts.
include(${CMAKE_CURRENT_LIST_DIR}/cli_test_support.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/a_file "")
foreach(bad_out ${WORK}/a_file ${WORK}/a_file/run /proc/ftb_run_cli_test/run)
  ftb_run(2 out err run ${SCENARIO} --quiet --end-time 0.001 -o ${bad_out})
  string(FIND "${err}" "-o: " pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "-o ${bad_out}: the error does not name -o: '${err}'")
  endif()
endforeach()
file(GLOB left ${WORK}/*)
if(NOT left STREQUAL "${WORK}/a_file")
  message(FATAL_ERROR "a refused run wrote files: ${left}")
endif()
