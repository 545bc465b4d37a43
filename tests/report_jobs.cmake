# cmake -P script of the CTest report.jobs-same: the report of the same scenes written one scene at
# a time (--jobs 1) and several at once (--jobs 3, more than the scenes' renders need, so that
# scenes overlap) must hold the same rows, field for field, images included; only the engine's
# times may differ. Arguments: -DCROSSCHECK=… -DSCENES=… -DREFERENCES=… -DOUT=… -DGLOB=…
foreach(jobs 1 3)
    execute_process(
        COMMAND ${CROSSCHECK} report --out ${OUT}/jobs-${jobs} --jobs ${jobs} --no-stability
                --no-attribution --scenes ${GLOB} --scenes-dir ${SCENES} --references ${REFERENCES}
        RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "report --jobs ${jobs} exited ${rc}: ${out}${err}")
    endif()
    file(READ ${OUT}/jobs-${jobs}/results.json json)
    string(REGEX REPLACE "\"engine_seconds\": *[0-9.e+-]+" "\"engine_seconds\": T" json "${json}")
    set(results_${jobs} "${json}")
    message("${out}")
endforeach()
if(NOT results_1 STREQUAL results_3)
    message(FATAL_ERROR "results.json of --jobs 1 and --jobs 3 differ beyond the engine's times: "
                        "compare ${OUT}/jobs-1/results.json and ${OUT}/jobs-3/results.json")
endif()
message("results.json of --jobs 1 and --jobs 3: the same rows")
