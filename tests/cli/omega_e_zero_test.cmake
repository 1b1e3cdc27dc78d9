# `davit-cli run` on a following-sea cell whose encounter frequency is exactly 0 (issue 15,
# item 1; tests/data/study/omega_e_zero/README.md): without restraints a clean exit 1 with one
# line naming the cell and the fix (the exception must not escape the OpenMP loop: that was a
# SIGABRT, exit 134); with restraints exit 0 and every polar value finite.
# Called with -DCLI=<davit-cli> -DDATA=<tests/data/study/omega_e_zero> -DWORK=<scratch folder>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

execute_process(COMMAND ${CLI} run ${DATA}/free.davit --out ${WORK}/free --no-cache --quiet
                --no-plots RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "free.davit: exit ${rc}, expected 1\n${out}\n${err}")
endif()
foreach(pattern "the motions failed at 10 kn, μ = 0°" "singular" "restraints")
  string(FIND "${err}" "${pattern}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "free.davit: expected '${pattern}' in the message:\n${err}")
  endif()
endforeach()
if(EXISTS ${WORK}/free/summary.json)
  message(FATAL_ERROR "free.davit: a failed run left ${WORK}/free/summary.json")
endif()

execute_process(COMMAND ${CLI} run ${DATA}/restrained.davit --out ${WORK}/restrained --no-cache
                --quiet --no-plots RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "restrained.davit: exit ${rc}, expected 0\n${out}\n${err}")
endif()
file(GLOB csvs ${WORK}/restrained/polar/*.csv)
list(LENGTH csvs n)
if(n LESS 27)
  message(FATAL_ERROR "restrained.davit: ${n} polar CSV files, expected at least 27")
endif()
foreach(f ${csvs})
  file(STRINGS ${f} lines REGEX "^[0-9]")
  foreach(line ${lines})
    if(line MATCHES "nan|inf")
      message(FATAL_ERROR "restrained.davit: not finite in ${f}: ${line}")
    endif()
  endforeach()
endforeach()

# `davit-cli motions --with` applies the second vessel's alongside lines as `run` does (issue 16):
# the box boat of boat_lines.json has no other restraint in sway and yaw, so at ω_e = 0 the
# equations are singular without the lines (exit 1) and regular with them.
execute_process(COMMAND ${CLI} motions ${DATA}/ship_restrained.json --with ${DATA}/boat_lines.json
                --speeds-kn 10 --headings 0 --omega 1.2,1.906261906058 --out ${WORK}/motions
                --quiet RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "motions --with boat_lines.json: exit ${rc}, expected 0\n${out}\n${err}")
endif()
file(READ ${WORK}/motions/motions.txt info)
string(FIND "${info}" "held alongside" at)
if(at EQUAL -1)
  message(FATAL_ERROR "motions.txt does not name the alongside lines:\n${info}")
endif()
file(STRINGS ${WORK}/motions/raos.csv rows REGEX "^box boat on lines,")
list(LENGTH rows n)
if(NOT n EQUAL 12)
  message(FATAL_ERROR "raos.csv: ${n} rows of the boat, expected 12 (2 frequencies x 6 modes)")
endif()
foreach(line ${rows})
  if(line MATCHES "nan|inf")
    message(FATAL_ERROR "motions --with: not finite: ${line}")
  endif()
endforeach()
