# Three intruders of three speeds (docs/model.md §1): each plays its own one-on-one game with
# k_i = vP / vE_i, here 3, 2 and 1.25. The fastest one decides whether any plan can succeed.
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.5, 2.5], speed: 1.5, capture_radius: 0.1}
evaders:
  speeds: [0.5, 0.75, 1.2]
  positions: [[0.0, 4.0], [0.0, 2.5], [0.0, 0.8]]
