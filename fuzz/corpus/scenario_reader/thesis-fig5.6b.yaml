# Thesis Fig. 5.6b (SP3E, vP/vE = 1.6, r = 0; GPOPS 0.31391 m, a local optimum, the thesis'
# planner 0.55008 m). The thesis prints no initial positions; as its figures place them: the
# pursuer near the safe house, the three evaders on the left edge (docs/benchmarks.md "The
# thesis' printed cases").
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.5, 2.5], speed: 1.6, capture_radius: 0.0}
evaders:
  speed: 1.0
  positions: [[0.0, 1.0], [0.0, 2.5], [0.0, 4.0]]
