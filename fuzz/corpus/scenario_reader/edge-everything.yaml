# Every key the reader knows, with the closed-loop section.
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.5, 2.5], speed: 0.15, capture_radius: 0.5}
evaders: {speed: 0.1, positions: [[0.0, 4.0], [0.0, 1.0]]}
simulation: {time_step: 0.01, time_limit: 200}
closed_loop:
  control_rate: 50
  replan: {rate: 1, budget: 0.5, nodes: 150}
  evader_policies: ["0=noisy:0.3:0.5", "1=scripted:1,1;2,2"]
