# The test suite: one GoogleTest binary, its tests registered with ctest under three labels
#   unit        pieces on their own, fast (ctest -L unit: about a minute)
#   physics     closed-form physics of whole systems (collisions, energy, rotation, friction)
#   validation  end-to-end runs of the binary: compactions, resume, signals, ParaView, install
# A test is `validation` or `physics` when its suite (or its name) is listed below; every other
# test is `unit`.
find_package(GTest REQUIRED)

set(RDEM_TEST_SOURCES
  analysis/test_contact_classification.cpp
  analysis/test_coordination.cpp
  analysis/test_stress_fabric.cpp
  app/test_bad_input.cpp
  app/test_blow_up.cpp
  app/test_compact_options.cpp
  app/test_interrupt.cpp
  app/test_progress.cpp
  app/test_render_out.cpp
  app/test_resume.cpp
  app/test_run_over_ranks.cpp
  app/test_sweep_plan.cpp
  app/test_thread_waiting.cpp
  app/test_rockable_run.cpp
  app/test_vtk_commands.cpp
  boundary/test_boundary_contract.cpp
  boundary/test_mesh_wall.cpp
  boundary/test_inlet_outlet.cpp
  boundary/test_periodic_cell.cpp
  boundary/test_pressure_sphere.cpp
  boundary/test_servo_wall.cpp
  contact/test_candidate_skips.cpp
  contact/test_contact_curvature.cpp
  contact/test_contact_weight.cpp
  contact/test_feature_pair_list.cpp
  contact/test_narrow_phase.cpp
  contact/test_neighbor_list.cpp
  distributed/test_domain_boxes.cpp
  distributed/test_ghost_image.cpp
  geometry/test_mass_properties.cpp
  geometry/test_morton_order.cpp
  geometry/test_rshape_mesh.cpp
  geometry/test_shape.cpp
  io/rockable/test_rockable_conf.cpp
  io/rockable/test_rockable_equilibrium.cpp
  io/rockable/test_rockable_servo.cpp
  io/rockable/test_shp_format.cpp
  io/test_checkpoint.cpp
  io/test_compaction_summary.cpp
  io/test_earlier_run.cpp
  io/test_example_cases.cpp
  io/test_materials.cpp
  io/test_obj_reader.cpp
  io/test_state_writer.cpp
  io/test_stl_reader.cpp
  io/test_timeseries_writer.cpp
  io/vtk/test_vtk_frames.cpp
  io/vtk/test_vtk_paraview.cpp
  io/vtk/test_vtk_xml_appended.cpp
  physics/test_binary_collision.cpp
  physics/test_cohesion.cpp
  physics/test_energy_conservation.cpp
  physics/test_force_law_contract.cpp
  physics/test_free_rotation.cpp
  physics/test_friction_rules.cpp
  physics/test_hertz_mindlin.cpp
  physics/test_incline.cpp
  physics/test_rolling_resistance.cpp
  physics/test_linear_spring_dashpot.cpp
  physics/test_point_pair_forces.cpp
  physics/test_resting_stack.cpp
  physics/test_viscous_damping.cpp
  run/test_compaction.cpp
  run/test_compaction_options.cpp
  run/test_run_loop.cpp
  run/test_trigger.cpp
  simulation/test_compaction_stiffening.cpp
  simulation/test_change_grains.cpp
  simulation/test_determinism.cpp
  simulation/test_stop_criterion.cpp
  simulation/test_stop_estimate.cpp
  simulation/test_validation.cpp
)
# The files that hold no unit test; RDEM_TESTS=unit (the asan-ubsan preset) leaves them out of
# the build, so that a sanitizer build compiles only what its fast tests need.
set(RDEM_NON_UNIT_TEST_SOURCES
  app/test_interrupt.cpp
  app/test_resume.cpp
  app/test_run_over_ranks.cpp
  app/test_thread_waiting.cpp
  app/test_vtk_commands.cpp
  io/vtk/test_vtk_paraview.cpp
  physics/test_binary_collision.cpp
  physics/test_cohesion.cpp
  physics/test_energy_conservation.cpp
  physics/test_force_law_contract.cpp
  physics/test_free_rotation.cpp
  physics/test_friction_rules.cpp
  physics/test_hertz_mindlin.cpp
  physics/test_incline.cpp
  physics/test_rolling_resistance.cpp
  physics/test_linear_spring_dashpot.cpp
  physics/test_point_pair_forces.cpp
  physics/test_resting_stack.cpp
  physics/test_viscous_damping.cpp
  run/test_compaction.cpp
  simulation/test_determinism.cpp
)
if(RDEM_TESTS STREQUAL "unit")
  list(REMOVE_ITEM RDEM_TEST_SOURCES ${RDEM_NON_UNIT_TEST_SOURCES})
endif()
add_executable(rdem_tests ${RDEM_TEST_SOURCES})
target_include_directories(rdem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rdem_tests PRIVATE rdem_cli CLI11::CLI11 nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(rdem_tests PRIVATE
  RDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RDEM_BINARY="$<TARGET_FILE:rdem>")
if(RDEM_MPI_BUILT)  # app/test_run_over_ranks.cpp launches rdem with mpirun
  target_compile_definitions(rdem_tests PRIVATE RDEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(rdem_tests rdem)
set_target_properties(rdem_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

set(RDEM_VALIDATION_TESTS
  Compaction.* VtkParaView.* VtkCommands.* Interrupt.* Resume.* RunOverRanks.* SweepOnAScheduler.* NarrowPhase.DistanceMatchesBruteForceOnRandomPoses)
set(RDEM_PHYSICS_TESTS
  *BinaryCollision.* *EnergyConservation.* *ForceLawContract* FreeRotation.* Incline.* RestingStack.* ViscousDamping.*
  LinearSpringDashpot.* Determinism.* FrictionRules.* HertzMindlin.* Cohesion.* RollingResistance.* PointPairForces.*)
list(JOIN RDEM_VALIDATION_TESTS ":" validation_filter)
list(JOIN RDEM_PHYSICS_TESTS ":" physics_filter)

include(GoogleTest)
# One thread per test: ctest runs tests side by side (the thread tests set their own count).
foreach(label IN ITEMS unit physics validation)
  if(label STREQUAL "unit")
    set(filter "-${validation_filter}:${physics_filter}")
  elseif(label STREQUAL "physics")
    set(filter "${physics_filter}")
  else()
    set(filter "${validation_filter}")
  endif()
  # The longest validation test (Np = 1 000 pentagons to the stop criterion) takes 520-900 s
  # on the 2-core CI machine while the sanitizer build runs beside it: the limit leaves room.
  gtest_discover_tests(rdem_tests TEST_FILTER "${filter}" DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 1500 LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

# The run over MPI ranks (distributed/): its own binary, started by mpirun with 1, 2 and 3
# ranks (oversubscribed on a 2-core machine, where waiting ranks must yield their core: busy
# polling made a 10 s test take over 90 s beside two other processes; allowed as root, as CI runs).
set(RDEM_MPI_TEST_SOURCES
  distributed/test_distributed_simulation.cpp
)
if(RDEM_MPI_BUILT)
  add_executable(rdem_mpi_tests ${RDEM_MPI_TEST_SOURCES})
  target_include_directories(rdem_mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rdem_mpi_tests PRIVATE rdem_distributed GTest::gtest)
  target_compile_definitions(rdem_mpi_tests PRIVATE RDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(rdem_mpi_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  set(mpi_environment "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1")
  set(mpi_rank_counts 1 2 3)
  set(mpi_filter "*")
  if(RDEM_SANITIZE)
    # 2 ranks and the tests that reach every hand-over path (grain and wall springs, many
    # migrants) and stage 2b over ranks (inlets, outlets): the whole binary takes 200 s on 2
    # ranks under the sanitizers. No leak check:
    # OpenMPI keeps its own allocations to the end (rdem_tests checks rdem's).
    set(mpi_rank_counts 2)
    set(mpi_filter "*Frictionless*:*Rolling*:*LatticeInAPeriodicCell*:*Inlets*:*ShearedCell*")
    list(APPEND mpi_environment "ASAN_OPTIONS=detect_leaks=0")
  endif()
  find_program(RDEM_PVPYTHON pvpython)
  # The examples' cases (settled for thousands of steps first) are the slow part: their own
  # test, out of the unit label.
  set(mpi_examples "*TheExamples*")
  foreach(ranks IN LISTS mpi_rank_counts)
    set(vtk_dir ${CMAKE_BINARY_DIR}/mpi_vtk_${ranks})
    add_test(NAME Mpi.DistributedSimulationOn${ranks}Ranks
      COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:rdem_mpi_tests>
              --gtest_filter=${mpi_filter}-${mpi_examples})
    set_tests_properties(Mpi.DistributedSimulationOn${ranks}Ranks PROPERTIES LABELS "unit;mpi" TIMEOUT 900
      PROCESSORS ${ranks} ENVIRONMENT "${mpi_environment};RDEM_MPI_VTK_DIR=${vtk_dir}" FIXTURES_SETUP mpi_vtk_${ranks})
    if(NOT RDEM_SANITIZE)
      add_test(NAME Mpi.TheExamplesOn${ranks}Ranks
        COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:rdem_mpi_tests>
                --gtest_filter=${mpi_examples})
      set_tests_properties(Mpi.TheExamplesOn${ranks}Ranks PROPERTIES LABELS "validation;mpi" TIMEOUT 900
        PROCESSORS ${ranks} ENVIRONMENT "${mpi_environment}")
    endif()
    # The parallel series it wrote, opened in ParaView as one dataset (release builds).
    if(RDEM_PVPYTHON AND NOT RDEM_SANITIZE)
      add_test(NAME Mpi.ParaViewOpensTheSeriesOf${ranks}RanksAsOneProcesssFrame
        COMMAND sh ${CMAKE_SOURCE_DIR}/tools/offscreen.sh ${RDEM_PVPYTHON} ${CMAKE_SOURCE_DIR}/tools/check_pvtp.py
                ${vtk_dir}/grains.pvd ${vtk_dir}/serial/grains_00000500.vtp)
      set_tests_properties(Mpi.ParaViewOpensTheSeriesOf${ranks}RanksAsOneProcesssFrame PROPERTIES LABELS "validation;mpi"
        TIMEOUT 300 FIXTURES_REQUIRED mpi_vtk_${ranks} PASS_REGULAR_EXPRESSION "check_pvtp: 0 failure")
    endif()
  endforeach()
endif()

# Installing rdem and building a program against it (find_package(rdem)).
if(NOT RDEM_TESTS STREQUAL "unit")
add_test(NAME Install.AProgramBuildsAgainstTheInstalledLibrary
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
          -DWORK_DIR=${CMAKE_BINARY_DIR}/install_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(Install.AProgramBuildsAgainstTheInstalledLibrary PROPERTIES LABELS validation TIMEOUT 600)
endif()

# The include direction of ARCHITECTURE.md: no folder includes one later in the pipeline.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME Layers.NoFolderIncludesALaterOne
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${CMAKE_SOURCE_DIR}/src)
  add_test(NAME Layers.EverySourceFileIsListedInTheBuild
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_sources.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(Layers.NoFolderIncludesALaterOne Layers.EverySourceFileIsListedInTheBuild PROPERTIES LABELS unit)
  # experiments/triaxial at a small size: 150 spheres consolidated, then a triaxial and an
  # oedometric test to 3 % strain; the servo walls must hold their stresses and the walls'
  # stress match the grains' (its --check).
  add_test(NAME Experiments.TriaxialAndOedometerOfASmallSampleHoldTheirStresses
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/experiments/triaxial/triaxial.py --rdem $<TARGET_FILE:rdem>
            --grains 150 --consolidation-time 100 --strain 0.03 --threads 1 --check --fresh
            --results ${CMAKE_BINARY_DIR}/experiments_triaxial)
  set_tests_properties(Experiments.TriaxialAndOedometerOfASmallSampleHoldTheirStresses PROPERTIES LABELS physics
    TIMEOUT 600)
  # experiments/shear at one shear rate, 300 spheres: the sheared cell must hold its normal
  # stress on average (its --check).
  add_test(NAME Experiments.SimpleShearOfASmallSampleHoldsItsNormalStress
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/experiments/shear/shear.py --rdem $<TARGET_FILE:rdem>
            --rates 0.3 --grains 300 --width 6.5 --compaction-time 30 --strain 3 --jobs 1 --check
            --results ${CMAKE_BINARY_DIR}/experiments_shear)
  set_tests_properties(Experiments.SimpleShearOfASmallSampleHoldsItsNormalStress PROPERTIES LABELS physics
    TIMEOUT 600)
  # The Python module (python/), through pytest (Debian's python3-pytest).
  if(RDEM_PYTHON_BUILT)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE RDEM_NO_PYTEST
                    OUTPUT_QUIET ERROR_QUIET)
    if(RDEM_NO_PYTEST AND RDEM_REQUIRE_PYTHON)
      message(FATAL_ERROR "rdem: RDEM_REQUIRE_PYTHON, but no pytest or numpy for ${Python3_EXECUTABLE}")
    elseif(RDEM_NO_PYTEST)
      message(STATUS "rdem: no pytest or numpy for ${Python3_EXECUTABLE}: the Python module's tests are not run")
    else()
      add_test(NAME Python.ModuleTests COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
               ${CMAKE_SOURCE_DIR}/tests/python)
      set_tests_properties(Python.ModuleTests PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RDEM_BINARY=$<TARGET_FILE:rdem>")
    endif()
    # The notebook of examples/python, executed in a Jupyter kernel (python3-nbclient, ipykernel).
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import nbclient, nbformat, ipykernel"
                    RESULT_VARIABLE RDEM_NO_NBCLIENT OUTPUT_QUIET ERROR_QUIET)
    if(RDEM_NO_NBCLIENT AND RDEM_REQUIRE_PYTHON)
      message(FATAL_ERROR "rdem: RDEM_REQUIRE_PYTHON, but no nbclient or ipykernel for ${Python3_EXECUTABLE}")
    elseif(RDEM_NO_NBCLIENT)
      message(STATUS "rdem: no nbclient or ipykernel for ${Python3_EXECUTABLE}: the notebook is not run")
    else()
      add_test(NAME Python.TheNotebookRuns COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_notebook.py
               ${CMAKE_SOURCE_DIR}/examples/python/packing.ipynb --pictures 3)
      set_tests_properties(Python.TheNotebookRuns PROPERTIES LABELS validation TIMEOUT 600 ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
      # The small Figure 4 of examples/python, from a clean folder: three aspect ratios, one seed.
      set(RDEM_FIGURE4_PYTHON ${CMAKE_BINARY_DIR}/examples_python_figure4)
      add_test(NAME Python.TheFigure4SweepScriptRuns COMMAND sh -c "rm -rf '${RDEM_FIGURE4_PYTHON}' && \
${Python3_EXECUTABLE} '${CMAKE_SOURCE_DIR}/examples/python/figure4_sweep.py' --np 80 --alphas 1,1.5,3 --seeds 1 --threads 1 \
--out '${RDEM_FIGURE4_PYTHON}' && test -s '${RDEM_FIGURE4_PYTHON}/figure4.png'")
      set_tests_properties(Python.TheFigure4SweepScriptRuns PROPERTIES LABELS validation TIMEOUT 600 ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
    endif()
  endif()
  find_program(RDEM_CLANG_FORMAT NAMES clang-format-14 clang-format)
  if(RDEM_CLANG_FORMAT)
    add_test(NAME Format.EveryFileFollowsClangFormat
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_format.py ${CMAKE_SOURCE_DIR} ${RDEM_CLANG_FORMAT})
    set_tests_properties(Format.EveryFileFollowsClangFormat PROPERTIES LABELS unit)
  endif()
endif()
