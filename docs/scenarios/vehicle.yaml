# A pursuer that cannot turn on the spot (docs/model.md §7): the built-in scenario's game, the
# pursuer now a Dubins vehicle heading west with a 0.3 m minimum turn radius and a 0.1 m capture
# radius. `sentinel value`, `simulate`, `plan` and `map` play it (docs/dubins.md "What a turn
# radius costs" plans it for turn radii from 0 to 1 m).
arena: {width: 5, height: 5}
safe_house: {center: [5, 2.5], radius: 1.25}
pursuer:
  position: [3.5, 2.5]
  speed: 1.5
  capture_radius: 0.1
  heading: 3.14159265  # rad, counter-clockwise from +x: west
  turn_radius: 0.3     # m
evaders:
  speed: 1
  positions: [[0, 4], [0, 1]]
