format: cmgp-problem/1
name: narrow_passage_pushing
description: "Paper problem 7: planar pushing with one finger of a 1 x 2 block from the lower-left corridor through a 1.3 m passage into the upper-right corridor."
world:
  type: planar
  support: {friction: 0}   # the authors' diag(1, 1, 5) table model
object:
  pieces:
    - [[-0.5, -1.0], [0.5, -1.0], [0.5, 1.0], [-0.5, 1.0]]
  mass: 1.0
environment:
  - {name: bottom_wall, box: {center: [0.0, -3.25], size: [9.0, 1.5], angle: 0.0}}
  - {name: left_wall, box: {center: [-3.75, 0.75], size: [1.5, 6.5], angle: 0.0}}
  - {name: lower_block, box: {center: [1.0, -1.25], size: [4.0, 2.5], angle: 0.0}}
  - {name: right_wall, box: {center: [3.75, 0.75], size: [1.5, 6.5], angle: 0.0}}
  - {name: upper_block, box: {center: [0.0, 2.65], size: [2.4, 2.7], angle: 0.0}}
  - {name: top_wall, box: {center: [0.0, 4.75], size: [9.0, 1.5], angle: 0.0}}
friction: {environment: 0.3, manipulator: 0.8}
fingers:
  count: 1
  radius: 0.125
start: [-2.0, -1.25, 0.0]
goal:
  pose: [2.1, 2.75, 0.0]
  tolerance: [0.2, 0.2, 0.2]
bounds: [[-3.1, 3.1], [-2.6, 4.0], [-3.141592653589793, 3.141592653589793]]
