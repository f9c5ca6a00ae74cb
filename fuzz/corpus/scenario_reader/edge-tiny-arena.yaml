arena: {width: 1e-3, height: 1e-3}
safe_house: {center: [1e-3, 5e-4], radius: 2.5e-4}
pursuer: {position: [7e-4, 5e-4], speed: 1e3, capture_radius: 1e-5}
evaders: {speed: 1e-3, positions: [[0, 0], [0, 1e-3]]}
