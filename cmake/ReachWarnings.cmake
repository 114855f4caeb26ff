# Warnings are a build-tree concern: linked PRIVATE, never exported.
add_library(reach_warnings INTERFACE)
target_compile_options(reach_warnings INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
if(REACH_WARNINGS_AS_ERRORS)
  target_compile_options(reach_warnings INTERFACE $<BUILD_INTERFACE:-Werror>)
endif()
