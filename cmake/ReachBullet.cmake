# reach::bullet: Bullet's float64 build as an imported target of our own.
# Debian's Bullet config file gives paths relative to its root and a
# definition we must not forget (BT_USE_DOUBLE_PRECISION). Included after
# find_package(Bullet CONFIGS BulletConfig-float64.cmake), by engine/ and
# by the installed ReachIKConfig.cmake (reach::engine links it privately).
if(TARGET reach::bullet)
  return()
endif()
add_library(reach::bullet INTERFACE IMPORTED GLOBAL)
set(_reach_bullet_libs)
# BulletDynamics needs BulletCollision needs LinearMath: order matters for static links.
foreach(_lib BulletDynamics BulletCollision LinearMath)
  find_library(REACH_BULLET_${_lib} NAMES ${_lib}-float64
               HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED)
  list(APPEND _reach_bullet_libs ${REACH_BULLET_${_lib}})
endforeach()
set_target_properties(reach::bullet PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}"
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}"
  INTERFACE_COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION
  INTERFACE_LINK_LIBRARIES "${_reach_bullet_libs}")
unset(_reach_bullet_libs)
