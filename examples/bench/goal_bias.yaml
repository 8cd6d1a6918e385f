# A goal-bias sweep of ContactModeRRT on problem 01, as `ompl_benchmark`'s .cfg files allow:
#   build/cmgp bench --file examples/bench/goal_bias.yaml --log goal_bias.log
# Paths are relative to this file; command-line options override its values.
format: cmgp-bench/1
problems: [../problems/01_move_and_pivot_block.yaml]
runs: 20
time_limit: 10
seed: 2021
jobs: 2
set: {step_size: 0.05}                # for every configuration whose planner declares the key
planners:
  - planner: ContactModeRRT           # logged under its planner's name
  - {name: bias03, planner: ContactModeRRT, set: {goal_bias: 0.3}}
  - {name: bias09, planner: ContactModeRRT, set: {goal_bias: 0.9}}
