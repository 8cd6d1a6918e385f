format: cmgp-problem/1
name: planar_coulomb_support
description: "fuzz seed: planar world with Coulomb support, explicit centre of mass, a planner block"
world:
  type: planar
  support: {friction: 0.4}
object:
  pieces:
    - [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    - [[0.5, -0.2], [1.0, 0.0], [0.5, 0.2]]
  mass: 2.0
  center_of_mass: [0.1, 0.0]
environment:
  - {name: wall, polygon: [[2.0, -2.0], [3.0, -2.0], [3.0, 2.0], [2.0, 2.0]]}
  - {box: {center: [0.0, -2.5], size: [6.0, 1.0], angle: 0.1}}
friction: {environment: 0.0, manipulator: 1.0}
fingers:
  count: 1
  radius: 0.0
  max_normal_force: null
  forbidden_segments:
    - [[0.5, -0.5], [0.5, -0.2]]
  workspaces:
    - [[-3.0, -3.0], [3.0, 3.0]]
  initial:
    - [-0.5, 0.0]
start: [0.0, 0.0, 0.0]
goal:
  pose: [1.0, 0.5, 0.0]
  tolerance: [0.1, null, null]
bounds: [[-1.5, 1.5], [-1.5, 1.5], [-3.2, 3.2]]
planner:
  goal_bias: 0.3
  rotation_weight: 2.0
