cmake_minimum_required(VERSION 3.25)
project(manitour VERSION 0.1.0 LANGUAGES C CXX)

# ---- Options -------------------------------------------------------------------------------------
option(MANITOUR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MANITOUR_TSAN "Build with ThreadSanitizer (make test-tsan: the multi-threaded parts)" OFF)
option(MANITOUR_WERROR "Treat warnings as errors" ON)
option(MANITOUR_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; `make fuzz`)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_compile_options(-Wall -Wextra)
if(MANITOUR_WERROR)
  add_compile_options(-Werror)
endif()
if(MANITOUR_SANITIZE)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function) when
  # instrumenting; keep it a warning there.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-error=maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting malloc's alignment under ASan (__SANITIZE_ADDRESS__) and switches to its own
  # aligned allocator; Debian's KDL and OMPL are built with the normal one, and Eigen instantiations
  # are shared across the libraries, so memory allocated on one side was freed on the other.
  # glibc's and ASan's malloc both return 16-byte-aligned blocks on x86-64: keep the normal allocator.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(MANITOUR_TSAN)
  if(MANITOUR_SANITIZE)
    message(FATAL_ERROR "MANITOUR_TSAN and MANITOUR_SANITIZE exclude each other (two build folders)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -Wno-error=tsan)
  add_link_options(-fsanitize=thread)
endif()

# ---- Dependencies (Debian 12 packages; see tools/install_deps.sh) --------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(mujoco REQUIRED CONFIG)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)  # headers (the library is loaded at run time)

# OMPL 1.5.2 ships no target and a broken .pc file: wrap its variables in one.
add_library(manitour_ompl INTERFACE)
target_include_directories(manitour_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manitour_ompl INTERFACE ${OMPL_LIBRARIES})

add_library(manitour_kdl INTERFACE)
target_include_directories(manitour_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(manitour_kdl INTERFACE ${orocos_kdl_LIBRARIES})

if(MANITOUR_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# ---- Modules ---------------------------------------------------------------------------------------
# Every folder is one static library built from its *.cc files, so that adding a file needs no edit
# here. A folder without sources yet is an INTERFACE library.
set(MANITOUR_MODULES "")
function(manitour_module name dir)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cc)
  # Headers: "planner/plan/planner.h" from the source root (installed under include/manitour/) and
  # <manitour/manitour.h> from include/ (installed under include/).
  set(include_dirs $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                   $<INSTALL_INTERFACE:include/manitour> $<INSTALL_INTERFACE:include>)
  if(srcs)
    add_library(manitour_${name} STATIC ${srcs})
    target_include_directories(manitour_${name} PUBLIC ${include_dirs})
    target_link_libraries(manitour_${name} PUBLIC ${M_DEPS})
    if(MANITOUR_SANITIZE)
      # The installed libraries are instrumented: a project linking them (tests/install/) needs the
      # sanitizer runtimes and the same Eigen allocator setting.
      target_link_options(manitour_${name} INTERFACE -fsanitize=address,undefined)
      target_compile_definitions(manitour_${name} INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    endif()
  else()
    add_library(manitour_${name} INTERFACE)
    target_include_directories(manitour_${name} INTERFACE ${include_dirs})
    target_link_libraries(manitour_${name} INTERFACE ${M_DEPS})
  endif()
  set(MANITOUR_MODULES ${MANITOUR_MODULES} manitour_${name} PARENT_SCOPE)
endfunction()

# planner/: never links MuJoCo or GL.
manitour_module(common  planner/common  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
manitour_module(gtsp    planner/gtsp    DEPS manitour_common)
manitour_module(robot   planner/robot   DEPS manitour_common urdfdom::urdfdom_model)
manitour_module(ik      planner/ik      DEPS manitour_robot TBB::tbb)
manitour_module(tasks   planner/tasks   DEPS manitour_common)
manitour_module(surface planner/surface DEPS manitour_common manitour_tasks assimp::assimp)
manitour_module(scene   planner/scene   DEPS manitour_robot manitour_tasks manitour_surface)
manitour_module(motion  planner/motion  DEPS manitour_robot manitour_ompl)
manitour_module(plan    planner/plan    DEPS manitour_gtsp manitour_ik manitour_tasks manitour_surface
                                             manitour_scene manitour_motion TBB::tbb)
manitour_module(report  planner/report  DEPS manitour_plan)
add_library(manitour_planner INTERFACE)
target_link_libraries(manitour_planner INTERFACE manitour_plan manitour_report)

# sim/: MuJoCo, OSMesa, ffmpeg (as a process).
# OSMesa is loaded when the first frame is rendered (sim/renderer.h), not linked: its headers only.
manitour_module(sim     sim             DEPS manitour_planner mujoco::mujoco assimp::assimp
                                             urdfdom::urdfdom_model ${CMAKE_DL_LIBS})
target_include_directories(manitour_sim PRIVATE ${OSMESA_INCLUDE_DIRS})

# The whole library (planner + simulator), as installed: manitour::manitour.
add_library(manitour_library INTERFACE)
set_target_properties(manitour_library PROPERTIES EXPORT_NAME manitour)
target_link_libraries(manitour_library INTERFACE manitour_sim manitour_planner)
add_library(manitour::manitour ALIAS manitour_library)

# ---- Install: headers, static libraries and a CMake package (find_package(manitour)) -----------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ${MANITOUR_MODULES} manitour_planner manitour_library manitour_ompl
        EXPORT manitourTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY planner sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/manitour
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY include/manitour DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT manitourTargets NAMESPACE manitour:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manitour)
configure_package_config_file(cmake/manitourConfig.cmake.in
  ${PROJECT_BINARY_DIR}/manitourConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manitour)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/manitourConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/manitourConfig.cmake ${PROJECT_BINARY_DIR}/manitourConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/manitour)

# ---- The manitour command ----------------------------------------------------------------------------
file(GLOB tool_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.cc)
add_executable(manitour ${tool_srcs})
target_link_libraries(manitour PRIVATE manitour_sim manitour_planner CLI11::CLI11)
target_compile_definitions(manitour PRIVATE MANITOUR_VERSION="${PROJECT_VERSION}")
# `bench ik`'s comparator: KDL in its own process, without OMPL (tools/kdl_ik/main.cc says why).
add_executable(manitour-kdl-ik tools/kdl_ik/main.cc)
target_link_libraries(manitour-kdl-ik PRIVATE manitour_kdl Eigen3::Eigen nlohmann_json::nlohmann_json)
add_dependencies(manitour manitour-kdl-ik)
install(TARGETS manitour manitour-kdl-ik RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- Tests ---------------------------------------------------------------------------------------------
# tests/planner/<module>/*_test.cc link that module; tests/sim/*_test.cc link the sim library; any
# other test (CLI smoke tests, end to end) links everything and may run build/manitour.
enable_testing()
include(GoogleTest)
file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*_test.cc)
foreach(src ${test_srcs})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/tests ${src})
  get_filename_component(test_name ${src} NAME_WE)
  string(REPLACE "/" ";" parts ${rel})
  list(GET parts 0 top)
  set(libs manitour_sim manitour_planner)
  if(top STREQUAL "planner")
    list(GET parts 1 module)
    set(libs manitour_${module})
  elseif(top STREQUAL "sim")
    set(libs manitour_sim)
  endif()
  add_executable(${test_name} ${src})
  target_link_libraries(${test_name} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
  target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${test_name} PRIVATE
    MANITOUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MANITOUR_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT (top STREQUAL "planner" OR top STREQUAL "sim"))
    add_dependencies(${test_name} manitour)
  endif()
  gtest_discover_tests(${test_name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endforeach()

# The installed package, used by a consumer project of its own (tests/install/): installs into the
# build tree, configures and builds the consumer against it, plans the pylon with it.
add_test(NAME InstallTest.ConsumerPlansThePylon
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -P ${PROJECT_SOURCE_DIR}/tests/install/run.cmake)
set_tests_properties(InstallTest.ConsumerPlansThePylon PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# Formatting is part of the suite: every tracked C++ file as .clang-format says (`make format`).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME FormatCheck.EveryFileIsFormatted COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
# ---- Python module and its tests (python/, tests/python/, examples/) ---------------------------------
# Not with the sanitizers: an instrumented extension cannot load into the uninstrumented python3.
option(MANITOUR_PYTHON "Build the manitour Python module (pybind11) and its pytest suite" ON)
if(MANITOUR_PYTHON AND NOT MANITOUR_SANITIZE AND NOT MANITOUR_TSAN)
  add_subdirectory(python)
endif()
