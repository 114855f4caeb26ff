# Runs `reach` to export a scene, then the Khronos glTF-Validator on every
# .glb it wrote; fails on any error or warning (infos and hints are shown):
#   cmake -DREACH=<exe> -DARGS="figure10 --size 64x48 ..." -DOUT_DIR=<dir>
#         -DNODE=<node> -DVALIDATOR=<tools/gltf_validator/validate.mjs> -P validate_gltf.cmake
cmake_minimum_required(VERSION 3.25)

foreach(var REACH ARGS OUT_DIR NODE VALIDATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "validate_gltf.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT NODE OR NOT EXISTS "${NODE}")
  message(FATAL_ERROR "Node.js is not installed: scripts/deps.sh installs it (nodejs, npm) and the validator")
endif()
get_filename_component(validator_dir "${VALIDATOR}" DIRECTORY)
if(NOT EXISTS "${validator_dir}/node_modules/gltf-validator/package.json")
  message(FATAL_ERROR "the Khronos glTF-Validator is not installed in ${validator_dir}/node_modules: "
                      "run scripts/deps.sh (npm ci there)")
endif()

file(REMOVE_RECURSE "${OUT_DIR}")
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND "${REACH}" ${args} --out "${OUT_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "reach ${ARGS} failed (${rc}):\n${out}\n${err}")
endif()
file(GLOB files "${OUT_DIR}/*.glb")
if(NOT files)
  message(FATAL_ERROR "reach ${ARGS} wrote no .glb into ${OUT_DIR}:\n${out}")
endif()
execute_process(COMMAND "${NODE}" "${VALIDATOR}" ${files} RESULT_VARIABLE rc OUTPUT_VARIABLE report
                ERROR_VARIABLE report_err)
message(STATUS "${report}${report_err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the glTF-Validator found errors or warnings (exit ${rc})")
endif()
