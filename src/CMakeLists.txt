# twofacets::core, the library: everything the command line does is callable from here. Its
# folders by layer, lowest first; a folder includes only from those listed before it
# (maze and env are one layer, the world: maze/optimal's V* and distances use env's moves).
add_library(twofacets_core
  # core: errors, random streams, threads, seed ranges; io: every file format and the disk's rules
  core/seed_range.cpp
  io/files.cpp io/seal.cpp io/folder_lock.cpp io/staged_files.cpp io/toml_file.cpp io/toml_table.cpp io/csv.cpp
  io/csv_table.cpp io/latex.cpp io/register.cpp
  # the mathematics: statistics, mazes, the environment, learners, exploration rules, the detector
  stats/descriptive.cpp stats/t_tests.cpp stats/rank_sum.cpp stats/mann_whitney.cpp stats/wilcoxon.cpp
  stats/holm.cpp stats/bootstrap.cpp stats/clopper_pearson.cpp stats/resampled_location.cpp stats/location_bootstrap.cpp
  stats/kaplan_meier.cpp stats/log_rank.cpp stats/z_test.cpp stats/proportion.cpp stats/improvement.cpp
  maze/maze.cpp maze/optimal.cpp maze/constraints.cpp maze/generate.cpp maze/slip_values.cpp
  env/environment.cpp
  learn/dyna_model.cpp
  explore/boltzmann.cpp explore/recency.cpp
  detect/statistics.cpp detect/detector.cpp detect/calibration.cpp
  # the spec's files as parameters; runs, sweeps and their files; the claims engine
  config/settings.cpp config/params.cpp config/spec.cpp
  run/identity.cpp run/results_check.cpp run/run_folder.cpp run/verify.cpp run/runner.cpp run/sweep.cpp run/output.cpp
  run/plan.cpp run/chunks.cpp run/sweep_job.cpp run/merge.cpp run/reference_runner.cpp run/steps_output.cpp run/steps_table.cpp
  claims/claim.cpp claims/claims_file.cpp claims/epochs_table.cpp claims/per_seed.cpp claims/significance.cpp
  claims/verdict.cpp claims/margin_test.cpp claims/claim_model.cpp claims/rule_power.cpp claims/aa.cpp claims/parallel.cpp
  claims/evaluate.cpp claims/report.cpp
  claims/curves.cpp claims/root_seed.cpp claims/views_tex.cpp
  # the report's parts that are not a study's: figures, claims tables, register, provenance, discussion
  tex/claims_table.cpp tex/register_table.cpp tex/figures.cpp tex/provenance.cpp tex/findings.cpp tex/discussion.cpp
  # the studies: the shared point machinery, then one folder per study (docs/adding-a-study.md)
  studies/plan_fields.cpp studies/point.cpp studies/study.cpp studies/registry.cpp
  studies/sensitivity/plan.cpp studies/sensitivity/study.cpp studies/sensitivity/tex.cpp studies/sensitivity/entry.cpp
  studies/robustness/plan.cpp studies/robustness/statement_quotes.cpp studies/robustness/study.cpp
  studies/robustness/tex.cpp studies/robustness/entry.cpp
  studies/mechanism/plan.cpp studies/mechanism/premises.cpp studies/mechanism/probe.cpp studies/mechanism/study.cpp
  studies/mechanism/tex.cpp studies/mechanism/entry.cpp
  studies/textbook/plan.cpp studies/textbook/curves.cpp studies/textbook/tex.cpp studies/textbook/entry.cpp
  studies/cross/study.cpp studies/cross/agent.cpp studies/cross/entry.cpp
  studies/stochastic/plan.cpp studies/stochastic/premises.cpp studies/stochastic/study.cpp studies/stochastic/tex.cpp
  studies/stochastic/entry.cpp
  studies/game/game_spec.cpp studies/game/premises.cpp studies/game/play.cpp studies/game/metrics.cpp
  studies/game/study.cpp studies/game/tex.cpp studies/game/entry.cpp
  studies/scale/plan.cpp studies/scale/study.cpp studies/scale/tex.cpp studies/scale/entry.cpp)
add_library(twofacets::core ALIAS twofacets_core)
add_dependencies(twofacets_core twofacets_version_info)
target_compile_features(twofacets_core PUBLIC cxx_std_20)
target_include_directories(twofacets_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_compile_definitions(twofacets_core PRIVATE TWOFACETS_DEFAULT_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec")
target_link_libraries(twofacets_core
  PUBLIC twofacets::pcg toml11::toml11 Boost::headers
  PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads Eigen3::Eigen twofacets::warnings)

# The command line: one file per command, and one for every study of the registry.
add_executable(twofacets cli/main.cpp cli/common_flags.cpp
  cli/run_command.cpp cli/maze_command.cpp cli/mazes_command.cpp cli/calibrate_command.cpp cli/sweep_command.cpp
  cli/merge_command.cpp cli/claims_command.cpp cli/aa_command.cpp cli/curves_command.cpp cli/tex_command.cpp
  cli/verify_command.cpp cli/study_command.cpp)
target_link_libraries(twofacets PRIVATE twofacets::core CLI11::CLI11 twofacets::warnings)
set_target_properties(twofacets PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The agent protocol (issue 24): an agent in any language as a process, the environment's side
# of P6, and the agent's side for C++ agents built against the installed package.
target_sources(twofacets_core PRIVATE agent/protocol.cpp agent/command.cpp agent/process.cpp agent/session.cpp
  agent/episodes.cpp agent/external_run.cpp agent/endpoint.cpp)
