# The study pipeline end to end on tiny_study.toml (label pipeline): two very coarse dam-break runs
# (about 15 s of solver time on one thread), interrupted and resumed, extracted, tabulated, plotted,
# rendered and reported. Drivers run under Debian's /usr/bin/python3 (tomllib, matplotlib).
set(TINY_ROOT ${SEDSPH_TEST_SCRATCH}/tiny_study)
# The build directory the study takes its tools from (solver/sph-solve, extract/extract-*).
set(PIPELINE_DRIVER /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_test.py
    --study ${CMAKE_CURRENT_SOURCE_DIR}/tiny_study.toml --runs-root ${TINY_ROOT}
    --build $<TARGET_FILE_DIR:sph-solve>/..)

# pipeline_step(NAME FIXTURES_REQUIRED FIXTURES_SETUP): one step of pipeline_test.py. The steps share
# the runs root, so a resource lock keeps any two of them from running at the same time.
function(pipeline_step name required setup)
  add_test(NAME pipeline.${name} COMMAND ${PIPELINE_DRIVER} ${name})
  set_tests_properties(pipeline.${name} PROPERTIES LABELS pipeline TIMEOUT 600 RESOURCE_LOCK tiny_study
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  if(required)
    set_tests_properties(pipeline.${name} PROPERTIES FIXTURES_REQUIRED ${required})
  endif()
  if(setup)
    set_tests_properties(pipeline.${name} PROPERTIES FIXTURES_SETUP ${setup})
  endif()
endfunction()

pipeline_step(interrupt "" tiny_interrupted)            # background start, --stop half-way
pipeline_step(resume tiny_interrupted tiny_study)       # same command: resumes, extracts, reports
pipeline_step(report tiny_study "")                     # tables hold numbers, figures not blank
pipeline_step(rerun tiny_study "")                      # nothing redone, report byte-identical
set_tests_properties(pipeline.rerun PROPERTIES DEPENDS pipeline.report)

# One ParaView state on a run of the study, beside the renders inside the report.
add_test(NAME pipeline.pvstate COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../pvstate/check_render.py
         fields ${TINY_ROOT}/dr0.006 ${TINY_ROOT}/fields.png -- --time 0.281)
set_tests_properties(pipeline.pvstate PROPERTIES LABELS "pipeline;pvstate" TIMEOUT 300
                     FIXTURES_REQUIRED tiny_study RESOURCE_LOCK tiny_study)
