# The built-in scenario with a slower pursuer (k = 1.25): from many starts an evader escapes.
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.5, 2.5], speed: 1.25, capture_radius: 0.0}
evaders:
  speed: 1.0
  positions: [[0.0, 4.0], [0.0, 1.0]]
