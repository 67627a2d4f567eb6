# libFuzzer targets for every parser of a file a user hands in (issue 15). Configured instead of the
# project when MANITOUR_FUZZ is ON (`make fuzz`: clang, build/fuzz). Only the parsers' libraries are
# built, instrumented with ASan + UBSan + libFuzzer coverage; the tests/fuzz/*_fuzz.cc targets link
# them with -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MANITOUR_FUZZ needs clang (cmake -DCMAKE_CXX_COMPILER=clang++)")
endif()

set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
add_compile_options(${fuzz_flags} -fsanitize=fuzzer-no-link)
add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)

# The parsers' modules, from their sources (no MuJoCo, no GL, no IK).
set(root ${PROJECT_SOURCE_DIR})
function(fuzz_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  set(srcs "")
  foreach(pattern ${M_SOURCES})
    file(GLOB found CONFIGURE_DEPENDS ${root}/${pattern})
    list(APPEND srcs ${found})
  endforeach()
  add_library(fuzz_${name} STATIC ${srcs})
  target_include_directories(fuzz_${name} PUBLIC ${root})
  target_link_libraries(fuzz_${name} PUBLIC ${M_DEPS})
endfunction()

fuzz_module(common  SOURCES planner/common/*.cc DEPS Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
fuzz_module(gtsp    SOURCES planner/gtsp/*.cc DEPS fuzz_common)
fuzz_module(tasks   SOURCES planner/tasks/*.cc DEPS fuzz_common)
fuzz_module(robot   SOURCES planner/robot/*.cc DEPS fuzz_common urdfdom::urdfdom_model)
fuzz_module(surface SOURCES planner/surface/*.cc DEPS fuzz_tasks assimp::assimp)
fuzz_module(scene   SOURCES planner/scene/scene.cc DEPS fuzz_robot fuzz_tasks)
fuzz_module(motion  SOURCES planner/motion/*.cc DEPS fuzz_robot manitour_ompl)
fuzz_module(planio  SOURCES planner/plan/plan.cc planner/plan/plan_io.cc planner/plan/json_fields.cc planner/plan/plan_check.cc
                    planner/plan/calibration.cc
                    DEPS fuzz_motion fuzz_tasks)

# The URDF → MJCF conversion and MuJoCo's compilation of it (MuJoCo itself is not instrumented).
fuzz_module(mjcf    SOURCES sim/urdf_to_mjcf.cc sim/mj_model.cc sim/mesh_stl.cc sim/mesh_simplify.cc
                            sim/mujoco_warnings.cc
                    DEPS fuzz_robot fuzz_surface mujoco::mujoco)

set(targets "")
file(GLOB fuzz_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cc)
foreach(src ${fuzz_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fuzz_planio fuzz_scene fuzz_mjcf fuzz_surface fuzz_gtsp fuzz_robot
                                        fuzz_tasks fuzz_common)
  target_link_options(${name} PRIVATE ${fuzz_flags} -fsanitize=fuzzer)
  list(APPEND targets ${name})
endforeach()
add_custom_target(fuzz_all DEPENDS ${targets})
