arena: {width: 1e6, height: 1e6}
safe_house: {center: [1e6, 5e5], radius: 2.5e5}
pursuer: {position: [7e5, 5e5], speed: 1.0000000000001, capture_radius: 0}
evaders: {speed: 1, positions: [[0, 5e5]]}
simulation: {time_limit: 1e7}
