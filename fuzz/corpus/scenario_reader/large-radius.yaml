# Two evaders against a slow pursuer with a large capture radius (docs/optimal_control.md).
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 1.2, capture_radius: 0.5}
evaders:
  speed: 1.0
  positions: [[0.0, 1.0], [0.0, 3.0]]
