# reach::ik: Eigen only. Swing-twist math, limb IK, limits, swivel search, behaviors.
add_library(reach_ik
  src/behavior.cc
  src/limb.cc
  src/limits.cc
  src/posture.cc
  src/predicates.cc
  src/reach_motion.cc
  src/solve.cc
  src/swing_twist.cc
  src/swivel_plan.cc
  src/swivel_interval_set.cc
  src/swivel_intervals.cc
  src/swivel_search.cc
  src/tracking.cc
  src/triangulation.cc
  src/two_arm.cc
  src/weight.cc)
add_library(reach::ik ALIAS reach_ik)
set_target_properties(reach_ik PROPERTIES EXPORT_NAME ik OUTPUT_NAME reach_ik
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(reach_ik PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(reach_ik PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:reach_warnings>)
target_compile_features(reach_ik PUBLIC cxx_std_20)

install(TARGETS reach_ik EXPORT ReachIK-ik
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/reach DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
