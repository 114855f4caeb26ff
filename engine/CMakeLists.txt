# reach::engine: ik + Bullet (float64 build). Bullet headers stay in engine/src.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)

# Debian's Bullet config gives paths relative to its root and a definition we
# must not forget (BT_USE_DOUBLE_PRECISION): wrap it in a target of our own.
add_library(reach_bullet INTERFACE)
add_library(reach::bullet ALIAS reach_bullet)
set(_reach_bullet_libs)
foreach(_lib LinearMath BulletCollision BulletDynamics)
  find_library(_reach_${_lib} NAMES ${_lib}-float64
               HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED)
  list(APPEND _reach_bullet_libs ${_reach_${_lib}})
endforeach()
target_include_directories(reach_bullet SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_compile_definitions(reach_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
# BulletDynamics needs BulletCollision needs LinearMath: order matters for static links.
target_link_libraries(reach_bullet INTERFACE ${_reach_BulletDynamics} ${_reach_BulletCollision}
                      ${_reach_LinearMath})

find_package(Threads REQUIRED)
add_library(reach_engine
  src/character.cc
  src/collision_attach.cc
  src/collision_fit.cc
  src/collision_narrow_phase.cc
  src/collision_obstacles.cc
  src/collision_world.cc
  src/default_character.cc
  src/physics_mirror.cc
  src/physics_path.cc
  src/physics_shapes.cc
  src/physics_step.cc
  src/physics_tick.cc
  src/physics_world.cc
  src/pose.cc
  src/reach.cc
  src/reach_arm.cc
  src/reach_goal.cc
  src/reach_plan.cc
  src/reach_tick.cc
  src/self_collision_filter.cc
  src/skeleton.cc
  src/thread_pool.cc
  src/world.cc)
add_library(reach::engine ALIAS reach_engine)
target_include_directories(reach_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(reach_engine PUBLIC reach::ik Threads::Threads
                      PRIVATE reach::bullet reach_warnings)
