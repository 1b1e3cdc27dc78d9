# End-to-end test of `davit-cli db` on caches written by store_writer_helper and on the damaged
# caches of tests/data/cache (README.md there says how each was made).
# Called with -DCLI=<davit-cli> -DHELPER=<store_writer_helper> -DWORK=<scratch folder>
# -DDATA=<tests/data/cache>.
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

function(expect_not_in text pattern)
  string(FIND "${text}" "${pattern}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "did not expect '${pattern}' in:\n${text}")
  endif()
endfunction()

# The one line starting with "davit-cli: error: " (exit 1 messages are one line).
function(expect_error_line text pattern)
  string(REPLACE ";" "," text "${text}") # a ';' would split the list of matches
  string(REPLACE ";" "," pattern "${pattern}")
  string(REGEX MATCHALL "davit-cli: error: [^\n]*" lines "${text}")
  list(LENGTH lines n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "expected one 'davit-cli: error:' line, got ${n} in:\n${text}")
  endif()
  expect_in("${lines}" "${pattern}")
endfunction()

run(0 ${HELPER} ${cache} aaaaaa0000000000run1 12 --points 2)
run(0 ${HELPER} ${cache} bbbbbb0000000000run2 5 --blobs)
run(0 ${CLI} db info --cache ${cache})
expect_in("${out}" "hydrodynamic runs: 2 (2 complete), 17 frequency rows")
expect_in("${out}" "aaaaaa0000000000")
expect_in("${out}" "motion")
run(0 ${CLI} db --cache ${cache} check)
expect_in("${out}" ": ok")

# Export by prefix as CSV and WAMIT (writers of hydro/io), and 'latest'.
run(0 ${CLI} db export aaaaaa --cache ${cache} --format csv --out ${WORK}/csv)
foreach(f added_mass.csv damping.csv excitation.csv added_mass_limits.csv run.json)
  if(NOT EXISTS ${WORK}/csv/${f})
    message(FATAL_ERROR "db export csv did not write ${f}")
  endif()
endforeach()
# 12 frequencies x 12 x 12 modes of added mass: 1728 data lines.
file(STRINGS ${WORK}/csv/added_mass.csv lines REGEX "^[0-9]")
list(LENGTH lines n)
if(NOT n EQUAL 1728)
  message(FATAL_ERROR "added_mass.csv has ${n} data lines, expected 1728")
endif()
run(0 ${CLI} db export latest --cache ${cache} --format wamit --out ${WORK}/wamit)
expect_in("${out}" "bbbbbb0000000000")
foreach(f davit.1 davit.3 run.json)
  if(NOT EXISTS ${WORK}/wamit/${f})
    message(FATAL_ERROR "db export wamit did not write ${f}")
  endif()
endforeach()

# Bad input: exit 1 with one line; bad usage: exit 2.
run(1 ${CLI} db export cccccc --cache ${cache} --out ${WORK}/x)
expect_in("${out}" "no hydrodynamic run")
run(2 ${CLI} db export aaaaaa --cache ${cache} --format xls --out ${WORK}/x)
run(2 ${CLI} db prune --cache ${cache})
run(2 ${CLI} db frobnicate --cache ${cache})

# Prune to 0 MB removes everything; clear on an empty cache works.
run(0 ${CLI} db prune --cache ${cache} --max-age-days 1)
expect_in("${out}" "removed 0 hydrodynamic runs")
run(0 ${CLI} db prune --cache ${cache} --max-size-mb 0)
expect_in("${out}" "removed 2 hydrodynamic runs and 6 result blobs")
run(0 ${HELPER} ${cache} aaaaaa0000000000run1 3)
run(0 ${CLI} db clear --cache ${cache})
run(0 ${CLI} db info --cache ${cache})
expect_in("${out}" "hydrodynamic runs: 0")

# A random-bytes file is moved aside and replaced; check says so and fails (exit 1), the next
# check finds the fresh cache sound.
string(RANDOM LENGTH 8192 junk)
file(WRITE ${WORK}/junk.sqlite "${junk}")
run(1 ${CLI} db check --cache ${WORK}/junk.sqlite)
expect_error_line("${out}" "junk.sqlite.corrupt-")
file(GLOB aside ${WORK}/junk.sqlite.corrupt-*)
if(NOT aside)
  message(FATAL_ERROR "the damaged file was not kept aside")
endif()
run(0 ${CLI} db check --cache ${WORK}/junk.sqlite)
expect_in("${out}" "junk.sqlite: ok")

# ---- the damaged caches of tests/data/cache (issue 15); always on copies ----
foreach(f complete hydro_row_damaged polar_bitflip header_offset41)
  file(COPY_FILE ${DATA}/${f}.sqlite ${WORK}/${f}.sqlite)
endforeach()
run(0 ${CLI} db check --cache ${WORK}/complete.sqlite)
expect_in("${out}" "complete.sqlite: ok")

# 64 bytes of a frequency row overwritten: check names the row and fails; info still works;
# export refuses to leave the row out.
run(1 ${CLI} db check --cache ${WORK}/hydro_row_damaged.sqlite)
expect_in("${out}" "hydro_row_damaged.sqlite: hydro row ω = 0.05 rad/s of run cccccc000000 is damaged: checksum mismatch")
expect_error_line("${out}" "hydro_row_damaged.sqlite has 1 problem(s) (1 damaged entries")
run(0 ${CLI} db info --cache ${WORK}/hydro_row_damaged.sqlite)
expect_in("${out}" "2 frequency rows")
run(1 ${CLI} db export cccccc --cache ${WORK}/hydro_row_damaged.sqlite --out ${WORK}/xd)
expect_in("${out}" "hydro row ω = 0.05 rad/s of run cccccc000000 is damaged (checksum mismatch)")
expect_error_line("${out}" "has 1 damaged frequency rows")

# One bit flipped in a polar grid's parameter name (lateral -> laterql): found by its checksum.
run(1 ${CLI} db check --cache ${WORK}/polar_bitflip.sqlite)
expect_in("${out}" "polar_bitflip.sqlite: polar blob cccccc000000 is damaged: checksum mismatch")
expect_error_line("${out}" "polar_bitflip.sqlite has 1 problem(s)")

# A header damaged at offset 41 ("unsupported file format"): set aside like other damage; info
# works on the fresh cache (exit 0, the warning names both paths), check fails (exit 1).
run(0 ${CLI} db info --cache ${WORK}/header_offset41.sqlite)
expect_in("${out}" "unsupported file format")
expect_in("${out}" "header_offset41.sqlite.corrupt-")
expect_in("${out}" "hydrodynamic runs: 0")
file(COPY_FILE ${DATA}/header_offset41.sqlite ${WORK}/header2.sqlite)
run(1 ${CLI} db check --cache ${WORK}/header2.sqlite)
expect_error_line("${out}" "header2.sqlite was damaged (unsupported file format): moved it to")

# --read-only: served, never changed; maintenance refused with one line.
file(SHA256 ${DATA}/complete.sqlite before)
run(0 ${CLI} db check --read-only --cache ${WORK}/complete.sqlite)
expect_in("${out}" "complete.sqlite: ok (read-only: it was opened read-only)")
run(0 ${CLI} db export latest --read-only --cache ${WORK}/complete.sqlite --out ${WORK}/ro_csv)
run(1 ${CLI} db clear --read-only --cache ${WORK}/complete.sqlite)
expect_error_line("${out}" "cannot clear: the cache is read-only")
run(1 ${CLI} db prune --max-size-mb 0 --read-only --cache ${WORK}/complete.sqlite)
expect_error_line("${out}" "cannot prune: the cache is read-only")
file(SHA256 ${WORK}/complete.sqlite after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "a read-only use changed complete.sqlite")
endif()

# A complete cache on a read-only file system (a read-only bind mount in a private mount
# namespace: needs CAP_SYS_ADMIN, which the project machine and CI have as root): info, check
# and export work, clear is refused, the file is unchanged.
file(MAKE_DIRECTORY ${WORK}/rofs)
file(COPY_FILE ${DATA}/complete.sqlite ${WORK}/rofs/complete.sqlite)
execute_process(COMMAND unshare -m true RESULT_VARIABLE can_unshare OUTPUT_QUIET ERROR_QUIET)
if(can_unshare EQUAL 0)
  set(mount "mount --bind ${WORK}/rofs ${WORK}/rofs && mount -o remount,bind,ro ${WORK}/rofs")
  set(c ${WORK}/rofs/complete.sqlite)
  run(0 unshare -m sh -c "${mount} && ${CLI} db info --cache ${c}")
  expect_in("${out}" "(read-only: it is on a read-only file system)")
  expect_in("${out}" "hydrodynamic runs: 1 (1 complete), 2 frequency rows")
  run(0 unshare -m sh -c "${mount} && ${CLI} db check --cache ${c}")
  expect_in("${out}" "complete.sqlite: ok (read-only: it is on a read-only file system)")
  run(0 unshare -m sh -c "${mount} && ${CLI} db export latest --cache ${c} --out ${WORK}/rofs_csv")
  run(1 unshare -m sh -c "${mount} && ${CLI} db clear --cache ${c}")
  expect_error_line("${out}" "cannot clear: the cache is read-only (it is on a read-only file system)")
  file(SHA256 ${c} after)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "the read-only file system case changed complete.sqlite")
  endif()
else()
  message(WARNING "read-only file system part skipped: 'unshare -m' is not permitted here")
endif()

# DAVIT_CACHE is honoured when --cache is absent.
set(ENV{DAVIT_CACHE} ${WORK}/env.sqlite)
run(0 ${CLI} db info)
expect_in("${out}" "env.sqlite")
file(REMOVE_RECURSE ${WORK})
