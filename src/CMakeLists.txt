# twofacets::core, the library: everything the command line does is callable from here.
add_library(twofacets_core
  core/seed_range.cpp io/files.cpp io/seal.cpp io/folder_lock.cpp io/staged_files.cpp run/identity.cpp run/results_check.cpp run/run_folder.cpp run/verify.cpp
  maze/maze.cpp maze/optimal.cpp maze/constraints.cpp
  env/environment.cpp
  explore/boltzmann.cpp explore/recency.cpp
  detect/statistics.cpp detect/detector.cpp
  detect/calibration.cpp
  io/toml_file.cpp io/toml_table.cpp config/settings.cpp config/params.cpp config/spec.cpp
  run/runner.cpp run/sweep.cpp run/output.cpp)
target_sources(twofacets_core PRIVATE run/plan.cpp run/chunks.cpp run/sweep_job.cpp run/merge.cpp)
add_library(twofacets::core ALIAS twofacets_core)
target_sources(twofacets_core PRIVATE run/reference_runner.cpp  # the literal reading (tests/run/reference_runner_test)
  learn/dyna_model.cpp run/steps_output.cpp)  # the textbook's learners and protocol (issue 14)
target_sources(twofacets_core PRIVATE
  stats/descriptive.cpp stats/t_tests.cpp stats/rank_sum.cpp stats/mann_whitney.cpp stats/wilcoxon.cpp
  stats/holm.cpp stats/bootstrap.cpp stats/clopper_pearson.cpp stats/resampled_location.cpp stats/location_bootstrap.cpp
  claims/claim.cpp claims/claims_file.cpp claims/epochs_table.cpp claims/per_seed.cpp claims/significance.cpp
  claims/verdict.cpp claims/margin_test.cpp claims/claim_model.cpp claims/rule_power.cpp claims/aa.cpp claims/parallel.cpp claims/evaluate.cpp claims/report.cpp
  claims/curves.cpp claims/root_seed.cpp claims/views_tex.cpp)
target_sources(twofacets_core PRIVATE stats/kaplan_meier.cpp stats/log_rank.cpp stats/z_test.cpp stats/proportion.cpp
  stats/improvement.cpp)  # survival, margins, proportions, aggregate views (issue 21)
target_sources(twofacets_core PRIVATE claims/steps_table.cpp)  # steps.csv read back (issue 14 item 3)
target_sources(twofacets_core PRIVATE maze/generate.cpp
  io/csv.cpp io/register.cpp study/toml_fields.cpp study/point.cpp study/sensitivity_plan.cpp
  study/sensitivity.cpp study/robustness_plan.cpp study/statement_quotes.cpp study/robustness.cpp)  # issue 4 items 6-7
target_sources(twofacets_core PRIVATE io/latex.cpp io/csv_table.cpp tex/claims_table.cpp tex/register_table.cpp
  tex/figures.cpp tex/provenance.cpp tex/findings.cpp tex/studies.cpp tex/discussion.cpp)  # the generated report (issue 5)
target_sources(twofacets_core PRIVATE study/mechanism_probe.cpp study/mechanism_plan.cpp study/mechanism_premises.cpp study/mechanism.cpp
  tex/mechanism.cpp)  # the mechanism study (issue 13 item 3)
target_sources(twofacets_core PRIVATE textbook/plan.cpp textbook/curves.cpp textbook/tex.cpp)  # the textbook's figures (issue 14 item 4)
target_sources(twofacets_core PRIVATE study/cross.cpp)  # the cross-comparison (issue 14 item 3)
target_sources(twofacets_core PRIVATE maze/slip_values.cpp study/stochastic_plan.cpp study/stochastic_premises.cpp study/stochastic.cpp
  tex/stochastic.cpp)  # the stochastic mazes (issue 15 item 1)
target_sources(twofacets_core PRIVATE game/game_spec.cpp game/premises.cpp game/play.cpp game/metrics.cpp game/study.cpp game/tex.cpp)  # the coordination game (issue 15 item 2)
add_dependencies(twofacets_core twofacets_version_info)
target_compile_features(twofacets_core PUBLIC cxx_std_20)
target_include_directories(twofacets_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_compile_definitions(twofacets_core PRIVATE TWOFACETS_DEFAULT_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec")
target_link_libraries(twofacets_core
  PUBLIC twofacets::pcg toml11::toml11 Boost::headers
  PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads Eigen3::Eigen twofacets::warnings)

add_executable(twofacets cli/main.cpp cli/run_command.cpp cli/maze_command.cpp)
target_sources(twofacets PRIVATE cli/calibrate_command.cpp)
target_sources(twofacets PRIVATE cli/sweep_command.cpp cli/merge_command.cpp)
target_sources(twofacets PRIVATE cli/claims_command.cpp cli/aa_command.cpp cli/curves_command.cpp)
target_sources(twofacets PRIVATE cli/cross_command.cpp)  # issue 14 item 3
target_sources(twofacets PRIVATE cli/sensitivity_command.cpp cli/robustness_command.cpp cli/mazes_command.cpp)
target_sources(twofacets PRIVATE cli/tex_command.cpp cli/verify_command.cpp)
target_sources(twofacets PRIVATE cli/mechanism_command.cpp)
target_sources(twofacets PRIVATE cli/stochastic_command.cpp)  # issue 15 item 1
target_sources(twofacets PRIVATE cli/textbook_command.cpp)  # issue 14 item 4
target_sources(twofacets PRIVATE cli/game_command.cpp)  # issue 15 item 2
target_sources(twofacets PRIVATE cli/common_flags.cpp)  # the flags several commands share
target_link_libraries(twofacets PRIVATE twofacets::core CLI11::CLI11 twofacets::warnings)
set_target_properties(twofacets PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_sources(twofacets_core PRIVATE study/scale_plan.cpp study/scale.cpp)  # the scale study (issue 15 item 3)
target_sources(twofacets PRIVATE cli/scale_command.cpp)  # issue 15 item 3
# The agent protocol (issue 24): an agent in any language as a process, the environment's side
# of P6, and the agent's side for C++ agents built against the installed package.
target_sources(twofacets_core PRIVATE agent/protocol.cpp agent/command.cpp agent/process.cpp agent/session.cpp
  agent/episodes.cpp agent/external_run.cpp agent/endpoint.cpp)
