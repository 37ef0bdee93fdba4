# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DEXAMPLE_DIR=... -DWORK_DIR=... [-DCXX_COMPILER=...]
#       [-DCXX_COMPILER_LAUNCHER=...] -P check_sdk_consumer.cmake
#
# 1. cmake --install BUILD_DIR --prefix WORK_DIR/prefix, and check the installed layout;
# 2. configure and build EXAMPLE_DIR (sdk/examples/hertz-mindlin) out of tree against the
#    prefix, run its scene with the installed sudodem-run and compare the impact with
#    Hertz's closed form (contact duration, largest overlap and force, elastic rebound);
#    run the example's conformance tests (ctest) and the installed sudodem-compare;
# 3. build the example again for plugin ABI 99: the installed sudodem-run must refuse it
#    with exit status 2, naming the file and "plugin ABI 99".
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR SOURCE_DIR EXAMPLE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_sdk_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

# Only what the command line gives: no plugin directories from the environment.
unset(ENV{SUDODEM_PLUGIN_PATH})
unset(ENV{LD_LIBRARY_PATH})

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
cmake_host_system_information(RESULT jobs QUERY NUMBER_OF_LOGICAL_CORES)
if(NOT jobs OR jobs LESS 1)
  set(jobs 2)
endif()

set(failures "")
macro(fail msg)
  string(APPEND failures "  - ${msg}\n")
  message(STATUS "FAIL: ${msg}")
endmacro()

# Runs a command that must succeed; its output goes to WORK_DIR/<step>.log.
function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  file(WRITE ${WORK_DIR}/${name}.log "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step '${name}' failed (status ${rc}):\n  ${ARGN}\n${out}")
  endif()
  message(STATUS "ok: ${name}")
endfunction()

# --- 1. install ------------------------------------------------------------------------
step(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

file(STRINGS ${SOURCE_DIR}/sdk/include/sudodem/Abi.hpp abi_line REGEX "^#define[ \t]+SUDODEM_ABI_MAJOR[ \t]+[0-9]+")
string(REGEX MATCH "[0-9]+" abi_major "${abi_line}")

# The SDK headers, verbatim.
file(GLOB sdk_headers RELATIVE ${SOURCE_DIR}/sdk/include/sudodem ${SOURCE_DIR}/sdk/include/sudodem/*.hpp)
foreach(h IN LISTS sdk_headers)
  if(NOT EXISTS ${prefix}/include/sudodem/${h})
    fail("include/sudodem/${h} is not installed")
  else()
    file(SHA256 ${SOURCE_DIR}/sdk/include/sudodem/${h} a)
    file(SHA256 ${prefix}/include/sudodem/${h} b)
    if(NOT a STREQUAL b)
      fail("include/sudodem/${h} differs from sdk/include/sudodem/${h}")
    endif()
  endif()
endforeach()
# The kernel library: soname from the ABI major, the versioned file, the dev symlink.
if(NOT IS_SYMLINK ${prefix}/lib/libsudodem_core.so)
  fail("lib/libsudodem_core.so (the development symlink) is missing")
endif()
if(NOT EXISTS ${prefix}/lib/libsudodem_core.so.${abi_major})
  fail("lib/libsudodem_core.so.${abi_major} (the soname, ABI major ${abi_major}) is missing")
endif()
file(GLOB versioned ${prefix}/lib/libsudodem_core.so.*.*.*)
if(NOT versioned)
  fail("lib/libsudodem_core.so.<version> is missing")
endif()
foreach(f bin/sudodem-run bin/sudodem-compare bin/sudodem-conformance lib/cmake/SudoDEM/SudoDEMConformance.cmake lib/cmake/SudoDEM/SudoDEMConfig.cmake lib/cmake/SudoDEM/SudoDEMConfigVersion.cmake
          lib/cmake/SudoDEM/SudoDEMTargets.cmake lib/cmake/SudoDEM/SudoDEMPlugin.cmake)
  if(NOT EXISTS ${prefix}/${f})
    fail("${f} is not installed")
  endif()
endforeach()
# Every in-tree plugin of the staged tree, and nothing else (no test fixtures).
file(GLOB staged RELATIVE ${BUILD_DIR}/lib/sudodem/plugins ${BUILD_DIR}/lib/sudodem/plugins/libsudodem_*.so)
if(NOT staged)
  fail("no staged plugins in ${BUILD_DIR}/lib/sudodem/plugins")
endif()
foreach(p IN LISTS staged)
  if(NOT EXISTS ${prefix}/lib/sudodem/plugins/${p})
    fail("lib/sudodem/plugins/${p} is not installed")
  endif()
endforeach()
file(GLOB_RECURSE installed_so RELATIVE ${prefix} ${prefix}/*.so ${prefix}/*.so.*)
foreach(f IN LISTS installed_so)
  if(f MATCHES "fixture|notaplugin|nomanifest|nodoc")
    fail("${f} is installed, but test fixtures must not be")
  # The core, the plugins, and the CGAL reference checker that shape plugins' tests link
  # (SudoDEM::convex-reference).
  elseif(NOT f MATCHES "^lib/libsudodem_core\\.so" AND NOT f MATCHES "^lib/libsudodem_convex_reference\\.so"
         AND NOT f MATCHES "^lib/sudodem/plugins/libsudodem_[^/]+\\.so$")
    fail("unexpected installed library ${f}")
  endif()
endforeach()

# --- 2. the example plugin, out of tree ------------------------------------------------
set(configure_args -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_COMPILE_WARNING_AS_ERROR=ON)
if(CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(CXX_COMPILER_LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
endif()

set(hm ${WORK_DIR}/hm)
step(configure-example ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${hm} ${configure_args})
file(STRINGS ${hm}/CMakeCache.txt sudodem_dir REGEX "^SudoDEM_DIR:")
if(NOT sudodem_dir STREQUAL "SudoDEM_DIR:PATH=${prefix}/lib/cmake/SudoDEM")
  fail("the example found the wrong SudoDEM package: ${sudodem_dir}")
endif()
step(build-example ${CMAKE_COMMAND} --build ${hm} --parallel ${jobs})
set(plugin ${hm}/libsudodem_hertz-mindlin.so)
if(NOT EXISTS ${plugin})
  message(FATAL_ERROR "the example built no ${plugin}")
endif()

set(run ${prefix}/bin/sudodem-run)
set(scene ${EXAMPLE_DIR}/scenes/hertz-impact.json)

# The installed sudodem-run finds the installed plugins and, with --plugin-path, the new one.
execute_process(COMMAND ${run} --plugin-path ${hm} --plugins RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE ${WORK_DIR}/plugins.log "${out}${err}")
if(NOT rc EQUAL 0)
  fail("sudodem-run --plugins exited with ${rc}: ${err}")
endif()
foreach(p dem-basic collider-sap recorder)
  if(NOT out MATCHES "\n${p} +[^\n]* ${prefix}/lib/sudodem/plugins/libsudodem_${p}\\.so\n")
    fail("sudodem-run --plugins does not list ${p} from ${prefix}/lib/sudodem/plugins:\n${out}")
  endif()
endforeach()
if(NOT out MATCHES "\nhertz-mindlin +1\\.0\\.0 +[^\n]* ${plugin}\n")
  fail("sudodem-run --plugins does not list hertz-mindlin 1.0.0 from ${plugin}:\n${out}")
endif()

step(run-impact ${run} --plugin-path ${hm} ${scene} --out ${WORK_DIR}/impact)

# The closed form for two equal spheres of radius R, each moving at v towards the other:
#   1/E* = 2 (1 - nu^2)/E, R* = R/2, m* = m/2, v0 = 2 v
#   contact duration  t = 2.868 (m*^2 / (R* E*^2 v0))^(1/5)
#   largest overlap   d = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5), force (4/3) E* sqrt(R*) d^(3/2)
#   rebound: each sphere leaves at -v (elastic, no damping)
file(READ ${scene} doc)
string(JSON young GET "${doc}" materials 0 young)
string(JSON poisson GET "${doc}" materials 0 poisson)
string(JSON radius GET "${doc}" variables R)
string(JSON speed GET "${doc}" variables v)
string(JSON dt GET "${doc}" dt)
find_program(AWK NAMES awk mawk gawk REQUIRED)
set(awk_program [=[
NR == 1 { next }
{
  if ($5 > 0) { n++; if ($5 > dmax) dmax = $5; if ($6 > fmax) fmax = $6 }
  v0x = $3; v1x = $4; mass = $7; rows++
}
function rel(a, b) { return a > b ? (a - b) / b : (b - a) / b }
END {
  Es = E / (2 * (1 - nu * nu)); Rs = R / 2; ms = mass / 2; u = 2 * v
  tc = 2.868 * exp(log(ms * ms / (Rs * Es * Es * u)) / 5)
  dm = exp(0.4 * log(15 * ms * u * u / (16 * Es * sqrt(Rs))))
  fm = 4 / 3 * Es * sqrt(Rs) * dm * sqrt(dm)
  t = n * dt
  printf "rows %d, steps in contact %d\n", rows, n
  printf "contact duration %.6g s, Hertz %.6g s (%+.3f%%)\n", t, tc, 100 * (t - tc) / tc
  printf "largest overlap %.6g m, Hertz %.6g m (%+.3f%%)\n", dmax, dm, 100 * (dmax - dm) / dm
  printf "largest force %.6g N, Hertz %.6g N (%+.3f%%)\n", fmax, fm, 100 * (fmax - fm) / fm
  printf "rebound velocities %.8g %.8g m/s, elastic %.8g %.8g m/s\n", v0x, v1x, -v, v
  bad = 0
  if (n == 0) { print "FAIL: the spheres never touched"; exit 1 }
  if (rel(t, tc) > 0.02) { print "FAIL: contact duration off by more than 2%"; bad = 1 }
  if (rel(dmax, dm) > 0.02) { print "FAIL: largest overlap off by more than 2%"; bad = 1 }
  if (rel(fmax, fm) > 0.03) { print "FAIL: largest force off by more than 3%"; bad = 1 }
  if (rel(-v0x, v) > 0.005 || rel(v1x, v) > 0.005) { print "FAIL: rebound not elastic to 0.5%"; bad = 1 }
  if ($5 != 0) { print "FAIL: still in contact at the end of the run"; bad = 1 }
  exit bad
}
]=])
file(WRITE ${WORK_DIR}/hertz.awk "${awk_program}")
execute_process(COMMAND ${AWK} -v E=${young} -v nu=${poisson} -v R=${radius} -v v=${speed} -v dt=${dt}
                        -f ${WORK_DIR}/hertz.awk ${WORK_DIR}/impact/impact.dat
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "hertz-impact:\n${out}${err}")
if(NOT rc EQUAL 0)
  fail("the impact does not match Hertz's closed form (see above)")
endif()

# The SDK's conformance tests, as the example's own ctest (sudodem_add_conformance_tests).
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${hm} --output-on-failure
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE ${WORK_DIR}/conformance.log "${out}${err}")
if(NOT rc EQUAL 0)
  fail("the conformance tests of the example failed (status ${rc}):\n${out}${err}")
elseif(NOT out MATCHES "conformance_hertz-mindlin")
  fail("the example's ctest has no conformance_hertz-mindlin test:\n${out}")
else()
  message(STATUS "ok: conformance")
endif()

# The installed sudodem-compare: the plugin against itself gives no difference.
execute_process(COMMAND ${prefix}/bin/sudodem-compare --a ${hm} --b ${hm} --scene ${scene} --steps 400
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE ${WORK_DIR}/compare.log "${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "no difference beyond tolerance")
  fail("installed sudodem-compare --a/--b with the same plugin exited with ${rc}:\n${out}${err}")
else()
  message(STATUS "ok: compare")
endif()

# --- 3. a plugin for another ABI major is refused --------------------------------------
set(hm99 ${WORK_DIR}/hm-abi99)
step(configure-abi99 ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${hm99} ${configure_args}
     -DCMAKE_CXX_FLAGS=-DSUDODEM_PLUGIN_ABI_MAJOR=99)
step(build-abi99 ${CMAKE_COMMAND} --build ${hm99} --parallel ${jobs})
set(plugin99 ${hm99}/libsudodem_hertz-mindlin.so)
execute_process(COMMAND ${run} --plugin-path ${hm99} ${scene} --out ${WORK_DIR}/impact-abi99
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE ${WORK_DIR}/run-abi99.log "${out}${err}")
message(STATUS "ABI 99 plugin: status ${rc}: ${err}")
if(NOT rc EQUAL 2)
  fail("sudodem-run with a plugin for ABI 99 exited with status ${rc}, not 2")
endif()
string(FIND "${err}" "${plugin99}" at_file)
string(FIND "${err}" "plugin ABI 99" at_abi)
if(at_file LESS 0 OR at_abi LESS 0)
  fail("the refusal does not name ${plugin99} and 'plugin ABI 99':\n${err}")
endif()

if(failures)
  message(FATAL_ERROR "sdk_consumer failed:\n${failures}")
endif()
message(STATUS "sdk_consumer: all checks passed")
