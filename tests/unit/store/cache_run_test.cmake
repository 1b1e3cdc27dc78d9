# `davit-cli run` on a damaged and on a read-only cache (issue 15, items 2 and 9), with the small
# study of tests/data/cache/tiny_study (a box ship and a box boat, a few seconds).
# Called with -DCLI=<davit-cli> -DHELPER=<store_writer_helper> -DWORK=<scratch folder>
# -DSTUDY=<tests/data/cache/tiny_study/study.davit>.
#
# Reference: the same study run on a fresh cache. The panel method, the motions and the
# statistics are deterministic (no reductions whose order depends on the threads), so a
# damaged entry that is recomputed gives the very same numbers: the polar CSV files of every run
# must be byte-identical to the reference run's.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(cache ${WORK}/cache.sqlite)

function(run expect_rc)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${expect_rc}")
    message(FATAL_ERROR "'${ARGN}' exited ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_in text pattern)
  string(FIND "${text}" "${pattern}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${pattern}' in:\n${text}")
  endif()
endfunction()

# Every polar CSV of run `dir` is byte-identical to the reference run's, and there is no other.
function(expect_same_polar dir)
  file(GLOB ref RELATIVE ${WORK}/ref/polar ${WORK}/ref/polar/*.csv)
  file(GLOB got RELATIVE ${dir}/polar ${dir}/polar/*.csv)
  list(LENGTH ref n)
  if(NOT n EQUAL 39)
    message(FATAL_ERROR "the reference run wrote ${n} polar CSV files, expected 39 (9 x 4 "
                        "configurations and differences + 3 operability maps)")
  endif()
  if(NOT "${ref}" STREQUAL "${got}")
    message(FATAL_ERROR "${dir}/polar holds other files than the reference:\n${got}")
  endif()
  foreach(f ${ref})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/ref/polar/${f}
                            ${dir}/polar/${f} RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "${dir}/polar/${f} differs from the reference run's")
    endif()
  endforeach()
endfunction()

set(runargs ${STUDY} --no-plots --quiet --cache)
run(0 ${CLI} run ${runargs} ${cache} --out ${WORK}/ref)
file(READ ${WORK}/ref/polar/relative_lateral_displacement_alone.csv csv)
string(FIND "${csv}" "nan" nan)
if(NOT nan EQUAL -1)
  message(FATAL_ERROR "the reference run holds NaN")
endif()
file(COPY_FILE ${cache} ${WORK}/clean.sqlite)

# The damage of the issue: one bit of the polar grids' blob flipped in a parameter name
# ("relative_lateral" -> "relative_laterql") and 64 bytes of a frequency row overwritten
# (0xff: NaN if they were read). check names both; a run recomputes both (warnings name them),
# writes the same numbers under the right names, and replaces them in the cache.
run(0 ${HELPER} damage ${cache} relative_lateral_displacement 14 --flip-bit 4)
run(0 ${HELPER} damage ${cache} DHF1 100 --overwrite 64)
run(1 ${CLI} db check --cache ${cache})
expect_in("${out}" "polar blob")
expect_in("${out}" "hydro row ω =")
expect_in("${out}" "is damaged: checksum mismatch")
expect_in("${out}" "davit-cli: error: the cache ${cache} has 2 problem(s) (2 damaged entries")
run(0 ${CLI} run ${runargs} ${cache} --out ${WORK}/damaged)
expect_in("${out}" "is damaged (checksum mismatch); it is treated as missing")
expect_same_polar(${WORK}/damaged)
file(READ ${WORK}/damaged/summary.json summary)
expect_in("${summary}" "\"frequencies_computed\": 1,")
run(0 ${CLI} db check --cache ${cache})
expect_in("${out}" "cache.sqlite: ok")

# A complete cache on a read-only file system (read-only bind mount in a private mount
# namespace): the run is served from it, computes what it lacks without storing it, and says
# so; the file is unchanged. A row is damaged first so that there is something to compute.
execute_process(COMMAND unshare -m true RESULT_VARIABLE can_unshare OUTPUT_QUIET ERROR_QUIET)
if(can_unshare EQUAL 0)
  file(MAKE_DIRECTORY ${WORK}/rofs)
  file(COPY_FILE ${WORK}/clean.sqlite ${WORK}/rofs/cache.sqlite)
  run(0 ${HELPER} damage ${WORK}/rofs/cache.sqlite DHF1 100 --overwrite 64)
  file(SHA256 ${WORK}/rofs/cache.sqlite before)
  set(mount "mount --bind ${WORK}/rofs ${WORK}/rofs && mount -o remount,bind,ro ${WORK}/rofs")
  string(REPLACE ";" " " runline "${CLI} run ${runargs} ${WORK}/rofs/cache.sqlite")
  run(0 unshare -m sh -c "${mount} && ${runline} --out ${WORK}/readonly")
  expect_in("${out}" "is read-only (it is on a read-only file system): results are computed but not stored")
  # ... and the run's warnings (summary.json, the application's messages) say so too.
  file(READ ${WORK}/readonly/summary.json summary)
  expect_in("${summary}" "is read-only (it is on a read-only file system): results found in it are used, results computed now are not stored")
  expect_same_polar(${WORK}/readonly)
  file(SHA256 ${WORK}/rofs/cache.sqlite after)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "the run changed the cache on the read-only file system")
  endif()
else()
  message(WARNING "read-only file system part skipped: 'unshare -m' is not permitted here")
endif()
file(REMOVE_RECURSE ${WORK})
