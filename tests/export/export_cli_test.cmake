# Runs `openfab export` on a world and checks the result: exit code 0, the
# manifest names the printer and counts voxels, and a bad printer name is
# an input error (exit code 2) naming the profile.
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${OPENFAB}" export "${WORLD}" --printer "${PRINTER}" -o "${OUT}" -q
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "openfab export failed (${rc}): ${err}")
endif()
file(READ "${OUT}/export-manifest.json" manifest)
string(JSON name GET "${manifest}" profile name)
if(NOT name STREQUAL PRINTER)
  message(FATAL_ERROR "manifest names printer '${name}', expected '${PRINTER}'")
endif()
string(JSON voxels GET "${manifest}" voxels materials 0 voxels)
if(voxels LESS_EQUAL 0)
  message(FATAL_ERROR "manifest counts no voxels of the first material")
endif()
execute_process(COMMAND "${OPENFAB}" export "${WORLD}" --printer no-such-printer -o "${OUT}-bad" -q
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no-such-printer")
  message(FATAL_ERROR "unknown printer: expected exit 2 naming it, got ${rc}: ${err}")
endif()
