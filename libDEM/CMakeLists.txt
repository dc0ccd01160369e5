# libDEM: the DEM library of wetDEMFoam. Standalone C++17, no OpenFOAM anywhere.
cmake_minimum_required(VERSION 3.18)
project(libDEM VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LIBDEM_TESTS "Build the libDEM unit tests" ON)
option(LIBDEM_BENCH "Build the libDEM benchmark programs" ON)
# libDEM writes .vtp with its own XML writer; linking VTK is optional
option(LIBDEM_VTK "Link VTK (not needed for .vtp output)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)

# Every .cpp under src/ belongs to the library; new model files need no edit here.
file(GLOB_RECURSE LIBDEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dem STATIC ${LIBDEM_SOURCES})
add_library(libDEM::dem ALIAS dem)
# the vectorised contact lanes need GCC to if-convert floating-point selects (see the file's head)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/dry_contact_lanes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/liquid_bridge_lanes.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
target_include_directories(dem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
# -fno-math-errno: sqrt compiles to the bare instruction (no errno branch); results unchanged.
# -ffp-contract=off: no fused multiply-add contraction, so the bits do not depend on how the
# compiler shaped a loop (the dry and the wet law's pair loop give the same bits without liquid;
# test WetContact.WetLawWithoutLiquidGivesTheDryBits), nor on LIBDEM_MARCH.
# LIBDEM_MARCH: the instruction set; default the build machine's (AVX-512 here).
# -DLIBDEM_MARCH=x86-64-v2 builds a binary that runs on any x86-64 of the last decade.
set(LIBDEM_MARCH "native" CACHE STRING "-march for Release builds of libDEM")
target_compile_options(dem PRIVATE -Wall -Wextra -Wpedantic
  $<$<CONFIG:Release>:-O3 -march=${LIBDEM_MARCH} -fno-math-errno -ffp-contract=off>)

if(LIBDEM_VTK)
  find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel IOXML)
  if(VTK_FOUND)
    target_link_libraries(dem PUBLIC ${VTK_LIBRARIES})
    target_compile_definitions(dem PUBLIC LIBDEM_HAVE_VTK=1)
  else()
    message(STATUS "libDEM: VTK not found, .vtp output is written by the built-in XML writer")
  endif()
endif()

include(GNUInstallDirs)
install(TARGETS dem EXPORT libDEMTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT libDEMTargets NAMESPACE libDEM:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libDEM)

if(LIBDEM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One executable per tests/test_<topic>.cpp, so topics build and fail independently.
  file(GLOB LIBDEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.cpp)
  foreach(src ${LIBDEM_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE dem GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE LIBDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
    # passive OpenMP waiting: on a shared machine spinning threads steal the core their partner needs
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
  endforeach()
endif()

if(LIBDEM_BENCH)
  file(GLOB LIBDEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${LIBDEM_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE dem)
  endforeach()
endif()
