# `davit-cli simulate` end to end (issue 21 phase 2) on tests/data/study/simulate/linear.davit:
#  - the files and the JSON keys of docs/cli.md ("simulate"), finite values;
#  - the same seed gives the same timeseries.csv bytes, another seed other bytes;
#  - bad input exits 1 with one line naming the value and the fix, and leaves no file in DIR
#    (cell, duration, step, missing study, configuration, a free-floating boat without
#    restoring, a statically unstable cell, a step beyond the Runge-Kutta bound).
# Called with -DCLI=<davit-cli> -DDATA=<tests/data/study/simulate> -DWORK=<scratch folder>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(study ${DATA}/linear.davit)
set(cache ${WORK}/cache.sqlite) # the first run solves the panel method, the others reuse it
set(cell --speed-kn 0 --heading-deg 135 --duration 150 --dt 0.1 --components 100)

function(simulate out seed)
  execute_process(COMMAND ${CLI} simulate ${study} ${cell} --seed ${seed} --out ${out}
                  --cache ${cache} --quiet ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "simulate --seed ${seed} ${ARGN}: exit ${rc}\n${o}\n${e}")
  endif()
endfunction()

simulate(${WORK}/a 1)
simulate(${WORK}/b 1)
simulate(${WORK}/c 2)
simulate(${WORK}/d 1 --linear --configuration alone)

# Files and keys.
foreach(dir a d)
  foreach(f timeseries.csv statistics.json)
    if(NOT EXISTS ${WORK}/${dir}/${f})
      message(FATAL_ERROR "simulate: ${WORK}/${dir}/${f} missing")
    endif()
  endforeach()
  file(GLOB left ${WORK}/${dir}/*.tmp*)
  if(left)
    message(FATAL_ERROR "simulate: temporary files left: ${left}")
  endif()
  file(READ ${WORK}/${dir}/statistics.json json)
  foreach(p crane_tip_vertical_acceleration crane_tip_vertical_velocity_rel_surface
            boat_vertical_acceleration relative_vertical_velocity relative_lateral_velocity
            relative_vertical_displacement relative_lateral_displacement boat_roll ship_roll)
    foreach(key time_domain.rms time_domain.significant time_domain.max
                frequency_domain.rms frequency_domain.significant)
      string(REPLACE "." ";" path ${key})
      string(JSON v ERROR_VARIABLE err GET "${json}" ${p} ${path})
      if(err OR NOT v MATCHES "^[0-9]")
        message(FATAL_ERROR "statistics.json (${dir}): ${p}.${key} = '${v}' ${err}")
      endif()
    endforeach()
    string(JSON t ERROR_VARIABLE err TYPE "${json}" ${p} time_domain limit_exceedances)
    if(err)
      message(FATAL_ERROR "statistics.json (${dir}): ${p}.time_domain.limit_exceedances: ${err}")
    endif()
  endforeach()
  # The study gives a boat_roll limit (1 deg significant): a count; none for ship_roll: null.
  string(JSON n GET "${json}" boat_roll time_domain limit_exceedances)
  string(JSON lim GET "${json}" boat_roll time_domain limit)
  string(JSON t TYPE "${json}" ship_roll time_domain limit_exceedances)
  if(NOT n MATCHES "^[0-9]+$" OR NOT lim EQUAL 1 OR NOT t STREQUAL "NULL")
    message(FATAL_ERROR "statistics.json (${dir}): boat_roll exceedances '${n}', limit '${lim}',"
                        " ship_roll exceedances type '${t}'")
  endif()
  string(JSON conf GET "${json}" simulation configuration)
  string(JSON model GET "${json}" simulation model)
  message(STATUS "${dir}: ${conf}, ${model}")
endforeach()
string(JSON conf GET "${json}" simulation configuration)
if(NOT conf STREQUAL "alone")
  message(FATAL_ERROR "--configuration alone gave '${conf}'")
endif()

file(STRINGS ${WORK}/a/timeseries.csv header REGEX "^time_s,")
foreach(col ship_surge_m boat_yaw_rad crane_tip_vertical_acceleration_m_s2 relative_lateral_velocity_m_s boat_roll_deg
            ship_roll_deg relative_lateral_displacement_m wave_elevation_m
            surface_below_crane_tip_m)
  string(FIND "${header}" "${col}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "timeseries.csv: column ${col} missing in ${header}")
  endif()
endforeach()
file(STRINGS ${WORK}/a/timeseries.csv rows REGEX "^[0-9]")
list(LENGTH rows n)
if(NOT n EQUAL 1501) # 150 s / 0.1 s + the sample at t = 0
  message(FATAL_ERROR "timeseries.csv: ${n} rows, expected 1501")
endif()
foreach(line ${rows})
  if(line MATCHES "nan|inf")
    message(FATAL_ERROR "timeseries.csv: not finite: ${line}")
  endif()
endforeach()

# Seeds.
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/a/timeseries.csv
                ${WORK}/b/timeseries.csv RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the same seed gave different timeseries.csv bytes")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/a/timeseries.csv
                ${WORK}/c/timeseries.csv RESULT_VARIABLE same)
if(same EQUAL 0)
  message(FATAL_ERROR "seeds 1 and 2 gave identical timeseries.csv")
endif()

# Bad input: exit 1, one line on stderr with the expected text, nothing in the folder.
function(refused name expected)
  set(out ${WORK}/bad_${name})
  execute_process(COMMAND ${CLI} simulate ${ARGN} --out ${out} --cache ${cache} --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  string(STRIP "${e}" e)
  string(FIND "${e}" "\n" nl)
  string(FIND "${e}" "${expected}" at)
  if(NOT rc EQUAL 1 OR NOT nl EQUAL -1 OR at EQUAL -1)
    message(FATAL_ERROR "${name}: exit ${rc}, expected 1 with one line containing "
                        "'${expected}':\n${e}")
  endif()
  if(EXISTS ${out})
    message(FATAL_ERROR "${name}: a refused run left ${out}")
  endif()
  message(STATUS "${name}: ${e}")
endfunction()
set(ok --heading-deg 135 --duration 100 --seed 1)
refused(speed "0, 2 kn" ${study} --speed-kn 3 ${ok})
refused(heading "90, 135, 180" ${study} --speed-kn 0 --heading-deg 100 --duration 100 --seed 1)
refused(duration "0 < T <= 1e6 s" ${study} --speed-kn 0 --heading-deg 135 --duration 0 --seed 1)
refused(negative_duration "-5 s" ${study} --speed-kn 0 --heading-deg 135 --duration -5
        --seed 1)
refused(dt "dt <= 5 s" ${study} --speed-kn 0 ${ok} --dt 50)
refused(dt_zero "--dt" ${study} --speed-kn 0 ${ok} --dt 0)
refused(missing_study "no_such.davit" ${DATA}/no_such.davit --speed-kn 0 ${ok})
refused(configuration "alone|interaction|free_floating" ${study} --speed-kn 0 ${ok} --configuration both)
# free_floating is a configuration (not "unknown"), but this boat has no helm: refused.
refused(free_floating "no restoring in box boat on lines" ${study} --speed-kn 0 ${ok}
        --configuration free_floating)
refused(unstable "statically unstable" ${study} --speed-kn 2 --heading-deg 180 --duration 100
        --seed 1)
# Within --dt <= T/20 but beyond the Runge-Kutta stability bound of the model (known only after
# the study run): refused with the largest allowed step, nothing written.
refused(dt_unstable "Runge-Kutta stability" ${study} --speed-kn 0 ${ok} --dt 4)
