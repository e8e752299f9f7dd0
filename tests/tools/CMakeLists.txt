# End-to-end tests of the `tailsweep` command line and of the Python tools
# on a file written by a real run.
set(_out ${CMAKE_CURRENT_BINARY_DIR}/small.h5)
set(_data ${PROJECT_SOURCE_DIR}/tests/data)

add_test(NAME tools.run_writes_a_file
         COMMAND tailsweep run ${_data}/small-envelope.json -o ${_out} --overwrite --threads 2)
set_tests_properties(tools.run_writes_a_file PROPERTIES FIXTURES_SETUP tools_small_file
                     PASS_REGULAR_EXPRESSION "points.*100.0%.*\nwrote .*small.h5: 54 jobs in .* s; trims: error 0 no_trim")

add_test(NAME tools.run_refuses_to_overwrite COMMAND tailsweep run ${_data}/small-envelope.json -o ${_out})
set_tests_properties(tools.run_refuses_to_overwrite PROPERTIES FIXTURES_REQUIRED tools_small_file
                     PASS_REGULAR_EXPRESSION "exists; pass --overwrite to replace it")

add_test(NAME tools.validate_counts_jobs COMMAND tailsweep validate ${_data}/small-envelope.json)
set_tests_properties(tools.validate_counts_jobs PROPERTIES
                     PASS_REGULAR_EXPRESSION "static jobs: 54 \\(1242 trim points: 2 design\\(s\\) x 23 pitch x 27 airspeed\\)\n  transition jobs: 0")

add_test(NAME tools.validate_rejects_a_bad_spec COMMAND tailsweep validate ${_data}/bad-spec.json)
set_tests_properties(tools.validate_rejects_a_bad_spec PROPERTIES
                     PASS_REGULAR_EXPRESSION "spec: axes.pitch.num: 0: must be an integer >= 1")

add_test(NAME tools.vehicle_defaults_prints_the_reference_vehicle COMMAND tailsweep vehicle --defaults)
set_tests_properties(tools.vehicle_defaults_prints_the_reference_vehicle PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"m\": 0.87,.*\"T_cap\": 6.25")

add_test(NAME tools.vehicle_check_rejects_a_bad_file COMMAND tailsweep vehicle --check ${_data}/bad-vehicle.json)
set_tests_properties(tools.vehicle_check_rejects_a_bad_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "f_in = 1.4: wing fraction in the slipstream must be in \\[0, 1\\]")

add_test(NAME tools.python_reads_engine_file
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_envelope_file.py $<TARGET_FILE:tailsweep> ${_out})
add_test(NAME tools.compare_envelopes_finds_a_file_equal_to_itself
         COMMAND ${TAILSWEEP_PYTHON} ${PROJECT_SOURCE_DIR}/tools/compare_envelopes.py ${_out} ${_out})
set_tests_properties(tools.python_reads_engine_file tools.compare_envelopes_finds_a_file_equal_to_itself
                     PROPERTIES FIXTURES_REQUIRED tools_small_file)
set_tests_properties(tools.compare_envelopes_finds_a_file_equal_to_itself PROPERTIES
                     PASS_REGULAR_EXPRESSION "classified differently: 0 ")

# Corridor sensitivities end to end: the spec switch, /sensitivities and its layout.
set(_sens ${CMAKE_CURRENT_BINARY_DIR}/sensitivity.h5)
add_test(NAME tools.run_writes_sensitivities
         COMMAND tailsweep run ${_data}/sensitivity-envelope.json -o ${_sens} --overwrite --threads 2)
set_tests_properties(tools.run_writes_sensitivities PROPERTIES FIXTURES_SETUP tools_sensitivity_file
                     PASS_REGULAR_EXPRESSION "wrote .*sensitivity.h5: 30 jobs.*transitions: converged 2")
add_test(NAME tools.python_reads_sensitivity_file
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_envelope_file.py $<TARGET_FILE:tailsweep> ${_sens})
set_tests_properties(tools.python_reads_sensitivity_file PROPERTIES FIXTURES_REQUIRED tools_sensitivity_file)
# Sobol indices end to end: a Saltelli design of 4 rows over 2 parameters (16
# designs), the corridor widths and forward J1, checked against the file's results.
set(_sobol ${CMAKE_CURRENT_BINARY_DIR}/sobol.h5)
add_test(NAME tools.run_writes_sobol_indices
         COMMAND tailsweep run ${_data}/sobol-envelope.json -o ${_sobol} --overwrite --threads 2)
set_tests_properties(tools.run_writes_sobol_indices PROPERTIES FIXTURES_SETUP tools_sobol_file
                     PASS_REGULAR_EXPRESSION "wrote .*sobol.h5: 240 jobs")
add_test(NAME tools.python_reads_sobol_file
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_envelope_file.py $<TARGET_FILE:tailsweep> ${_sobol})
set_tests_properties(tools.python_reads_sobol_file PROPERTIES FIXTURES_REQUIRED tools_sobol_file)
# A boundary-only run of the same grid: the corridor without the grid
# variables, the same intervals as the full run, read by info and Python.
set(_boundary ${CMAKE_CURRENT_BINARY_DIR}/small-boundary.h5)
add_test(NAME tools.boundary_only_run_writes_the_corridor
         COMMAND tailsweep run ${_data}/small-boundary.json -o ${_boundary} --overwrite --threads 2 -q)
set_tests_properties(tools.boundary_only_run_writes_the_corridor PROPERTIES FIXTURES_SETUP tools_boundary_file)
add_test(NAME tools.boundary_only_run_finds_the_grid_runs_corridor
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_corridors.py ${_out} ${_boundary})
add_test(NAME tools.python_reads_boundary_only_file
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_envelope_file.py $<TARGET_FILE:tailsweep>
                 ${_boundary})
add_test(NAME tools.info_summarises_a_boundary_only_file COMMAND tailsweep info ${_boundary})
set_tests_properties(tools.info_summarises_a_boundary_only_file PROPERTIES PASS_REGULAR_EXPRESSION
                     "complete.*static: boundary only, 2 design\\(s\\) x 23 pitch rows searched at 27 airspeeds")
set_tests_properties(tools.info_summarises_a_boundary_only_file PROPERTIES FAIL_REGULAR_EXPRESSION "not in this file")
set_tests_properties(tools.boundary_only_run_finds_the_grid_runs_corridor PROPERTIES
                     FIXTURES_REQUIRED "tools_small_file;tools_boundary_file" PASS_REGULAR_EXPRESSION "\n0 difference\\(s\\)")
set_tests_properties(tools.python_reads_boundary_only_file tools.info_summarises_a_boundary_only_file PROPERTIES
                     FIXTURES_REQUIRED tools_boundary_file)

# The conceptual study end to end: one-at-a-time designs, transitions, figure.
set(_examples ${CMAKE_CURRENT_BINARY_DIR}/examples)
file(MAKE_DIRECTORY ${_examples})  # an explicit -o never creates its folder
set(_concept ${_examples}/conceptual-study.h5)
add_test(NAME tools.conceptual_study_runs
         COMMAND tailsweep run ${PROJECT_SOURCE_DIR}/examples/conceptual-study.json -o ${_concept} --overwrite -q)
set_tests_properties(tools.conceptual_study_runs PROPERTIES FIXTURES_SETUP tools_concept_file
                     PASS_REGULAR_EXPRESSION "13 jobs in .* s; transitions: converged 13")

# Static versus dynamic end to end: envelope, 54 transitions, /comparison, figure.
set(_svd ${_examples}/static-vs-dynamic.h5)
add_test(NAME tools.static_vs_dynamic_runs
         COMMAND tailsweep run ${PROJECT_SOURCE_DIR}/examples/static-vs-dynamic.json -o ${_svd} --overwrite -q)
set_tests_properties(tools.static_vs_dynamic_runs PROPERTIES FIXTURES_SETUP tools_svd_file
                     PASS_REGULAR_EXPRESSION "354 jobs in .* s; trims: .*; transitions: converged")
add_test(NAME tools.static_vs_dynamic_cases_end_inside
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_end_inside.py ${_svd})
set_tests_properties(tools.static_vs_dynamic_cases_end_inside PROPERTIES FIXTURES_REQUIRED tools_svd_file)
add_test(NAME tools.python_reads_comparison_file
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_envelope_file.py $<TARGET_FILE:tailsweep> ${_svd})
set_tests_properties(tools.python_reads_comparison_file PROPERTIES FIXTURES_REQUIRED tools_svd_file)

add_test(NAME tools.info_summarises_a_file COMMAND tailsweep info ${_out})
set_tests_properties(tools.info_summarises_a_file PROPERTIES FIXTURES_REQUIRED tools_small_file
                     PASS_REGULAR_EXPRESSION "small.h5: complete.*static: 2 design\\(s\\) x 23 pitch x 27 airspeed; .*trimmed")
add_test(NAME tools.info_explains_a_file_that_is_not_hdf5 COMMAND tailsweep info ${_data}/bad-spec.json)
set_tests_properties(tools.info_explains_a_file_that_is_not_hdf5 PROPERTIES
                     PASS_REGULAR_EXPRESSION "tailsweep: error: .*bad-spec.json. is not an HDF5 file\n$")

# Crash safety: kill -9 at random moments, resume, identical datasets.
add_test(NAME tools.kill_9_then_resume_gives_identical_datasets
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:tailsweep> ${TAILSWEEP_PYTHON}
                 ${_data}/resume-spec.json ${CMAKE_CURRENT_BINARY_DIR}/kill-resume)
set_tests_properties(tools.kill_9_then_resume_gives_identical_datasets PROPERTIES TIMEOUT 300)
# Design sensitivities are journalled with their cases and reloaded on a resume.
add_test(NAME tools.kill_9_then_resume_keeps_the_sensitivities
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.sh $<TARGET_FILE:tailsweep> ${TAILSWEEP_PYTHON}
                 ${_data}/sensitivity-envelope.json ${CMAKE_CURRENT_BINARY_DIR}/kill-resume-sensitivities)
set_tests_properties(tools.kill_9_then_resume_keeps_the_sensitivities PROPERTIES TIMEOUT 300)
# Job identity: --reuse of an extended spec, shards + merge, identical to a fresh run.
add_test(NAME tools.reuse_shards_and_merge_give_identical_datasets
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reuse_shard_merge_test.sh $<TARGET_FILE:tailsweep> ${TAILSWEEP_PYTHON}
                 ${_data}/reuse-small.json ${_data}/reuse-extended.json ${CMAKE_CURRENT_BINARY_DIR}/reuse-shard-merge)
set_tests_properties(tools.reuse_shards_and_merge_give_identical_datasets PROPERTIES TIMEOUT 120)
# A shard's run killed, resumed: identical to the uninterrupted shard.
add_test(NAME tools.killed_shard_resumes_identical
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_kill_resume_test.sh $<TARGET_FILE:tailsweep> ${TAILSWEEP_PYTHON}
                 ${_data}/mpi-kill.json ${CMAKE_CURRENT_BINARY_DIR}/shard-kill)
set_tests_properties(tools.killed_shard_resumes_identical PROPERTIES TIMEOUT 120)
# MPI: 1, 2, 3 ranks identical to the plain run; a killed rank, resume, identical.
find_program(TAILSWEEP_MPIRUN mpirun)
if(TAILSWEEP_WITH_MPI AND TAILSWEEP_MPIRUN)
  add_test(NAME tools.mpi_ranks_and_a_killed_rank_give_identical_datasets
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh $<TARGET_FILE:tailsweep> ${TAILSWEEP_PYTHON}
                   ${_data}/reuse-extended.json ${_data}/mpi-kill.json ${CMAKE_CURRENT_BINARY_DIR}/mpi)
  set_tests_properties(tools.mpi_ranks_and_a_killed_rank_give_identical_datasets PROPERTIES TIMEOUT 240)
  # --reuse and --shard over ranks; a shard over 2 ranks killed, resumed over 3.
  foreach(_mode reuse shards)
    add_test(NAME tools.mpi_${_mode}_give_identical_datasets
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_reuse_shards_test.sh ${_mode} $<TARGET_FILE:tailsweep>
                     ${TAILSWEEP_PYTHON} ${_data}/reuse-small.json ${_data}/reuse-extended.json
                     ${CMAKE_CURRENT_BINARY_DIR}/mpi-${_mode})
    set_tests_properties(tools.mpi_${_mode}_give_identical_datasets PROPERTIES TIMEOUT 120)
  endforeach()
  add_test(NAME tools.mpi_killed_shard_resumes_over_other_ranks_identical
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_kill_resume_test.sh $<TARGET_FILE:tailsweep>
                   ${TAILSWEEP_PYTHON} ${_data}/mpi-kill.json ${CMAKE_CURRENT_BINARY_DIR}/mpi-shard-kill 2 3)
  set_tests_properties(tools.mpi_killed_shard_resumes_over_other_ranks_identical PROPERTIES TIMEOUT 120)
endif()
add_test(NAME tools.resume_without_a_journal_explains COMMAND tailsweep resume ${CMAKE_CURRENT_BINARY_DIR}/none.h5)
set_tests_properties(tools.resume_without_a_journal_explains PROPERTIES
                     PASS_REGULAR_EXPRESSION "no run to resume at .*none.h5")

# Safety of the command line: usage errors, output paths, bad input, two
# writers, SIGHUP, the journal of an interrupted run.
add_test(NAME tools.cli_refuses_careless_use_safely
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_safety_test.sh $<TARGET_FILE:tailsweep>
                 ${_data}/resume-spec.json ${CMAKE_CURRENT_BINARY_DIR}/cli-safety)
set_tests_properties(tools.cli_refuses_careless_use_safely PROPERTIES TIMEOUT 300)

# No result changes: every example's datasets against the digests written by
# `example_digests.py write` (README, "Tests"). The conceptual study and
# static-versus-dynamic files come from the tests above.
set(_example_fixtures tools_concept_file tools_svd_file)
foreach(_example paper-envelope paper-forward paper-backward paper-hover)
  add_test(NAME tools.example_${_example}_runs
           COMMAND tailsweep run ${PROJECT_SOURCE_DIR}/examples/${_example}.json
                   -o ${_examples}/${_example}.h5 --overwrite -q --threads 2)
  set_tests_properties(tools.example_${_example}_runs PROPERTIES FIXTURES_SETUP tools_example_${_example})
  list(APPEND _example_fixtures tools_example_${_example})
endforeach()
# The digests are the portable build's: a TAILSWEEP_NATIVE build rounds
# differently (vector widths, fused multiply-adds) and is not compared.
if(NOT TAILSWEEP_NATIVE)
  add_test(NAME tools.examples_match_their_digests
           COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/example_digests.py check
                   ${_data}/example-digests.json ${_examples}/paper-envelope.h5 ${_examples}/paper-forward.h5
                   ${_examples}/paper-backward.h5 ${_examples}/paper-hover.h5 ${_concept} ${_svd})
  set_tests_properties(tools.examples_match_their_digests PROPERTIES FIXTURES_REQUIRED "${_example_fixtures}"
                       PASS_REGULAR_EXPRESSION "6 examples identical")
endif()

# A full disk: one line, exit 1, no crash, resumable.
add_test(NAME tools.disk_full_is_one_line_and_resumable
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh $<TARGET_FILE:tailsweep>
                 ${_data}/resume-spec.json ${CMAKE_CURRENT_BINARY_DIR}/disk-full)
set_tests_properties(tools.disk_full_is_one_line_and_resumable PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# Power loss: the journal fdatasynced, OUT.part fsynced before its rename,
# the folder after (traced by strace).
add_test(NAME tools.output_is_synced_to_disk_before_and_after_the_rename
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fsync_test.sh $<TARGET_FILE:tailsweep>
                 ${_data}/small-envelope.json ${CMAKE_CURRENT_BINARY_DIR}/fsync)
set_tests_properties(tools.output_is_synced_to_disk_before_and_after_the_rename PROPERTIES SKIP_RETURN_CODE 77)

# Every example's file (written above) and the small envelope, for the
# figures, report and export tests.
set(tools_small-envelope_h5 ${_out})
set(tools_small-boundary_h5 ${_boundary})
set(tools_small-boundary_fixture tools_boundary_file)
set(tools_conceptual-study_h5 ${_concept})
set(tools_static-vs-dynamic_h5 ${_svd})
foreach(_example paper-envelope paper-forward paper-backward paper-hover)
  set(tools_${_example}_h5 ${_examples}/${_example}.h5)
endforeach()
set(tools_small-envelope_fixture tools_small_file)
set(tools_conceptual-study_fixture tools_concept_file)
set(tools_static-vs-dynamic_fixture tools_svd_file)
foreach(_example paper-envelope paper-forward paper-backward paper-hover)
  set(tools_${_example}_fixture tools_example_${_example})
endforeach()

# `tailsweep figures` on every example output draws exactly the figures the
# file supports (the model's Figs. 4, 5, 8 from any file's vehicle).
set(_model fig04-aerodynamic-coefficients fig05-thrust-limit fig08-actuators)
set(_forward fig17-forward-J1 fig19-forward-J2 fig20-forward-J3 fig17-19-20-forward-J1-J3)
set(_backward fig21-backward-J1 fig22-backward-J2 fig23-backward-J3 fig21-23-backward-J1-J3)
set(_figures_small-envelope ${_model} fig07-envelope fig07-envelopes-by-design)
set(_figures_paper-envelope ${_model} fig07-envelope)
set(_figures_small-boundary ${_model} fig07-envelope fig07-envelopes-by-design)
set(_figures_paper-forward ${_model} ${_forward} fig18-initial-states)
set(_figures_paper-backward ${_model} ${_backward})
set(_figures_paper-hover ${_model} fig14-hover-states fig15-hover-climbs fig16-forward-flight)
set(_figures_conceptual-study ${_model} fig17-forward-J1 fig24-conceptual)
set(_figures_static-vs-dynamic ${_model} fig07-envelope ${_forward} fig18-initial-states ${_backward}
    fig25-static-dynamic)
foreach(_example small-envelope small-boundary paper-envelope paper-forward paper-backward paper-hover
                 conceptual-study static-vs-dynamic)
  add_test(NAME tools.figures_of_${_example}
           COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_figures.py $<TARGET_FILE:tailsweep>
                   ${tools_${_example}_h5} ${CMAKE_CURRENT_BINARY_DIR}/figures-${_example} ${_figures_${_example}})
  set_tests_properties(tools.figures_of_${_example} PROPERTIES FIXTURES_REQUIRED ${tools_${_example}_fixture})
endforeach()
# netCDF-C copies every example's file (and the small ones): no filter on a
# variable-length string, nothing netCDF-4 cannot represent.
find_program(TAILSWEEP_NCCOPY nccopy REQUIRED)
foreach(_example small-envelope small-boundary paper-envelope paper-forward paper-backward paper-hover
                 conceptual-study static-vs-dynamic)
  add_test(NAME tools.nccopy_copies_${_example}
           COMMAND ${TAILSWEEP_NCCOPY} ${tools_${_example}_h5} ${CMAKE_CURRENT_BINARY_DIR}/nccopy-${_example}.nc)
  set_tests_properties(tools.nccopy_copies_${_example} PROPERTIES FIXTURES_REQUIRED ${tools_${_example}_fixture})
endforeach()
# The tornado chart of the design sensitivities, from the small spec with them on.
add_test(NAME tools.figures_of_sensitivities
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_figures.py $<TARGET_FILE:tailsweep>
                 ${_sens} ${CMAKE_CURRENT_BINARY_DIR}/figures-sensitivities ${_model} fig07-envelope
                 fig07-envelopes-by-design fig17-forward-J1 fig24-conceptual fig25-static-dynamic sensitivity-tornado)
set_tests_properties(tools.figures_of_sensitivities PROPERTIES FIXTURES_REQUIRED tools_sensitivity_file)

# A Saltelli file's sixteen designs: the tornado draws the first few and says so.
add_test(NAME tools.tornado_of_many_designs_is_capped
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_tornado_cap.py $<TARGET_FILE:tailsweep> ${_sobol}
                 ${CMAKE_CURRENT_BINARY_DIR}/figures-tornado-cap)
set_tests_properties(tools.tornado_of_many_designs_is_capped PROPERTIES FIXTURES_REQUIRED tools_sobol_file)

add_test(NAME tools.figures_of_sobol_indices
         COMMAND tailsweep figures ${_sobol} -o ${CMAKE_CURRENT_BINARY_DIR}/figures-sobol --only sensitivity-sobol)
set_tests_properties(tools.figures_of_sobol_indices PROPERTIES FIXTURES_REQUIRED tools_sobol_file
                     PASS_REGULAR_EXPRESSION "wrote sensitivity-sobol: .*sensitivity-sobol.png")

# What a file cannot support fails in one line, without a traceback.
set(_one_line ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_one_line_failure.py)
add_test(NAME tools.figures_without_the_group_fail_in_one_line
         COMMAND ${_one_line} "skipped fig25-static-dynamic: needs /transitions and /trajectories"
                 $<TARGET_FILE:tailsweep> figures ${tools_paper-envelope_h5} -o ${CMAKE_CURRENT_BINARY_DIR}/none
                 --only 25)
add_test(NAME tools.figures_of_a_study_without_designs_fail_in_one_line
         COMMAND ${_one_line} "skipped fig24-conceptual: needs several designs \\(a design study\\); this file has 1"
                 $<TARGET_FILE:tailsweep> figures ${tools_paper-forward_h5} -o ${CMAKE_CURRENT_BINARY_DIR}/none
                 --only fig24)
add_test(NAME tools.figures_without_sensitivities_skip_the_tornado_in_one_line
         COMMAND ${_one_line} "skipped sensitivity-tornado: needs /sensitivities, which this file does not have"
                 $<TARGET_FILE:tailsweep> figures ${tools_paper-envelope_h5} -o ${CMAKE_CURRENT_BINARY_DIR}/none
                 --only sensitivity-tornado)
add_test(NAME tools.figures_without_sobol_indices_skip_them_in_one_line
         COMMAND ${_one_line} "skipped sensitivity-sobol: needs Sobol indices"
                 $<TARGET_FILE:tailsweep> figures ${_sens} -o ${CMAKE_CURRENT_BINARY_DIR}/none --only sensitivity-sobol)
set_tests_properties(tools.figures_without_sobol_indices_skip_them_in_one_line PROPERTIES
                     FIXTURES_REQUIRED tools_sensitivity_file)
add_test(NAME tools.export_without_the_group_fails_in_one_line
         COMMAND ${_one_line} "tailsweep export: .*paper-envelope.h5 has no /transitions group"
                 $<TARGET_FILE:tailsweep> export ${tools_paper-envelope_h5} --group transitions --format csv)
add_test(NAME tools.report_of_a_file_that_is_not_hdf5_fails_in_one_line
         COMMAND ${_one_line} "tailsweep report: .*bad-spec.json: cannot be read as an HDF5 sweep file"
                 $<TARGET_FILE:tailsweep> report ${_data}/bad-spec.json -o ${CMAKE_CURRENT_BINARY_DIR}/none.html)
set_tests_properties(tools.figures_without_the_group_fail_in_one_line tools.export_without_the_group_fails_in_one_line
                     tools.figures_without_sensitivities_skip_the_tornado_in_one_line
                     PROPERTIES FIXTURES_REQUIRED tools_example_paper-envelope)
set_tests_properties(tools.figures_of_a_study_without_designs_fail_in_one_line
                     PROPERTIES FIXTURES_REQUIRED tools_example_paper-forward)

# The report parses and lists every case; Chromium renders it where installed.
foreach(_example small-envelope conceptual-study static-vs-dynamic)
  add_test(NAME tools.report_of_${_example}
           COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py $<TARGET_FILE:tailsweep>
                   ${tools_${_example}_h5} ${CMAKE_CURRENT_BINARY_DIR}/report-${_example}.html)
  set_tests_properties(tools.report_of_${_example} PROPERTIES FIXTURES_REQUIRED ${tools_${_example}_fixture})
endforeach()
set_tests_properties(tools.report_of_static-vs-dynamic PROPERTIES FIXTURES_SETUP tools_svd_report)
add_test(NAME tools.report_renders_in_headless_chromium
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py
                 --chromium ${CMAKE_CURRENT_BINARY_DIR}/report-static-vs-dynamic.html)
set_tests_properties(tools.report_renders_in_headless_chromium PROPERTIES FIXTURES_REQUIRED tools_svd_report
                     SKIP_RETURN_CODE 77)

# Exported tables round-trip through pandas with the numbers h5py reads.
foreach(_example small-envelope paper-forward conceptual-study)
  add_test(NAME tools.export_of_${_example}_round_trips
           COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_export.py $<TARGET_FILE:tailsweep>
                   ${tools_${_example}_h5} ${CMAKE_CURRENT_BINARY_DIR}/export-${_example})
  set_tests_properties(tools.export_of_${_example}_round_trips PROPERTIES
                       FIXTURES_REQUIRED ${tools_${_example}_fixture})
endforeach()

# The record schema is what the docs' tables say.
add_test(NAME tools.layout_docs_match_the_schema
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout_docs.py $<TARGET_FILE:tailsweep>
                 ${PROJECT_SOURCE_DIR}/docs/hdf5-layout.md)
set_tests_properties(tools.layout_docs_match_the_schema PROPERTIES PASS_REGULAR_EXPRESSION " 0 problem\\(s\\)")
add_test(NAME tools.schema_lists_every_group COMMAND tailsweep schema)
set_tests_properties(tools.schema_lists_every_group PROPERTIES
                     PASS_REGULAR_EXPRESSION "/designs\n.*/static\n.*/transitions\n.*/trajectories\n.*/messages\n.*/comparison\n.*/sensitivities\n")
add_test(NAME tools.python_tools_read_schema_variables
         COMMAND ${TAILSWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_tool_reads.py $<TARGET_FILE:tailsweep>
                 ${PROJECT_SOURCE_DIR}/tools/tailsweep_figures.py ${PROJECT_SOURCE_DIR}/tools/tailsweep_report.py
                 ${PROJECT_SOURCE_DIR}/tools/tailsweep_export.py ${PROJECT_SOURCE_DIR}/tools/compare_envelopes.py
                 ${PROJECT_SOURCE_DIR}/tools/static_table.py ${PROJECT_SOURCE_DIR}/tools/tailsweep_io.py)
set_tests_properties(tools.python_tools_read_schema_variables PROPERTIES PASS_REGULAR_EXPRESSION " 0 problem\\(s\\)")

# tailsweep as an installed package: install to a temporary prefix, build a
# C++-only consumer with find_package(tailsweep) and trim one point.
add_test(NAME tools.installed_package_builds_a_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/installed)
set_tests_properties(tools.installed_package_builds_a_consumer PROPERTIES TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "hover trim: status trimmed")
