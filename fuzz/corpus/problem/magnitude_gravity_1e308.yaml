format: cmgp-problem/1
name: move_and_pivot_block
description: "Paper problem 1: two fingers too weak to lift a heavy 2 x 2 block push it and pivot it by -90 degrees on a table."
world:
  type: vertical
  gravity: [0, -1e308]
object:
  pieces:
    - [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
  mass: 1.0
environment:
  - {name: table, box: {center: [0.0, -1.5], size: [20.0, 3.0], angle: 0.0}}
friction: {environment: 0.3, manipulator: 0.8}
fingers:
  count: 2
  radius: 0.15
  max_normal_force: 6.0        # two fingers squeezing give at most 2 * 0.8 * 6 = 9.6 N < 10 N weight
start: [2.0, 1.0, 0.0]
goal:
  pose: [2.0, 1.0, -1.5707963267948966]
  tolerance: [0.632, 0.632, 0.0632]
bounds: [[0.0, 4.0], [0.0, 4.0], [-6.283185307179586, 6.283185307179586]]
