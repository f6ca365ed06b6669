# Every test of the project but the RapidCheck properties (property/), by area of src/: one
# GoogleTest executable per suite, the command-line and end-to-end scripts beside them. Labels:
# unit (each area and the command-line tests), reproduce (sweep, merge, the studies, the
# integrity of intermediate files), report (the PDF). Test data: tests/data (golden traces,
# fuzz regressions, the claims engine's synthetic results and claims files, small plans).

# twofacets_area_tests(AREA LABEL SUITE...): AREA/SUITE_test.cpp, the test of src/AREA/SUITE.cpp
# (the mirrored path), as the executable SUITE_test, or AREA_SUITE_test with '/' as '_' for an
# area of several levels (studies/mechanism/study_test.cpp: studies_mechanism_study_test).
function(twofacets_area_tests area label)
  foreach(suite IN LISTS ARGN)
    if(area MATCHES "/")
      string(REPLACE "/" "_" prefix "${area}")
      twofacets_add_test(${prefix}_${suite}_test ${label} ${area}/${suite}_test.cpp)
    else()
      twofacets_add_test(${suite}_test ${label} ${area}/${suite}_test.cpp)
    endif()
  endforeach()
endfunction()

twofacets_area_tests(core unit rng)
twofacets_area_tests(io unit files seal staged_files toml_utf8 toml_table csv register)
twofacets_area_tests(maze unit maze optimal constraints generate)
twofacets_area_tests(env unit environment slip)  # slip: E3 and M3a (issue 15 item 1)
# boltzmann_screen: the screened Boltzmann choice never returns an action the literal code
# would not (spec B1); reference_runner: the optimised runner and the literal reading of
# src/run/reference_runner.cpp agree bit for bit (docs/performance.md).
twofacets_area_tests(explore unit boltzmann recency boltzmann_screen)
twofacets_area_tests(learn unit q_update temperature)
# issue 14: B3 (epsilon-greedy), K1-K2 (Dyna's model), K3's planning bonus worked by hand.
twofacets_area_tests(explore unit epsilon_greedy)
twofacets_area_tests(learn unit dyna_model planning_bonus)
twofacets_area_tests(detect unit detector statistics)
twofacets_area_tests(tex unit claims_table)  # the tex writers' helpers (issue 22 item 7)
twofacets_area_tests(config unit settings params spec_register)
twofacets_area_tests(run unit runner sweep output golden reference_runner)
twofacets_area_tests(report unit discussion)  # the Discussion's facets (tex/discussion.hpp)
# The studies (src/studies): the point machinery, and each study's folder.
twofacets_area_tests(studies unit point)
twofacets_area_tests(studies/mechanism unit probe study)
twofacets_area_tests(studies/stochastic unit study tex)  # Y5 (issue 15 item 1)
twofacets_area_tests(studies/cross unit study)
twofacets_area_tests(studies/scale unit study)
twofacets_area_tests(studies/game unit game_spec play study)
foreach(suite IN ITEMS seal staged_files output point)
  target_link_libraries(${suite}_test PRIVATE nlohmann_json::nlohmann_json)  # sealed manifests
endforeach()

# src/stats, and against Armadillo as an independent numerical oracle (the only target that
# links Armadillo; armadillo_oracle_test.cpp says why).
twofacets_add_test(stats_test unit
  stats/descriptive_test.cpp stats/t_tests_test.cpp stats/rank_tests_test.cpp stats/holm_test.cpp
  stats/bootstrap_test.cpp stats/clopper_pearson_test.cpp stats/resampled_location_test.cpp
  stats/survival_test.cpp stats/proportion_test.cpp stats/margin_tests_test.cpp stats/improvement_test.cpp)
twofacets_add_test(stats_oracle_test unit stats/armadillo_oracle_test.cpp)
target_link_libraries(stats_oracle_test PRIVATE twofacets::armadillo)
# src/claims on the synthetic results of data/claims (sealed at test time: fixture_results.hpp).
twofacets_add_test(claims_test unit
  claims/claims_file_test.cpp claims/epochs_table_test.cpp claims/per_seed_test.cpp claims/verdict_test.cpp
  claims/margin_test_test.cpp claims/claim_model_test.cpp claims/rule_power_test.cpp claims/aa_test.cpp
  claims/curves_test.cpp claims/views_tex_test.cpp
  run/steps_table_test.cpp)  # src/run/steps_table.cpp, on the claims fixtures
target_link_libraries(claims_test PRIVATE nlohmann_json::nlohmann_json)

# The reproduction (ctest -L reproduce): the chunk partition, shards and checks, the plan
# reader, sweep/merge as library calls, the studies' plans; they use data/plans/tiny.toml (2
# pairs, 20 seeds, 3 seeds a chunk) or the figures' plan with its test_seeds.
foreach(suite IN ITEMS chunks plan sweep_merge studies)
  twofacets_add_test(reproduce_${suite}_test reproduce reproduce/${suite}_test.cpp)
endforeach()
target_link_libraries(reproduce_sweep_merge_test PRIVATE nlohmann_json::nlohmann_json)

# Test-only: hand-written results fixtures sealed as the suite writes them (fixture_results.hpp).
add_executable(twofacets_seal_fixtures tools/seal_fixtures.cpp)
target_link_libraries(twofacets_seal_fixtures PRIVATE twofacets::core nlohmann_json::nlohmann_json
                      twofacets::warnings twofacets_test_support)

# twofacets_script_test(NAME LABEL TIMEOUT SCRIPT ARGS...): a bash script as one test.
function(twofacets_script_test name label timeout script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()
set(spec ${PROJECT_SOURCE_DIR}/spec)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(repro ${PROJECT_SOURCE_DIR}/reproduce)
# `run`'s outputs and every malformed input (exit 2, one line); claims, aa, curves on the
# synthetic results and their refusal of damaged results.
twofacets_script_test(cli_test unit 120 cli/cli_test.sh $<TARGET_FILE:twofacets> ${spec})
# Half-written outputs (issue 23, O8): run and curves killed at each rename (strace), then run
# again; ulimit -f; run --replace across protocols; maze generate over triples.
# tex findings: the audit numbers from epochs.csv, false alarms per epoch and run (issue 21 item 10).
twofacets_script_test(findings_test unit 120 tex/findings_test.sh $<TARGET_FILE:twofacets> ${spec})
twofacets_script_test(commit_kill_test unit 300 cli/commit_kill_test.sh $<TARGET_FILE:twofacets> ${spec})
twofacets_script_test(stats_cli_test unit 120 cli/stats_cli_test.sh $<TARGET_FILE:twofacets> ${data}/claims ${spec}
                      $<TARGET_FILE:twofacets_seal_fixtures>)
# The textbook's claims (family textbook) on a small real run of the blocking and shortcut
# scenarios (seeds 0-9): twofacets claims --family textbook, T1 and T3 recomputed from steps.csv.
twofacets_script_test(textbook_claims_test unit 300 claims/textbook_claims_test.sh $<TARGET_FILE:twofacets> ${spec})
# `run` under the time-step budget (issue 14, P5, O9): steps.csv, its seal and manifest record, refusals.
twofacets_script_test(textbook_cli_test unit 120 cli/textbook_cli_test.sh $<TARGET_FILE:twofacets> ${spec})
# E3 at p = 0: the results of the commit before the slip existed, bit for bit (issue 15 item 1).
twofacets_script_test(slip_cli_test unit 300 cli/slip_cli_test.sh $<TARGET_FILE:twofacets> ${spec} ${data})
# sweep, merge, shards, resumption; the studies end to end; intermediate files that cannot be
# silently wrong (spec/algorithms.md O3-O8).
twofacets_script_test(reproduce_sweep_test reproduce 300 reproduce/sweep_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
twofacets_script_test(reproduce_studies_cli_test reproduce 300 reproduce/studies_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
twofacets_script_test(reproduce_mechanism_cli_test reproduce 300 reproduce/mechanism_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
# The stochastic mazes (issue 15 item 1): the study on a small plan, alarms recomputed from runs, refusals.
twofacets_script_test(reproduce_stochastic_test reproduce 300 reproduce/stochastic_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
# The textbook's figures (issue 14 item 4): `textbook plan`, `textbook run`, `textbook tex` on runs of
# 5 seeds, the curves recomputed from steps.csv, refusals.
twofacets_script_test(reproduce_textbook_test reproduce 300 reproduce/textbook_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
twofacets_script_test(reproduce_integrity_test reproduce 300 reproduce/integrity_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
# Identity, not just integrity (issue 22 item 3, O6a, O11a): the readers, tex, verify and the
# studies refuse an intact file that is not the one they expect (exit 2, one line).
twofacets_script_test(reproduce_identity_test reproduce 300 reproduce/identity_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
# The report: Makefile.paper at a small seed count into temporary folders with this build's
# binary, the PDF checked with pdftotext. Needs the report profile of scripts/install-deps.sh.
twofacets_script_test(report_pdf_test report 900 report/report_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# Issue 15 items 3-4 (the scale study): the N x N generator (G4-G6), the scaled protocol, the
# per-run measures and bands (Y6), the plan's refusals; the study end to end and the command
# line's refusals on its small set (label reproduce).
twofacets_area_tests(maze unit scale_generate)
twofacets_script_test(reproduce_scale_test reproduce 600 reproduce/scale_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
twofacets_script_test(scale_cli_test unit 120 cli/scale_cli_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
# A25-A27 name keys of reproduce/scale.toml (tests/config/spec_register_test.cpp).
# The coordination game (issue 15 item 2): W1-W9, B1 and X1-X3 generalised to an action count,
# the refusals of bad game data (exit 2, one line, nothing written) and the study end to end on
# the plan's test_seeds.
twofacets_area_tests(explore unit boltzmann_actions recency_actions)
twofacets_script_test(game_cli_test unit 120 cli/game_cli_test.sh $<TARGET_FILE:twofacets> ${spec})
twofacets_script_test(reproduce_game_test reproduce 300 reproduce/game_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro})
# Slurm (issue 16): a one-node cluster of the test's own, reproduce/slurm/submit.sh's job arrays
# and dependent jobs equal to a local run byte for byte, a shard cancelled mid-way and
# resubmitted; skipped (77) only where the daemons are not installed and cannot be (not root).
twofacets_script_test(slurm_test slurm 300 slurm/slurm_test.sh $<TARGET_FILE:twofacets> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_test PROPERTIES SKIP_RETURN_CODE 77)
# submit.sh's checks of its arguments, before it creates or submits anything (issue 23), against
# stand-ins for sbatch and scancel: no cluster needed.
twofacets_script_test(slurm_submit_args_test unit 60 slurm/submit_args_test.sh $<TARGET_FILE:twofacets> ${PROJECT_SOURCE_DIR})
# Study shards on one machine (O11): shards side by side and the finishing pass equal to the
# unsharded run for the three studies, the locks, bad --shard values.
twofacets_script_test(reproduce_study_shards_test reproduce 300 reproduce/study_shards_test.sh $<TARGET_FILE:twofacets> ${spec} ${repro} ${data})
# The agent protocol (issue 24, docs/agent-protocol.md, P6): the messages and every refusal of an
# answer (protocol); the echo agent through the pipe equal to its policy in process, thread-count
# independence, the manifest and identity (external_run); the Python Boltzmann learner against
# q_tmin0.05 at fixed seeds, and the same test failing for agents that misread states or rewards
# (agreement); every bad agent of the issue's item 6 on the command line (bad_agents); the
# installed package used by an outside project (installed_package).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
twofacets_area_tests(agent unit protocol external_run agreement)
foreach(suite IN ITEMS external_run agreement)
  target_compile_definitions(${suite}_test PRIVATE TWOFACETS_PYTHON="${Python3_EXECUTABLE}"
    TWOFACETS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/agents"
    TWOFACETS_ECHO_AGENT="$<TARGET_FILE:twofacets_echo_agent>")
  add_dependencies(${suite}_test twofacets_echo_agent)
endforeach()
target_link_libraries(external_run_test PRIVATE nlohmann_json::nlohmann_json)
twofacets_script_test(bad_agents_test unit 300 agent/bad_agents_test.sh $<TARGET_FILE:twofacets> ${spec}
                      ${data}/agents ${Python3_EXECUTABLE})
# cross run --agent-cmd (issue 24 item 3): the substituted claims with boltzmann_q.py on a small folder.
twofacets_script_test(cross_agent_test unit 300 agent/cross_agent_test.sh $<TARGET_FILE:twofacets> ${spec}
                      ${PROJECT_SOURCE_DIR}/examples/agents ${Python3_EXECUTABLE})
# The report card of an external agent (issue 24 item 4): `make card` with boltzmann_q.py at 3 seeds.
twofacets_script_test(card_test report 900 report/card_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE})
twofacets_script_test(installed_package_test unit 600 agent/installed_package_test.sh $<TARGET_FILE:twofacets> ${spec}
                      ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE})
