cmake_minimum_required(VERSION 3.25)
project(ReachIKConsumer LANGUAGES CXX)
find_package(ReachIK 0.1 CONFIG REQUIRED COMPONENTS ik engine scene)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE reach::ik reach::engine reach::scene)
# Installed beside ReachIK's own programs: it finds share/reachik/resources from bin/.
include(GNUInstallDirs)
install(TARGETS consumer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
