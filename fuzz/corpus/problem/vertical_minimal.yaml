format: cmgp-problem/1
name: m
world: {type: vertical, gravity: [0, -9.81]}
object: {pieces: [[[0, 0], [1, 0], [0, 1]]], mass: 0.1}
environment: []
friction: {environment: 0.5, manipulator: 0.5}
fingers: {count: 3, radius: 0.01}
start: [0, 0, 0]
goal: {pose: [0, 0, 1], tolerance: [null, null, 0.1]}
bounds: [[-1, 1], [-1, 1], [-1, 1]]
