format: cmgp-problem/1
name: unpacking
description: "Paper problem 3: the first of tightly packed objects sits in a slot whose 0.11 m side gaps are too narrow for a finger; get it out and onto the right block."
world:
  type: vertical
  gravity: [0.0, -10.0]
object:
  pieces:
    - [[-0.39, -1.0], [0.39, -1.0], [0.39, 1.0], [-0.39, 1.0]]
  mass: 1.0
environment:
  - {name: floor, box: {center: [0.0, -1.5], size: [4.0, 1.0], angle: 0.0}}
  - {name: left_block, box: {center: [-1.5, 0.0], size: [1.0e+308, 2.0], angle: 0.0}}
  - {name: right_block, box: {center: [1.0, 0.0], size: [2.0, 2.0], angle: 0.0}}
friction: {environment: 0.3, manipulator: 0.8}
fingers:
  count: 2
  radius: 0.15
  max_normal_force: 100.0
start: [-0.5, 0.0, 0.0]
goal:
  pose: [1.0, 1.39, -1.5707963267948966]
  tolerance: [0.2, 0.2, 0.2]
bounds: [[-2.0, 2.0], [-0.5, 2.5], [-3.141592653589793, 3.141592653589793]]
