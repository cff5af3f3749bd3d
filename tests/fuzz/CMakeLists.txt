# Fuzz targets, one per loader (README.md here). With PUSHGRASP_FUZZ (Clang) each links libFuzzer and
# ctest runs it for PUSHGRASP_FUZZ_SECONDS on a corpus seeded with the shipped and test files; in
# other builds each links replay_main.cpp and ctest replays the seeds, so the targets and their
# oracles are built and run by every test run.

set(PUSHGRASP_FUZZ_SECONDS 45 CACHE STRING "seconds ctest runs each fuzz target (PUSHGRASP_FUZZ builds)")

find_package(tinyxml2 REQUIRED)  # the URDF oracle reads the XML independently of the loader

set(data ${PROJECT_SOURCE_DIR}/data)
set(tdata ${PROJECT_SOURCE_DIR}/tests/data)
file(GLOB scene_seeds CONFIGURE_DEPENDS ${data}/scenes/*.yaml ${tdata}/scenes/*.yaml ${tdata}/bad/scene/*.yaml
     ${PROJECT_SOURCE_DIR}/tests/regression/*/scene.yaml)
file(GLOB hand_seeds CONFIGURE_DEPENDS ${data}/hands/*.yaml ${tdata}/simulations/hands/*.yaml ${tdata}/bad/hand/*.yaml)
file(GLOB simulation_seeds CONFIGURE_DEPENDS ${data}/simulations/*.yaml ${tdata}/simulations/*.yaml
     ${tdata}/bad/simulation/*.yaml)
file(GLOB robot_description_seeds CONFIGURE_DEPENDS ${data}/robots/*.yaml ${tdata}/bad/robot/*.yaml)
file(GLOB urdf_seeds CONFIGURE_DEPENDS ${data}/robots/wam/*.urdf ${tdata}/robots/*.urdf ${tdata}/bad/urdf/*.urdf)
file(GLOB stl_seeds CONFIGURE_DEPENDS ${data}/robots/wam/meshes/*.stl ${tdata}/robots/*.stl ${tdata}/bad/urdf/meshes/*.stl)
file(GLOB obj_seeds CONFIGURE_DEPENDS ${data}/robots/wam/meshes/*.obj ${tdata}/robots/*.obj ${tdata}/bad/urdf/meshes/*.obj)

if(PUSHGRASP_FUZZ)
  # Coverage feedback from the loaders' own code (yaml-cpp, tinyxml2 and assimp are Debian's).
  target_compile_options(pushgrasp_planner_io PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(pushgrasp_robot PRIVATE -fsanitize=fuzzer-no-link)
endif()

function(pushgrasp_fuzz_target name)
  cmake_parse_arguments(F "" "SOURCE;DICT" "LIBS;SEEDS;DEFINES" ${ARGN})
  set(target fuzz_${name})
  if(PUSHGRASP_FUZZ)
    add_executable(${target} ${F_SOURCE})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${target}> ${PUSHGRASP_FUZZ_SECONDS}
                     ${CMAKE_CURRENT_SOURCE_DIR}/${F_DICT} ${F_SEEDS})
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 0 LABELS fuzz WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  else()
    add_executable(${target} ${F_SOURCE} replay_main.cpp)
    add_test(NAME fuzz_replay.${name} COMMAND ${target} ${F_SEEDS})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(${target} PRIVATE ${F_LIBS} pushgrasp_warnings)
  target_compile_definitions(${target} PRIVATE PUSHGRASP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data" ${F_DEFINES})
endfunction()

pushgrasp_fuzz_target(scene SOURCE scene_fuzz.cpp DICT yaml.dict LIBS pushgrasp::planner_io SEEDS ${scene_seeds})
pushgrasp_fuzz_target(hand SOURCE hand_fuzz.cpp DICT yaml.dict LIBS pushgrasp::planner_io SEEDS ${hand_seeds})
pushgrasp_fuzz_target(simulation SOURCE simulation_fuzz.cpp DICT yaml.dict LIBS pushgrasp::planner_io
                      SEEDS ${simulation_seeds})
pushgrasp_fuzz_target(robot_description SOURCE robot_description_fuzz.cpp DICT yaml.dict LIBS pushgrasp::planner_io
                      SEEDS ${robot_description_seeds})
pushgrasp_fuzz_target(urdf SOURCE urdf_fuzz.cpp DICT urdf.dict LIBS pushgrasp::robot tinyxml2::tinyxml2
                      SEEDS ${urdf_seeds})
pushgrasp_fuzz_target(stl SOURCE mesh_fuzz.cpp DICT stl.dict LIBS pushgrasp::robot
                      DEFINES PUSHGRASP_FUZZ_MESH_FILE="fuzz.stl" SEEDS ${stl_seeds})
pushgrasp_fuzz_target(obj SOURCE mesh_fuzz.cpp DICT obj.dict LIBS pushgrasp::robot
                      DEFINES PUSHGRASP_FUZZ_MESH_FILE="fuzz.obj" SEEDS ${obj_seeds})
