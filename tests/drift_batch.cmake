# The drift tests of a renderer from one batched `crosscheck refs --check` (tests/scene_tests.cmake.in):
#   cmake -DBIN=crosscheck -DRENDERER=blender -DREFERENCES=DIR -DLOG=FILE -DSCENES=a.json;b.json
#         -P drift_batch.cmake
#     runs the check of every scene in one process (Blender started once for all of them) and
#     writes its output to LOG; passes when the check ran to its summary line, whatever it found.
#   cmake -DRENDERER=blender -DLOG=FILE -DSCENE=name -P drift_batch.cmake
#     prints the batch's lines about the scene; passes when one says it was reproduced.
if(DEFINED SCENES)
    file(REMOVE "${LOG}")
    execute_process(
        COMMAND "${BIN}" refs --check --renderer "${RENDERER}" --references "${REFERENCES}" ${SCENES}
        OUTPUT_FILE "${LOG}" ERROR_VARIABLE _stderr RESULT_VARIABLE _status)
    file(READ "${LOG}" _out)
    message("${_out}${_stderr}")
    if(NOT _out MATCHES "refs --check: ${RENDERER} [0-9]+ reproduced")
        message(FATAL_ERROR "refs --check did not finish (exit status ${_status})")
    endif()
    return()
endif()

if(NOT EXISTS "${LOG}")
    message(FATAL_ERROR "no batch output at ${LOG}: the batch test did not run")
endif()
file(STRINGS "${LOG}" _lines REGEX "^${SCENE} \\(${RENDERER}\\): ")
if(NOT _lines)
    message(FATAL_ERROR "${LOG} says nothing of ${SCENE} (${RENDERER})")
endif()
set(_reproduced FALSE)
foreach(_line IN LISTS _lines)
    message("${_line}")
    if(_line MATCHES "^${SCENE} \\(${RENDERER}\\): reproduced \\(")
        set(_reproduced TRUE)
    endif()
endforeach()
if(NOT _reproduced)
    message(FATAL_ERROR "${SCENE} (${RENDERER}) was not reproduced")
endif()
