# Thesis Fig. 5.3a (SP2E, vP/vE = 1, r = 0; GPOPS 0.98245 m, the thesis' planner 0.97667 m).
# The thesis prints no initial positions; as its figures place them: the pursuer near the
# safe house, the two evaders low on the left edge (with equal speeds, two evaders far apart
# are never both caught: one always escapes) (docs/benchmarks.md "The thesis' printed cases").
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.75, 2.5], speed: 1.0, capture_radius: 0.0}
evaders:
  speed: 1.0
  positions: [[0.0, 0.25], [0.0, 1.25]]
