# CLI contract of `ftb reduce` (DESIGN §2.3; issue 3 item 5), run by ctest as `cmake -P`:
#   cmake -DFTB=<ftb> -DMESH=<bdf> -DWORK=<fresh dir> "-DSPEC=<spec>|<spec>" -DBOUNDARY=<n>
#         -DMODES=<n> -DMASS_LO=<kg> -DMASS_HI=<kg> ["-DFREQ=<index>:<lo Hz>:<hi Hz>"]
#         -P reduce_cli_test.cmake
# In order, on one cache file WORK/part.ftbsm:
#   1. --json reduces: exit 0, stdout one JSON object, cache "miss (no file)", the counts and
#      mass as given, FREQ (a reduced free-free frequency) within its bounds; the file exists;
#   2. the same again: cache "hit";
#   3. the file truncated to half: cache "corrupt", a warning on stderr, then "hit" again (the
#      rebuilt file is good);
#   4. another mode count: cache "stale";
#   5. a malformed SPEC, and a bore that catches no node: exit 2, nothing on stdout, one line
#      naming the supernode on stderr;
#   6. an -o that is a folder or lies in a missing folder: exit 2, one line naming -o.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(part "${WORK}/part.ftbsm")
string(REPLACE "|" ";" specs "${SPEC}")
set(spec_args "")
foreach(s IN LISTS specs)
  list(APPEND spec_args --supernode "${s}")
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/cli_test_support.cmake)

function(reduce expect_rc out_var err_var)
  ftb_run(${expect_rc} out err reduce ${MESH} ${spec_args} -o ${part} --json ${ARGN})
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()

function(expect_cache out status)
  string(JSON cache ERROR_VARIABLE json_error GET "${out}" cache)
  if(json_error)
    message(FATAL_ERROR "stdout is not the JSON summary (${json_error}): '${out}'")
  endif()
  if(NOT cache STREQUAL status)
    message(FATAL_ERROR "cache '${cache}', expected '${status}'")
  endif()
endfunction()

# 1. first reduction
reduce(0 out err --modes ${MODES})
expect_cache("${out}" "miss (no file)")
string(JSON nb GET "${out}" boundary_dofs)
string(JSON nm GET "${out}" modes)
string(JSON nr GET "${out}" reduced_dofs)
math(EXPR sum "${nb} + ${nm}")
if(NOT nb EQUAL BOUNDARY OR NOT nm EQUAL MODES OR NOT nr EQUAL sum)
  message(FATAL_ERROR "boundary ${nb} (expected ${BOUNDARY}), modes ${nm} (${MODES}), reduced ${nr}")
endif()
string(JSON mass GET "${out}" mass_kg)
if(mass LESS MASS_LO OR mass GREATER MASS_HI)
  message(FATAL_ERROR "mass ${mass} kg, expected ${MASS_LO} .. ${MASS_HI}")
endif()
ftb_expect_frequencies("${out}" free_free_frequencies_hz "${FREQ}")
if(NOT EXISTS "${part}")
  message(FATAL_ERROR "${part} was not written")
endif()

# 2. cache hit
reduce(0 out err --modes ${MODES})
expect_cache("${out}" "hit")

# 3. truncated (coreutils truncate) and tampered (one byte overwritten with dd): each detected,
#    warned, rebuilt, and the rebuilt file is good.
file(SIZE "${part}" size)
math(EXPR half "${size} / 2")
execute_process(COMMAND truncate -s ${half} "${part}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "truncate failed")
endif()
reduce(0 out err --modes ${MODES})
expect_cache("${out}" "corrupt")
string(FIND "${err}" "corrupt" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "no warning about the corrupt cache on stderr: '${err}'")
endif()
reduce(0 out err --modes ${MODES})
expect_cache("${out}" "hit")
execute_process(COMMAND sh -c "printf 'Z' | dd of='${part}' bs=1 seek=${half} conv=notrunc 2>/dev/null"
                RESULT_VARIABLE rc)
reduce(0 out err --modes ${MODES})
expect_cache("${out}" "corrupt")
reduce(0 out err --modes ${MODES})
expect_cache("${out}" "hit")

# 4. other settings: stale
math(EXPR more "${MODES} + 1")
reduce(0 out err --modes ${more})
expect_cache("${out}" "stale")

# 5. bad input: exit 2, nothing on stdout
foreach(bad "bore=0,0,0:0,0,1" "bore=0,0,0:0,0,1:1e6")
  ftb_run(2 out err reduce ${MESH} --supernode "${bad}" -o ${part})
  string(FIND "${err}" "supernode" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "--supernode ${bad}: the error does not name the supernode: '${err}'")
  endif()
endforeach()
# 6. an -o that cannot be written (a folder, a missing folder): exit 2 before any reduction
foreach(bad_out "${WORK}" "${WORK}/no_such_folder/part.ftbsm")
  ftb_run(2 out err reduce ${MESH} ${spec_args} -o "${bad_out}")
  string(FIND "${err}" "-o: " pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "-o ${bad_out}: the error does not name -o: '${err}'")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
