# Installs the build tree into a scratch prefix outside the source tree,
# then configures, builds and installs tests/consumer against it, as an
# outside project would, and runs it from the prefix: it must find the
# installed resources there, and REACH_RESOURCES_DIR must override them.
#   cmake -DREACH_BINARY_DIR=<build> -DREACH_SOURCE_DIR=<source>
#         -DCONSUMER_SOURCE_DIR=<tests/consumer> -DWORK_NAME=<name> -P run_consumer.cmake
set(temp "$ENV{TMPDIR}")
if(NOT temp)
  set(temp /tmp)
endif()
set(work "${temp}/${WORK_NAME}")
file(REMOVE_RECURSE "${work}")
set(prefix "${work}/prefix")
file(RELATIVE_PATH inside "${REACH_SOURCE_DIR}" "${prefix}")
if(NOT inside MATCHES "^\\.\\./")
  message(FATAL_ERROR "the scratch prefix ${prefix} is inside the source tree ${REACH_SOURCE_DIR}")
endif()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${REACH_BINARY_DIR} --prefix ${prefix})
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${work}/build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_INSTALL_PREFIX=${prefix} -DCMAKE_BUILD_TYPE=Release)
run("building the consumer" ${CMAKE_COMMAND} --build ${work}/build)
run("installing the consumer" ${CMAKE_COMMAND} --install ${work}/build)

file(GLOB consumer "${prefix}/bin/consumer")
run("the consumer" ${consumer})
message(STATUS "consumer said:\n${out}")
file(GLOB_RECURSE installed_scene "${prefix}/share/reachik/resources/scenes/figure11.xml")
if(NOT installed_scene OR NOT out MATCHES "resources=${prefix}/share/reachik/resources\n")
  message(FATAL_ERROR "the consumer did not find the installed resources under ${prefix}")
endif()

# The environment variable wins, and nothing else is looked at.
file(COPY "${prefix}/share/reachik/resources/" DESTINATION "${work}/elsewhere")
run("the consumer with REACH_RESOURCES_DIR" ${CMAKE_COMMAND} -E env REACH_RESOURCES_DIR=${work}/elsewhere ${consumer})
if(NOT out MATCHES "resources=${work}/elsewhere\n" OR NOT out MATCHES "scene: ${work}/elsewhere/scenes/figure11.xml")
  message(FATAL_ERROR "REACH_RESOURCES_DIR did not override the installed resources:\n${out}")
endif()
file(REMOVE_RECURSE "${work}")
