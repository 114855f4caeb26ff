# reach::engine: ik + Bullet (float64 build). Bullet headers stay in engine/src.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/ReachBullet.cmake)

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
  src/stance.cc
  src/thread_pool.cc
  src/world.cc)
add_library(reach::engine ALIAS reach_engine)
set_target_properties(reach_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME reach_engine
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(reach_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(reach_engine PUBLIC reach::ik Threads::Threads
                      PRIVATE reach::bullet $<BUILD_INTERFACE:reach_warnings>)

install(TARGETS reach_engine EXPORT ReachIK-engine
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/reach DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
